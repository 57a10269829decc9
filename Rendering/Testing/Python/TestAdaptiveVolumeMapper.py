# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkAdaptiveVolumeMapper from Python, one script for either variant of the package: the
compiled module on Debian's VTK (under Xvfb) and the Python class on VTK from PyPI (OSMesa,
no X server).

Renders the scenes of the C++ tests TestAdaptiveVolumeMapperGeometry (Marschner-Lobb 64^3 with
an opaque sphere half inside it) and TestAdaptiveVolumeMapperCameraInside against their
baseline images; checks, read back as float, that the coupled image agrees with the CPU
reference of the same view; and that VTK's shader template still has the tags the GLSL goes
into. Arguments: the baseline directory and a temporary directory.
"""
import gc
import os
import signal
import sys
import threading
import time
import unittest
import warnings

import numpy as np
from vtkmodules.vtkCommonCore import (VTK_OBJECT, VTK_SIGNED_CHAR, vtkCommand, vtkFileOutputWindow,
                                      vtkOutputWindow, vtkStringOutputWindow, vtkVersion,
                                      vtkWeakReference)
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.util.misc import calldata_type
from vtkmodules.util import numpy_support
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkNIFTIImageReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkCamera, vtkColorTransferFunction,
                                         vtkPolyDataMapper, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty)
from vtkmodules.vtkTestingRendering import vtkTesting
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factories)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

import adaptivevolume
from adaptivevolume import vtkAdaptiveVolumeMapper

BASELINES, TEMPORARY = (os.path.abspath(p) for p in sys.argv[1:3])
THRESHOLD = 0.15  # VTK's default for vtkRegressionTestImage
FLOAT_FLOOR = 2e-4  # as the C++ tests (avrMapperTestScene.h)
MIDPOINT_FLOOR = 1e-4  # GPU against CPU, the same midpoint sum (TestAdaptiveVolumeMapperAgreement)
REFERENCE = adaptivevolume.REFERENCE
# The MRI head in the folder the CMake cache variable of this name finds (Debian's mricron-data),
# passed in the environment under the same name.
HEAD_FOLDER_VARIABLE = "AdaptiveVolume_MRI_DIR"
HEAD = os.path.join(os.environ.get(HEAD_FOLDER_VARIABLE, ""), "ch2.nii.gz")
HEAD_PIXELS = 48
# What the mapper's GLSL puts at each of VTK's tags: found in the composed shader when the tag
# is still there.
# VTK's own names the GLSL reads (Rendering/Shaders): a VTK that renames one fails to compile it.
VTK_IDENTIFIERS = ("g_exit", "g_fragColor", "g_rayJitter", "g_rayOrigin",
                   "g_rayTermination", "in_sampleDistance", "in_volume", "in_volume_scale",
                   "in_volume_bias", "computeColor", "computeOpacity", "in_inverseWindowSize",
                   "in_windowLowerLeftCorner", "in_inverseProjectionMatrix",
                   "in_inverseModelViewMatrix", "in_inverseVolumeMatrix",
                   "ip_inverseTextureDataAdjusted")
TAG_MARKERS = {
    "//VTK::CustomUniforms::Dec": "custom uniforms but the integrator's",
    "//VTK::ComputeRayDirection::Dec": "#define AVR_PIECE_SEARCH_STEPS",
    "//VTK::Shading::Impl": "avrCastRay();",
}
# The vertex shader's: the box's vertex is moved where VTK's code reads in_vertexPos, up to the
# line that hands it to the fragment shader.
VERTEX_IDENTIFIERS = ("ip_vertexPos = in_vertexPos;",)
VERTEX_TAG_MARKERS = {
    "//VTK::CustomUniforms::Dec": "vec3 avrProxyVertex(vec3 p)",
    "//VTK::ComputeClipPos::Impl": "avrProxyVertex(in_vertexPos);",
}


def adaptive_volume(data, preset):
    """An adaptive mapper on data, in a volume with a linear-interpolation property carrying a
    preset over the data's range: (property, mapper, volume)."""
    low, high = data.GetPointData().GetScalars().GetRange()
    prop = vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    adaptivevolume.apply_preset(preset, prop, low, high)
    mapper = vtkAdaptiveVolumeMapper()
    mapper.SetInputData(data)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    adaptivevolume.attach(volume)
    return prop, mapper, volume


