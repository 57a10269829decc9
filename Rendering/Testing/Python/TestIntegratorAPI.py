# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The Python API of vtkAdaptiveVolumeIntegrator, from Debian's /usr/bin/python3.

Checks the names other code calls (methods, settings, IntegrateRay with a list, the image
output's arrays), against closed forms where there is one.
"""
import math
import sys
import unittest

import vtk
from vtk.util.numpy_support import vtk_to_numpy

from adaptivevolume import (
    vtkAdaptiveVolumeImageComparison,
    vtkAdaptiveVolumeIntegrator,
    vtkAdaptiveVolumePresets,
    vtkMarschnerLobbSource,
)


class ErrorCatcher:
    """Collects the messages of a VTK object's ErrorEvents."""

    CallDataType = vtk.VTK_STRING  # VTK passes the message text as call data

    def __init__(self, obj):
        self.messages = []
        obj.AddObserver("ErrorEvent", self)

    def __call__(self, caller, event, data=None):
        self.messages.append(str(data))


def constant_volume(value, dims=(20, 16, 12)):
    image = vtk.vtkImageData()
    image.SetDimensions(*dims)
    image.AllocateScalars(vtk.VTK_DOUBLE, 1)
    image.GetPointData().GetScalars().Fill(value)
    return image


def constant_property(alpha, rgb):
    prop = vtk.vtkVolumeProperty()
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0.0, alpha)
    opacity.AddPoint(1.0, alpha)
    color = vtk.vtkColorTransferFunction()
    color.AddRGBPoint(0.0, *rgb)
    color.AddRGBPoint(1.0, *rgb)
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    return prop


