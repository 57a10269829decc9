"""vtkAdaptiveVolumeMapper from Python, in a normal VTK pipeline.

Renders the scene of the C++ TestAdaptiveVolumeMapperGeometry (Marschner-Lobb 64^3 with an
opaque sphere half inside it) and compares it with that test's baseline image through
vtkTesting; then checks, read back as float, that the coupled image agrees with the CPU
reference of the same view. Arguments: the baseline directory and a temporary directory.
"""
import os
import sys
import unittest

import vtk
from vtk.util.numpy_support import vtk_to_numpy

from adaptivevolume import (
    vtkAdaptiveVolumeFloatCapture,
    vtkAdaptiveVolumeImageComparison,
    vtkAdaptiveVolumeIntegrator,
    vtkAdaptiveVolumeMapper,
    vtkAdaptiveVolumePresets,
    vtkMarschnerLobbSource,
)

BASELINES, TEMPORARY = sys.argv[1], sys.argv[2]
THRESHOLD = 0.15  # VTK 9.1's default for vtkRegressionTestImage
FLOAT_AND_TABLE_FLOOR = 1e-3  # as the C++ tests (avrMapperTestScene.h)


def geometry_scene(window):
    """The scene of TestAdaptiveVolumeMapperGeometry.cxx, step for step."""
    source = vtkMarschnerLobbSource()
    source.SetSize(64)
    source.Update()
    low, high = source.GetOutput().GetPointData().GetScalars().GetRange()
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    vtkAdaptiveVolumePresets.Apply("MarschnerLobbSmooth", prop, low, high)
    prop.SetScalarOpacityUnitDistance(16.0)
    mapper = vtkAdaptiveVolumeMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(0, 0, 0)
    renderer.AddVolume(volume)

    sphere = vtk.vtkSphereSource()
    sphere.SetCenter(63.0, 31.5, 40.0)
    sphere.SetRadius(18.0)
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(24)
    sphere_mapper = vtk.vtkPolyDataMapper()
    sphere_mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(sphere_mapper)
    actor.GetProperty().SetColor(0.9, 0.3, 0.2)
    renderer.AddActor(actor)

    window.SetSize(200, 200)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetParallelProjection(False)
    renderer.ResetCamera()
    camera.Azimuth(40.0)
    camera.Elevation(25.0)
    camera.OrthogonalizeViewUp()
    renderer.ResetCamera()
    renderer.ResetCameraClippingRange()
    return source, prop, mapper, renderer


class TestAdaptiveVolumeMapper(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.window = vtk.vtkRenderWindow()
        cls.source, cls.prop, cls.mapper, cls.renderer = geometry_scene(cls.window)

    def test_1_baseline(self):
        self.window.Render()
        testing = vtk.vtkTesting()
        for argument in ("-V", os.path.join(BASELINES, "TestAdaptiveVolumeMapperGeometry.png"),
                         "-T", TEMPORARY):
            testing.AddArgument(argument)
        testing.SetRenderWindow(self.window)
        self.assertEqual(testing.RegressionTest(THRESHOLD), vtk.vtkTesting.PASSED)

    def test_2_agreement(self):
        # Without the sphere, which the CPU path does not see.
        actors = self.renderer.GetActors()
        actors.InitTraversal()
        actor = actors.GetNextActor()
        actor.VisibilityOff()
        capture = vtkAdaptiveVolumeFloatCapture()
        capture.SetRenderer(self.renderer)
        reference = vtkAdaptiveVolumeIntegrator()
        reference.SetInputConnection(self.source.GetOutputPort())
        reference.SetVolumeProperty(self.prop)
        reference.SetCamera(self.renderer.GetActiveCamera())
        reference.SetOutputSize(*self.window.GetSize())
        reference.SetIntegrationMethodToReference()
        reference.Update()
        comparison = vtkAdaptiveVolumeImageComparison()
        for eps in (0.01, 0.001):
            self.mapper.SetTolerance(eps)
            image = capture.Capture()
            self.assertIsNotNone(image)
            self.assertEqual(vtk_to_numpy(image.GetPointData().GetArray("RGBA")).shape,
                             (200 * 200, 4))
            self.assertTrue(comparison.Compare(image, reference.GetOutput(),
                                               eps + FLOAT_AND_TABLE_FLOOR))
            within = [1.0 - comparison.GetFractionAbove(c) for c in range(4)]
            print("eps %g: within eps + %g: R %.2f%% G %.2f%% B %.2f%% A %.2f%%"
                  % ((eps, FLOAT_AND_TABLE_FLOOR) + tuple(100 * w for w in within)))
            self.assertGreaterEqual(min(within), 0.99)
        actor.VisibilityOn()


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