def cpu_scene(size, preset):
    """Marschner-Lobb size^3 with a preset, and an oblique perspective camera on it, for the
    CPU path's tests."""
    image = adaptivevolume.marschner_lobb(size)
    prop = vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    adaptivevolume.apply_preset(preset, prop)
    centre = 0.5 * (size - 1)
    camera = vtkCamera()
    camera.SetFocalPoint(centre, centre, centre)
    camera.SetPosition(centre + 64.5, centre + 44.5, centre + 84.5)
    camera.SetClippingRange(1.0, 300.0)
    return image, prop, camera


def geometry_scene(window, renderer):
    """The scene of TestAdaptiveVolumeMapperGeometry.cxx, step for step."""
    data = adaptivevolume.marschner_lobb(64)
    prop, mapper, volume = adaptive_volume(data, "MarschnerLobbSmooth")
    prop.SetScalarOpacityUnitDistance(16.0)
    renderer.SetBackground(0, 0, 0)
    renderer.AddVolume(volume)

    sphere = vtkSphereSource()
    sphere.SetCenter(63.0, 31.5, 40.0)
    sphere.SetRadius(18.0)
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(24)
    sphere_mapper = vtkPolyDataMapper()
    sphere_mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(sphere_mapper)
    actor.GetProperty().SetColor(0.9, 0.3, 0.2)
    renderer.AddActor(actor)

    window.SetSize(200, 200)
    camera = renderer.GetActiveCamera()
    camera.SetParallelProjection(False)
    renderer.ResetCamera()
    camera.Azimuth(40.0)
    camera.Elevation(25.0)
    camera.OrthogonalizeViewUp()
    renderer.ResetCamera()
    renderer.ResetCameraClippingRange()
    return data, prop, mapper, volume, actor


def regression(window, name):
    testing = vtkTesting()
    for argument in ("-V", os.path.join(BASELINES, name + ".png"), "-T", TEMPORARY):
        testing.AddArgument(argument)
    testing.SetRenderWindow(window)
    return testing.RegressionTest(THRESHOLD)