class TestIntegratorAPI(unittest.TestCase):
    def test_methods_and_settings(self):
        it = vtkAdaptiveVolumeIntegrator()
        self.assertEqual(it.GetIntegrationMethod(), vtkAdaptiveVolumeIntegrator.COUPLED)
        self.assertEqual(it.GetErrorControl(), vtkAdaptiveVolumeIntegrator.BUDGET)
        for name, value in [("Riemann", 0), ("Coupled", 1), ("Decoupled", 2), ("Reference", 3)]:
            getattr(it, "SetIntegrationMethodTo" + name)()
            self.assertEqual(it.GetIntegrationMethod(), value)
            self.assertEqual(it.GetIntegrationMethodAsString(), name)
        it.SetErrorControlToPaper()
        self.assertEqual(it.GetErrorControlAsString(), "Paper")
        it.SetErrorControlToBudget()
        self.assertEqual(it.GetErrorControlAsString(), "Budget")
        defaults = dict(Tolerance=0.005, InitialStep=0.5, MinStep=0.1, MaxStep=3.0,
                        RiemannStep=0.5, ReferenceTolerance=1e-7)
        for name, value in defaults.items():
            self.assertAlmostEqual(getattr(it, "Get" + name)(), value)
            getattr(it, "Set" + name)(value * 2)
            self.assertAlmostEqual(getattr(it, "Get" + name)(), value * 2)
        text = str(it)
        for name in list(defaults) + ["IntegrationMethod", "ErrorControl", "OutputSize",
                                      "MaxStepsPerRay"]:
            self.assertIn(name, text)

    def test_integrate_ray_closed_form(self):
        alpha, rgb = 0.05, (1.0, 0.5, 0.25)
        it = vtkAdaptiveVolumeIntegrator()
        it.SetInputData(constant_volume(0.5))
        it.SetVolumeProperty(constant_property(alpha, rgb))
        # Along x through the whole volume: 19 voxel units of constant tau.
        transmittance = (1.0 - alpha) ** 19.0
        for method in ("Riemann", "Coupled", "Decoupled", "Reference"):
            getattr(it, "SetIntegrationMethodTo" + method)()
            rgba = [0.0, 0.0, 0.0, 0.0]
            evaluations = it.IntegrateRay((-5.0, 7.5, 5.5), (1.0, 0.0, 0.0), rgba)
            self.assertGreater(evaluations, 0, method)
            self.assertAlmostEqual(rgba[3], 1.0 - transmittance, delta=1e-7, msg=method)
            for c in range(3):
                self.assertAlmostEqual(rgba[c], rgb[c] * (1.0 - transmittance), delta=1e-7,
                                       msg=method)
        missed = [1.0, 1.0, 1.0, 1.0]
        self.assertEqual(it.IntegrateRay((-5.0, 7.5, 5.5), (-1.0, 0.0, 0.0), missed), 0)
        self.assertEqual(missed, [0.0, 0.0, 0.0, 0.0])

    def test_image_output(self):
        source = vtkMarschnerLobbSource()
        source.SetSize(24)
        prop = vtk.vtkVolumeProperty()
        self.assertTrue(vtkAdaptiveVolumePresets.Apply("MarschnerLobbSpike", prop))
        camera = vtk.vtkCamera()
        camera.SetFocalPoint(11.5, 11.5, 11.5)
        camera.SetPosition(60.0, -20.0, 40.0)
        camera.ParallelProjectionOn()
        camera.SetParallelScale(20.0)
        it = vtkAdaptiveVolumeIntegrator()
        it.SetInputConnection(source.GetOutputPort())
        it.SetVolumeProperty(prop)
        it.SetCamera(camera)
        it.SetOutputSize(40, 30)
        progress = []
        it.AddObserver("ProgressEvent", lambda caller, event: progress.append(caller.GetProgress()))
        it.SetIntegrationMethodToReference()
        it.Update()
        reference = vtk.vtkImageData()
        reference.DeepCopy(it.GetOutput())
        self.assertEqual(reference.GetDimensions(), (40, 30, 1))
        rgba = vtk_to_numpy(reference.GetPointData().GetArray("RGBA"))
        evaluations = vtk_to_numpy(reference.GetPointData().GetArray("Evaluations"))
        self.assertEqual(rgba.shape, (1200, 4))
        self.assertGreater(rgba[:, 3].max(), 0.1)
        self.assertTrue((rgba[:, :3] <= rgba[:, 3:4] + 1e-6).all(), "premultiplied colour")
        self.assertGreater(evaluations.max(), 0)
        self.assertAlmostEqual(progress[-1], 1.0)
        self.assertEqual(it.GetLastEvaluations(), int(evaluations.sum()))

        it.SetIntegrationMethodToCoupled()
        it.SetTolerance(0.005)
        it.Update()
        comparison = vtkAdaptiveVolumeImageComparison()
        self.assertTrue(comparison.Compare(it.GetOutput(), reference, 0.005))
        self.assertGreater(comparison.GetCoveredPixels(), 500)
        for c in range(4):
            self.assertLessEqual(comparison.GetFractionAbove(c), 0.001)
            self.assertLessEqual(comparison.GetMaxError(c), 0.005)

    def test_abort(self):
        source = vtkMarschnerLobbSource()
        source.SetSize(16)
        prop = vtk.vtkVolumeProperty()
        vtkAdaptiveVolumePresets.Apply("MarschnerLobbSmooth", prop)
        camera = vtk.vtkCamera()
        camera.SetPosition(50.0, 7.5, 7.5)
        camera.SetFocalPoint(7.5, 7.5, 7.5)
        it = vtkAdaptiveVolumeIntegrator()
        it.SetInputConnection(source.GetOutputPort())
        it.SetVolumeProperty(prop)
        it.SetCamera(camera)
        it.SetOutputSize(64, 64)
        it.AddObserver("ProgressEvent", lambda caller, event: caller.SetAbortExecute(1))
        it.Update()
        self.assertEqual(it.GetOutput().GetNumberOfPoints(), 0, "an aborted image is empty")

    def test_bad_input_then_valid(self):
        it = vtkAdaptiveVolumeIntegrator()
        errors = ErrorCatcher(it)
        rgba = [0.0] * 4
        self.assertEqual(it.IntegrateRay((0, 0, 0), (1, 0, 0), rgba), -1)
        self.assertIn("No input image data", errors.messages[-1])
        it.SetInputData(constant_volume(0.5))
        it.SetVolumeProperty(constant_property(0.1, (1, 1, 1)))
        it.SetMinStep(5.0)
        self.assertEqual(it.IntegrateRay((-1, 7, 5), (1, 0, 0), rgba), -1)
        self.assertIn("MinStep (5) exceeds MaxStep (3)", errors.messages[-1])
        it.SetMinStep(0.1)
        count = len(errors.messages)
        self.assertGreater(it.IntegrateRay((-1, 7, 5), (1, 0, 0), rgba), 0)
        self.assertEqual(len(errors.messages), count)
        self.assertAlmostEqual(rgba[3], 1.0 - 0.9 ** 19, delta=1e-6)


if __name__ == "__main__":
    result = unittest.main(argv=sys.argv[:1], exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
