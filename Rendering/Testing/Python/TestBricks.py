# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""A volume drawn as two bricks composited in depth order, as each rank of a distributed render
(ParaView under MPI) draws its own and IceT composites them, keeps the tolerance of the whole.

Marschner-Lobb 64^3 is cut at z = 32 into two bricks that share that plane of points (as VTK's
extent split and ParaView's ghost-free pieces do), and seen obliquely, so that most rays cross
the seam. Each brick is integrated alone, with WholeBounds set to the whole volume's box (the
budget spread over the whole ray), on the CPU path and on the GL path; the two images are
composited front to back (C = C_front + (1 - alpha_front) C_back) and compared with the CPU
reference of the whole volume. Arguments: none (the compiled variant only: WholeBounds is a
method of the VTK classes).
"""
import sys
import unittest

import numpy as np
from vtkmodules.vtkCommonCore import vtkFileOutputWindow, vtkOutputWindow
from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkRenderingCore import (vtkRenderWindow, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factories)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

import adaptivevolume
from adaptivevolume import vtkAdaptiveVolumeIntegrator, vtkAdaptiveVolumeMapper

SIZE = 64
SEAM = 32  # the plane of points both bricks hold
PIXELS = 64
FLOAT_FLOOR = 2e-4  # as the C++ tests (avrMapperTestScene.h): float arithmetic on the GL path
TOLERANCES = (0.01, 0.005)
PRESETS = ("MarschnerLobbSmooth", "MarschnerLobbSpike")


def brick(data, z0, z1):
    voi = vtkExtractVOI()
    voi.SetInputData(data)
    voi.SetVOI(0, SIZE - 1, 0, SIZE - 1, z0, z1)
    voi.Update()
    return voi.GetOutput()


def composite(front, back):
    return front + (1.0 - front[:, 3:4]) * back


class TestBricks(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.data = adaptivevolume.marschner_lobb(SIZE)
        cls.bricks = (brick(cls.data, 0, SEAM), brick(cls.data, SEAM, SIZE - 1))
        cls.window = vtkRenderWindow()
        cls.window.SetOffScreenRendering(True)
        cls.window.SetSize(PIXELS, PIXELS)
        cls.renderer = vtkRenderer()
        cls.renderer.SetBackground(0, 0, 0)
        cls.window.AddRenderer(cls.renderer)
        camera = cls.renderer.GetActiveCamera()
        camera.ParallelProjectionOn()
        # Looking down z at 35 degrees: the rays of the middle cross the seam.
        camera.SetFocalPoint(0.5 * (SIZE - 1), 0.5 * (SIZE - 1), 0.5 * (SIZE - 1))
        camera.SetPosition(0.5 * (SIZE - 1) + 60.0, 0.5 * (SIZE - 1) + 25.0,
                           0.5 * (SIZE - 1) + 120.0)
        camera.SetViewUp(0, 1, 0)
        camera.SetParallelScale(0.62 * SIZE)
        cls.renderer.ResetCameraClippingRange(cls.data.GetBounds())
        cls.camera = camera
        # The camera sits at +z: the brick of the larger z is in front.
        cls.front_back = (1, 0)
        cls.crossing = cls.crossing_rays()

    def scene(self, preset):
        prop = vtkVolumeProperty()
        prop.SetInterpolationTypeToLinear()
        adaptivevolume.apply_preset(preset, prop, *self.data.GetPointData().GetScalars()
                                    .GetRange())
        reference, counted, _ = adaptivevolume.integrate_image(
            self.data, prop, self.camera, PIXELS, PIXELS,
            IntegrationMethod=adaptivevolume.REFERENCE)
        return prop, reference, counted > 0

    @classmethod
    def crossing_rays(cls):
        """The pixels whose rays meet both bricks."""
        prop = vtkVolumeProperty()
        prop.SetInterpolationTypeToLinear()
        adaptivevolume.apply_preset("MarschnerLobbSmooth", prop, 0.0, 1.0)
        riemann = vtkAdaptiveVolumeIntegrator.RIEMANN
        met = [adaptivevolume.integrate_image(b, prop, cls.camera, PIXELS, PIXELS,
                                              IntegrationMethod=riemann)[1] > 0
               for b in cls.bricks]
        return met[0] & met[1]

    def check(self, name, images, reference, covered, eps, floor):
        front, back = (images[i] for i in self.front_back)
        image = composite(front, back)
        result = adaptivevolume.compare(image, reference, eps + floor, covered)
        seam = np.abs(image - reference)[covered & self.crossing].max()
        print("%s eps %g: %.2f%% of %d covered rays over eps + %g; max error %.2g, on the "
              "rays crossing the seam %.2g" % (name, eps, 100 * max(result["above"]),
                                                result["covered"], floor, max(result["max"]),
                                                seam))
        self.assertLessEqual(max(result["above"]), 0.001, name)
        return result

    def test_0_bricks_cross(self):
        crossing = self.crossing
        print("rays crossing the seam: %d of %d" % (crossing.sum(), crossing.size))
        self.assertGreater(crossing.mean(), 0.4)

    def test_1_cpu(self):
        for preset in PRESETS:
            prop, reference, covered = self.scene(preset)
            for eps in TOLERANCES:
                images = {}
                for whole in (True, False):
                    parts = []
                    for b in self.bricks:
                        integrator = adaptivevolume.ImageIntegrator(b, prop)
                        integrator.integrator.SetWholeBounds(
                            self.data.GetBounds() if whole else (1, -1, 1, -1, 1, -1))
                        parts.append(integrator.render(self.camera, PIXELS, PIXELS,
                                                       Tolerance=eps)[0])
                    images[whole] = parts
                self.check("CPU %s, whole-volume budget" % preset, images[True], reference,
                           covered, eps, 0.0)
                # The bricks' own budgets add up to up to twice the tolerance: reported, since
                # the control's safety margins keep most rays within it anyway.
                mean = [np.abs(composite(*(images[w][i] for i in self.front_back)) - reference)
                        [covered].mean() for w in (True, False)]
                print("  mean error, whole-volume budget %.3g, bricks' own %.3g"
                      % tuple(mean))

    def test_2_gl(self):
        for preset in PRESETS:
            prop, reference, covered = self.scene(preset)
            images = {eps: [] for eps in TOLERANCES}
            for b in self.bricks:
                mapper = vtkAdaptiveVolumeMapper()
                mapper.SetInputData(b)
                mapper.SetWholeBounds(self.data.GetBounds())
                volume = vtkVolume()
                volume.SetMapper(mapper)
                volume.SetProperty(prop)
                adaptivevolume.attach(volume)
                self.renderer.AddVolume(volume)
                for eps in TOLERANCES:
                    mapper.SetTolerance(eps)
                    images[eps].append(adaptivevolume.capture_float(self.renderer, mapper)[0])
                self.renderer.RemoveVolume(volume)
            for eps in TOLERANCES:
                self.check("GL %s, whole-volume budget" % preset, images[eps], reference,
                           covered, eps, FLOAT_FLOOR)


if __name__ == "__main__":
    vtkOutputWindow.SetInstance(vtkFileOutputWindow())  # errors to a file, not a dialog
    unittest.main(argv=sys.argv[:1], verbosity=2)