class TestAdaptiveVolumeMapper(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.window = vtkRenderWindow()
        cls.window.SetMultiSamples(0)
        cls.renderer = vtkRenderer()
        cls.window.AddRenderer(cls.renderer)
        cls.data, cls.prop, cls.mapper, cls.volume, cls.actor = geometry_scene(
            cls.window, cls.renderer)
        print("VTK %s, %s variant, window %s" % (
            vtkVersion.GetVTKVersion(), "compiled" if adaptivevolume.COMPILED else "Python",
            cls.window.GetClassName()))

    def oblique_renderer(self, volume, pixels):
        """A renderer of its own in the window, pixels square, drawing volume in the parallel
        oblique view of TestAdaptiveVolumeMapperAgreement (azimuth 30, elevation 20)."""
        renderer = vtkRenderer()
        renderer.AddVolume(volume)
        self.window.RemoveRenderer(self.renderer)
        self.window.AddRenderer(renderer)
        self.window.SetSize(pixels, pixels)
        camera = renderer.GetActiveCamera()
        camera.ParallelProjectionOn()
        renderer.ResetCamera()
        camera.Azimuth(30.0)
        camera.Elevation(20.0)
        camera.OrthogonalizeViewUp()
        renderer.ResetCamera()
        renderer.ResetCameraClippingRange()
        return renderer

    def restore_renderer(self, renderer):
        """The window as the other tests have it."""
        self.window.RemoveRenderer(renderer)
        self.window.AddRenderer(self.renderer)
        self.window.SetSize(200, 200)

    def test_0_window(self):
        if adaptivevolume.COMPILED:
            return  # Debian's VTK 9.1 renders through X (Xvfb)
        self.assertEqual(self.window.GetClassName(), "vtkOSOpenGLRenderWindow")
        self.window.Render()
        with open("/proc/self/maps") as maps:
            libraries = maps.read()
        self.assertIn("libOSMesa", libraries)
        for other in ("libEGL", "libGLX"):
            self.assertNotIn(other, libraries)

    def test_1_defaults(self):
        m = self.mapper
        self.assertEqual(m.GetIntegrationMethodAsString(), "Coupled")
        self.assertEqual(m.GetErrorControlAsString(), "Budget")
        self.assertEqual((m.GetTolerance(), m.GetInitialStep(), m.GetMinStep(), m.GetMaxStep(),
                          m.GetRiemannStep(), m.GetMaxStepsPerRay()),
                         (0.005, 0.5, 0.1, 3.0, 0.5, 1000000))
        self.assertEqual(m.GetExactInterpolation(), 1)
        self.assertEqual(vtkAdaptiveVolumeMapper.GetMaxPieces(), 4096)
        printed = str(m)
        for line in ("IntegrationMethod: Coupled", "Tolerance: 0.005", "MinStep: 0.1 voxels",
                     "MaxStepsPerRay: 1000000", "ExactInterpolation: On"):
            self.assertIn(line, printed)
        # The core's one list of settings (those the README documents at least; a new one
        # needs no change here): each on the mapper and printed, the CPU path's own not; the
        # paper's two tunings as its slides give them.
        self.assertLessEqual({"IntegrationMethod", "ErrorControl", "RiemannPlacement", "Tolerance",
                              "InitialStep", "MinStep", "MaxStep", "RiemannStep",
                              "MaxStepsPerRay"}, set(adaptivevolume.SETTINGS))
        self.assertEqual(adaptivevolume.CPU_SETTINGS, ("ReferenceTolerance",))
        for name in adaptivevolume.SETTINGS:
            self.assertTrue(hasattr(m, "Set" + name) and hasattr(m, "Get" + name), name)
            self.assertIn("\n  %s: " % name, printed)
        for name in adaptivevolume.CPU_SETTINGS:
            self.assertFalse(hasattr(m, "Set" + name), name)
        self.assertEqual(adaptivevolume.PAPER_STEPS, {"cpu": (0.5, 0.1, 2.0),
                                                      "gpu": (0.5, 0.4, 4.0)})

    def test_2_tags(self):
        """VTK's template still has the tags the GLSL goes into (the composed source shows
        what the mapper put at each)."""
        sources = []

        @calldata_type(VTK_OBJECT)
        def grab(caller, event, program):
            sources.append((program.GetFragmentShader().GetSource(),
                            program.GetVertexShader().GetSource()))

        tag = self.mapper.AddObserver(vtkCommand.UpdateShaderEvent, grab)
        self.window.Render()  # a program (re)built fires no UpdateShaderEvent: render twice
        self.window.Render()
        self.mapper.RemoveObserver(tag)
        self.assertTrue(sources, "VTK %s built no ray-caster program with the adaptive GLSL: "
                        "check that its fragment shader template still has the tags %s and "
                        "the names %s" % (vtkVersion.GetVTKVersion(), ", ".join(TAG_MARKERS),
                                          ", ".join(VTK_IDENTIFIERS)))
        for source, stage, markers, identifiers in (
                (sources[-1][0], "fragment", TAG_MARKERS, VTK_IDENTIFIERS),
                (sources[-1][1], "vertex", VERTEX_TAG_MARKERS, VERTEX_IDENTIFIERS)):
            for name, marker in markers.items():
                self.assertIn(marker, source,
                              "VTK %s's ray-caster %s shader has no %s: the adaptive GLSL "
                              "cannot be installed" % (vtkVersion.GetVTKVersion(), stage, name))
            for name in identifiers:
                self.assertIn(name, source, "VTK %s's ray-caster %s shader has no %s"
                              % (vtkVersion.GetVTKVersion(), stage, name))

    def test_3_baselines(self):
        self.window.Render()
        self.assertEqual(regression(self.window, "TestAdaptiveVolumeMapperGeometry"),
                         vtkTesting.PASSED)
        # TestAdaptiveVolumeMapperCameraInside: no sphere, opacity per 32 voxels, inside.
        camera = self.renderer.GetActiveCamera()
        saved = (camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp(),
                 camera.GetViewAngle())
        self.actor.VisibilityOff()
        self.prop.SetScalarOpacityUnitDistance(32.0)
        camera.SetPosition(20.0, 12.0, 16.0)
        camera.SetFocalPoint(50.0, 45.0, 40.0)
        camera.SetViewUp(0.0, 0.0, 1.0)
        camera.SetViewAngle(70.0)
        camera.SetClippingRange(0.5, 200.0)
        self.window.Render()
        result = regression(self.window, "TestAdaptiveVolumeMapperCameraInside")
        self.prop.SetScalarOpacityUnitDistance(16.0)
        camera.SetPosition(saved[0])
        camera.SetFocalPoint(saved[1])
        camera.SetViewUp(saved[2])
        camera.SetViewAngle(saved[3])
        self.renderer.ResetCameraClippingRange()
        self.actor.VisibilityOn()
        self.assertEqual(result, vtkTesting.PASSED)

    def test_4_agreement(self):
        # Without the sphere, which the CPU path does not see.
        self.actor.VisibilityOff()
        width, height = self.window.GetSize()
        reference, counted, _ = adaptivevolume.integrate_image(
            self.data, self.prop, self.renderer.GetActiveCamera(), width, height,
            IntegrationMethod=REFERENCE)
        covered = counted > 0
        for eps in (0.01, 0.001):
            self.mapper.SetTolerance(eps)
            image, evaluations, truncated = adaptivevolume.capture_float(self.renderer,
                                                                         self.mapper)
            self.assertEqual(image.shape, (width * height, 4))
            result = adaptivevolume.compare(image, reference, eps + FLOAT_FLOOR,
                                            covered)
            within = [1.0 - a for a in result["above"]]
            cpu, cpu_evaluations, _ = adaptivevolume.integrate_image(
                self.data, self.prop, self.renderer.GetActiveCamera(), width, height,
                Tolerance=eps)
            print("eps %g: within eps + %g: R %.2f%% G %.2f%% B %.2f%% A %.2f%%; evaluations "
                  "per ray GPU %.1f, CPU %.1f; truncated %d" % (
                      (eps, FLOAT_FLOOR) + tuple(100 * w for w in within)
                      + (evaluations[covered].mean(), cpu_evaluations[covered].mean(),
                         truncated)))
            self.assertGreaterEqual(min(within), 0.999)
            self.assertEqual(truncated, 0)
            self.assertLess(abs(evaluations[covered].mean() / cpu_evaluations[covered].mean()
                                - 1.0), 0.1)
        self.mapper.SetTolerance(0.005)
        self.actor.VisibilityOn()

    def test_5_uniforms_and_fallback(self):
        """A tolerance is a uniform: a new image from the same program. A blend mode the
        integrator does not model falls back to the stock ray caster, and back."""
        handles = []

        @calldata_type(VTK_OBJECT)
        def grab(caller, event, program):
            handles.append(program.GetHandle())

        tag = self.mapper.AddObserver(vtkCommand.UpdateShaderEvent, grab)
        self.window.Render()
        self.window.Render()
        before, _, _ = adaptivevolume.capture_float(self.renderer)
        self.mapper.SetTolerance(0.05)
        self.window.Render()
        after, _, _ = adaptivevolume.capture_float(self.renderer)
        self.mapper.RemoveObserver(tag)
        self.mapper.SetTolerance(0.005)
        self.assertEqual(len(set(handles)), 1, "a uniform change rebuilt the shader")
        self.assertGreater(np.abs(before - after).max(), 1e-4)

        self.mapper.SetBlendModeToMaximumIntensity()
        self.window.Render()
        self.assertEqual(self.mapper.GetFallbackReason(), "a blend mode other than composite")
        # The stock ray caster's shader gets none of the integrator's uniforms.
        uniforms = self.volume.GetShaderProperty().GetFragmentCustomUniforms()
        names = [uniforms.GetNthUniformName(i) for i in range(uniforms.GetNumberOfUniforms())]
        self.assertFalse([name for name in names if name.startswith("avr_")], names)
        self.mapper.SetBlendModeToComposite()
        self.window.Render()
        self.assertEqual(self.mapper.GetFallbackReason(), "")
        again, _, _ = adaptivevolume.capture_float(self.renderer)
        self.assertLess(np.abs(again - before).max(), 1e-6)

    def test_7_head_agreement(self):
        """The 8-bit MRI head (VTK reads 8-bit texels as k / 256, which the GLSL corrects), as
        TestAdaptiveVolumeMapperAgreement sees it, smaller: coupled at eps = 0.005 against the
        CPU reference, at the CPU path's cost."""
        if not os.path.exists(HEAD):
            self.skipTest("no %s: install Debian's mricron-data, or set %s to the folder that "
                          "holds it" % (HEAD, HEAD_FOLDER_VARIABLE))
        reader = vtkNIFTIImageReader()
        reader.SetFileName(HEAD)
        reader.Update()
        head = reader.GetOutput()
        prop, mapper, volume = adaptive_volume(head, "MRIHead")
        renderer = self.oblique_renderer(volume, HEAD_PIXELS)
        camera = renderer.GetActiveCamera()
        eps = 0.005
        reference, counted, _ = adaptivevolume.integrate_image(
            head, prop, camera, HEAD_PIXELS, HEAD_PIXELS, IntegrationMethod=REFERENCE)
        covered = counted > 0
        _, cpu_evaluations, _ = adaptivevolume.integrate_image(
            head, prop, camera, HEAD_PIXELS, HEAD_PIXELS, Tolerance=eps)
        image, evaluations, truncated = adaptivevolume.capture_float(renderer, mapper)
        self.restore_renderer(renderer)
        result = adaptivevolume.compare(image, reference, eps + FLOAT_FLOOR, covered)
        within = [1.0 - a for a in result["above"]]
        print("head, eps %g: within eps + %g: R %.2f%% G %.2f%% B %.2f%% A %.2f%%; evaluations "
              "per ray GPU %.1f, CPU %.1f" % ((eps, FLOAT_FLOOR)
                                              + tuple(100 * w for w in within)
                                              + (evaluations[covered].mean(),
                                                 cpu_evaluations[covered].mean())))
        self.assertGreaterEqual(min(within), 0.999)
        self.assertEqual(truncated, 0)
        self.assertLess(abs(evaluations[covered].mean() / cpu_evaluations[covered].mean()
                            - 1.0), 0.1)

    def test_12_scalar_types(self):
        """The same midpoint sum on both paths, to float, on every scalar type VTK uploads in
        its own way (8- and 16-bit integers as texels GL normalises, which the GLSL maps
        itself), on the spike, as TestAdaptiveVolumeMapperAgreement."""
        ml = adaptivevolume.marschner_lobb(32)
        values = numpy_support.vtk_to_numpy(ml.GetPointData().GetScalars())
        unit = (values - values.min()) / (values.max() - values.min())
        pixels = 32
        for dtype, low, high in ((np.uint8, 0, 255), (np.int8, -127, 127), (np.uint16, 0, 65535),
                                 (np.int16, -32767, 32767), (np.int32, -1e6, 1e6),
                                 (np.float32, -1.0, 1.0)):
            typed = vtkImageData()
            typed.CopyStructure(ml)
            array = numpy_to_vtk(np.round(low + (high - low) * unit).astype(dtype)
                                 if np.issubdtype(dtype, np.integer)
                                 else (low + (high - low) * unit).astype(dtype), deep=True,
                                 array_type=VTK_SIGNED_CHAR if dtype == np.int8 else None)
            typed.GetPointData().SetScalars(array)
            prop, mapper, volume = adaptive_volume(typed, "MarschnerLobbSpike")
            mapper.SetIntegrationMethod(vtkAdaptiveVolumeMapper.RIEMANN)
            mapper.SetRiemannStep(0.1)
            renderer = self.oblique_renderer(volume, pixels)
            camera = renderer.GetActiveCamera()
            cpu, _, _ = adaptivevolume.integrate_image(typed, prop, camera, pixels, pixels,
                                                       IntegrationMethod=0, RiemannStep=0.1)
            gpu, _, _ = adaptivevolume.capture_float(renderer, mapper)
            self.restore_renderer(renderer)
            floor = float(np.abs(gpu.reshape(cpu.shape) - cpu).max())
            print("%-8s GPU vs CPU, Riemann h = 0.1: max %.2e" % (np.dtype(dtype).name, floor))
            self.assertLessEqual(floor, MIDPOINT_FLOOR, np.dtype(dtype).name)

    def test_11_selected_array(self):
        """The mapper integrates the array its superclass selects (SelectScalarArray and
        ScalarMode, as ParaView names it), not the active scalars: against the CPU reference
        of the same array made active; cell data falls back with the reason."""
        pixels = 48
        data = adaptivevolume.marschner_lobb(24)
        active = data.GetPointData().GetScalars()
        squared = numpy_to_vtk(np.asarray(numpy_support.vtk_to_numpy(active)) ** 2, deep=1)
        squared.SetName("Squared")
        data.GetPointData().AddArray(squared)
        prop, mapper, volume = adaptive_volume(data, "MarschnerLobbSpike")
        mapper.SelectScalarArray("Squared")
        mapper.SetScalarModeToUsePointFieldData()
        renderer = vtkRenderer()
        renderer.AddVolume(volume)
        self.window.RemoveRenderer(self.renderer)
        self.window.AddRenderer(renderer)
        self.window.SetSize(pixels, pixels)

        self.addCleanup(self.restore_renderer, renderer)
        renderer.ResetCamera()
        renderer.GetActiveCamera().Azimuth(30.0)
        renderer.ResetCameraClippingRange()
        image, _, _ = adaptivevolume.capture_float(renderer, mapper)
        as_active = vtkImageData()
        as_active.ShallowCopy(data)
        as_active.GetPointData().SetScalars(squared)
        reference, counted, _ = adaptivevolume.integrate_image(
            as_active, prop, renderer.GetActiveCamera(), pixels, pixels,
            IntegrationMethod=REFERENCE)
        other, _, _ = adaptivevolume.integrate_image(
            data, prop, renderer.GetActiveCamera(), pixels, pixels, IntegrationMethod=REFERENCE)
        covered = counted > 0
        result = adaptivevolume.compare(image, reference, 0.005 + FLOAT_FLOOR, covered)
        print("selected array: %.2f%% of covered pixels within eps + %g of its reference; the "
              "active array's differs by up to %.3f" % (
                  100 * (1 - max(result["above"])), FLOAT_FLOOR,
                  np.abs(other - reference)[covered].max()))
        self.assertEqual(mapper.GetFallbackReason(), "")
        self.assertLessEqual(max(result["above"]), 0.001)
        self.assertGreater(np.abs(other - reference)[covered].max(), 0.05)
        cells = vtkImageData()
        cells.ShallowCopy(data)
        values = numpy_to_vtk(np.full(cells.GetNumberOfCells(), 0.5), deep=1)
        values.SetName("Cells")
        cells.GetCellData().AddArray(values)
        mapper.SetInputData(cells)
        mapper.SelectScalarArray("Cells")
        mapper.SetScalarModeToUseCellFieldData()
        self.window.Render()
        self.assertEqual(mapper.GetFallbackReason(),
                         "input that is not one component of point scalars")

    def test_8_lifetime(self):
        """A mapper whose Python references are all dropped still integrates (VTK keeps the
        Python class's state), and is freed once its volume goes."""
        renderer = vtkRenderer()

        def make():
            _, mapper, volume = adaptive_volume(adaptivevolume.marschner_lobb(24),
                                                "MarschnerLobbSmooth")
            renderer.AddVolume(volume)
            weak = vtkWeakReference()
            weak.Set(mapper)
            return weak

        weak = make()
        gc.collect()
        self.window.RemoveRenderer(self.renderer)
        self.window.AddRenderer(renderer)
        renderer.ResetCamera()
        _, evaluations, _ = adaptivevolume.capture_float(renderer, weak.Get())
        self.assertGreater(evaluations.max(), 0)
        self.assertEqual(weak.Get().GetFallbackReason(), "")
        renderer.RemoveAllViewProps()
        renderer.ReleaseGraphicsResources(self.window)
        self.window.RemoveRenderer(renderer)
        self.window.AddRenderer(self.renderer)
        gc.collect()
        self.assertIsNone(weak.Get())

    def test_6_cpu_closed_form(self):
        """The CPU path on a constant slab, seen along x: every method gives
        alpha = 1 - (1 - a)^(L / u) and colour C * alpha."""
        image = vtkImageData()
        image.SetDimensions(8, 8, 8)
        image.GetPointData().SetScalars(numpy_to_vtk(np.full(512, 0.5), deep=True))
        prop = vtkVolumeProperty()
        prop.SetInterpolationTypeToLinear()
        opacity, color = vtkPiecewiseFunction(), vtkColorTransferFunction()
        opacity.AddPoint(0.0, 0.5)
        opacity.AddPoint(1.0, 0.5)
        color.AddRGBPoint(0.0, 1.0, 0.5, 0.25)
        color.AddRGBPoint(1.0, 1.0, 0.5, 0.25)
        prop.SetScalarOpacity(opacity)
        prop.SetColor(color)
        prop.SetScalarOpacityUnitDistance(2.0)
        camera = vtkCamera()
        camera.SetPosition(-10.0, 3.5, 3.5)
        camera.SetFocalPoint(3.5, 3.5, 3.5)
        camera.SetViewUp(0.0, 0.0, 1.0)
        camera.ParallelProjectionOn()
        camera.SetParallelScale(2.0)
        camera.SetClippingRange(1.0, 30.0)
        alpha = 1.0 - 0.5 ** (7.0 / 2.0)
        expected = np.array([1.0, 0.5, 0.25, 1.0]) * alpha
        m = vtkAdaptiveVolumeMapper
        for method in (m.RIEMANN, m.COUPLED, m.DECOUPLED, REFERENCE):
            rgba, evaluations, truncated = adaptivevolume.integrate_image(
                image, prop, camera, 16, 16, IntegrationMethod=method)
            self.assertTrue((evaluations > 0).all(), method)
            self.assertEqual(truncated, 0)
            self.assertLess(np.abs(rgba - expected).max(), 1e-6, method)
        with self.assertRaises(ValueError):
            adaptivevolume.integrate_image(image, prop, camera, 16, 16, MinStep=5.0)

    def test_9_cpu_hostile_input(self):
        """The CPU path refuses what it cannot integrate by name, in both variants, honours
        Ctrl-C, and the next valid call works."""
        image, prop, camera = cpu_scene(32, "MarschnerLobbSpike")
        refused = {"Tolerence": 1e-3, "Tolerance": True, "MinStep": "x",
                   "IntegrationMethod": 42, "ErrorControl": 9, "ReferenceTolerance": 1e-15}
        for name, value in refused.items():
            with self.assertRaises(ValueError) as raised:
                adaptivevolume.integrate_image(image, prop, camera, 4, 4, **{name: value})
            self.assertIn(name, str(raised.exception))
        with self.assertRaises(ValueError) as raised:
            adaptivevolume.integrate_image(image, prop, camera, 4, 0)
        self.assertIn("at least 1 x 1", str(raised.exception))
        with self.assertRaises(ValueError) as raised:
            adaptivevolume.integrate_image(None, prop, camera, 4, 4)
        self.assertIn("No input image data", str(raised.exception))
        # The core's words for an input it cannot read (avr::InputProblem), in both variants.
        pairs = vtkImageData()
        pairs.SetDimensions(4, 4, 4)
        pairs.AllocateScalars(VTK_SIGNED_CHAR, 2)
        with self.assertRaises(ValueError) as raised:
            adaptivevolume.integrate_image(pairs, prop, camera, 4, 4)
        self.assertIn("have 2 components; exactly one is supported", str(raised.exception))
        # A floor at which no step is refined.
        with self.assertRaises(ValueError) as raised:
            adaptivevolume.integrate_image(image, prop, camera, 4, 4, InitialStep=1e8,
                                           MinStep=1e8, MaxStep=1e8)
        self.assertIn("MinStep", str(raised.exception))
        parallel = vtkCamera()
        parallel.DeepCopy(camera)
        parallel.SetViewUp(*np.subtract(camera.GetPosition(), camera.GetFocalPoint()))
        with self.assertRaises(ValueError) as raised:
            adaptivevolume.integrate_image(image, prop, parallel, 4, 4)
        self.assertIn("view up", str(raised.exception))
        # Ctrl-C half a second into a call of a minute or more: interrupted within seconds.
        # Python's own handler, which a shell's background job (SIGINT ignored) lacks.
        inherited = signal.signal(signal.SIGINT, signal.default_int_handler)
        timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
        timer.start()
        start = time.time()
        try:
            with self.assertRaises(KeyboardInterrupt):
                adaptivevolume.integrate_image(image, prop, camera, 256, 256,
                                               IntegrationMethod=0, RiemannStep=0.001)
        finally:
            signal.signal(signal.SIGINT, inherited)
        self.assertLess(time.time() - start, 5.0)
        rgba, evaluations, _ = adaptivevolume.integrate_image(image, prop, camera, 8, 8,
                                                              threads=1)
        self.assertTrue(np.isfinite(rgba).all() and evaluations.sum() > 0)

    def test_13_transfer_reading_warning(self):
        """Both variants warn, in the core's words (avr::TransferReadingWarning), what the
        model joins linearly: a node with a midpoint other than 0.5, and a colour function
        that interpolates in HSV."""
        image, prop, camera = cpu_scene(8, "MarschnerLobbSmooth")

        def said(**settings):
            """What one CPU image warned: through VTK's output window (the compiled variant)
            or Python's warnings (the Python variant)."""
            window = vtkStringOutputWindow()
            previous = vtkOutputWindow.GetInstance()
            vtkOutputWindow.SetInstance(window)
            try:
                with warnings.catch_warnings(record=True) as caught:
                    warnings.simplefilter("always")
                    adaptivevolume.integrate_image(image, prop, camera, 4, 4, **settings)
            finally:
                vtkOutputWindow.SetInstance(previous)
            return window.GetOutput() + " ".join(str(w.message) for w in caught)

        self.assertNotIn("joined linearly", said())
        opacity = prop.GetScalarOpacity(0)
        x, y = [0.0] * 4, [0.0] * 4
        opacity.GetNodeValue(0, x)
        opacity.GetNodeValue(1, y)
        opacity.AddPoint(0.5 * (x[0] + y[0]), 0.5 * (x[1] + y[1]), 0.25, 0.0)
        prop.GetRGBTransferFunction(0).SetColorSpaceToHSV()
        text = said()
        self.assertIn("a midpoint other than 0.5 or a non-zero sharpness are joined linearly",
                      text)
        self.assertIn("interpolates in a space other than RGB", text)

    def test_10_gl_hostile_input(self):
        """The mapper on what a careful user may hand it: opacity above 1 and colours outside
        [0, 1] (clamped between the nodes, as the CPU path, which the image agrees with), a
        step bound past float's integers, and an empty opacity function (the stock ray
        caster, with a reason)."""
        image = adaptivevolume.marschner_lobb(24)
        renderer, window = vtkRenderer(), vtkRenderWindow()
        window.SetSize(32, 32)
        window.AddRenderer(renderer)
        prop = vtkVolumeProperty()
        prop.SetInterpolationTypeToLinear()
        opacity, color = vtkPiecewiseFunction(), vtkColorTransferFunction()
        opacity.AddPoint(0.0, 0.0)
        opacity.AddPoint(1.0, 5.0)
        color.AddRGBPoint(0.0, 2.0, 0.5, -1.0)
        color.AddRGBPoint(1.0, -1.0, 0.5, 3.0)
        prop.SetScalarOpacity(opacity)
        prop.SetColor(color)
        prop.SetScalarOpacityUnitDistance(4.0)
        mapper = vtkAdaptiveVolumeMapper()
        mapper.SetInputData(image)
        mapper.SetMaxStepsPerRay(2 ** 31 - 1)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        adaptivevolume.attach(volume)
        renderer.AddVolume(volume)
        renderer.ResetCamera()
        renderer.GetActiveCamera().Azimuth(30.0)
        renderer.GetActiveCamera().Elevation(20.0)
        renderer.ResetCameraClippingRange()
        gl, _, truncated = adaptivevolume.capture_float(renderer, mapper)
        reference, counted, _ = adaptivevolume.integrate_image(
            image, prop, renderer.GetActiveCamera(), 32, 32, IntegrationMethod=REFERENCE)
        above = adaptivevolume.compare(gl, reference, 0.005 + FLOAT_FLOOR, counted > 0)["above"]
        self.assertEqual(truncated, 0)
        self.assertLessEqual(max(above), 0.001, above)
        self.assertTrue((gl[:, :3] <= gl[:, 3:] + 1e-6).all())
        # A volume a billion voxels from the origin: float positions cannot resolve it (the
        # stock mapper draws nothing either), and the mapper says so.
        log = os.path.join(TEMPORARY, "gl_hostile_input.log")
        output = vtkFileOutputWindow()
        output.SetFileName(log)
        output.FlushOn()
        previous = vtkOutputWindow.GetInstance()
        vtkOutputWindow.SetInstance(output)
        image.SetOrigin(1e9, 0.0, 0.0)
        renderer.ResetCamera()
        window.Render()
        vtkOutputWindow.SetInstance(previous)
        image.SetOrigin(0.0, 0.0, 0.0)
        renderer.ResetCamera()
        with open(log) as text:
            self.assertIn("farther than float positions resolve", text.read())
        # Signed 8-bit scalars that reach -128, which GL's signed texels hold as -127: the
        # compiled mapper uploads them shifted (the random scenes' (1, 912) and (2, 604) check
        # the image), the Python one cannot and says so; not for -127.
        values = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
        unit = (values - values.min()) / (values.max() - values.min())
        said = []
        for low in (-128, -127):
            signed = vtkImageData()
            signed.CopyStructure(image)
            signed.GetPointData().SetScalars(numpy_to_vtk(
                np.round(low + (127 - low) * unit).astype(np.int8), deep=True,
                array_type=VTK_SIGNED_CHAR))
            mapper.SetInputData(signed)
            open(log, "w").close()
            vtkOutputWindow.SetInstance(output)
            window.Render()
            vtkOutputWindow.SetInstance(previous)
            with open(log) as text:
                said.append("signed texels" in text.read())
        self.assertEqual(said, [not adaptivevolume.COMPILED, False])
        mapper.SetInputData(image)
        opacity.RemoveAllPoints()
        window.Render()
        self.assertIn("cannot read", mapper.GetFallbackReason())
        renderer.RemoveAllViewProps()
        window.Finalize()


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
