# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The package on VTK from PyPI: the Python mapper, and the CPU path and test data from the
numerical core (adaptivevolume._core), with the compiled variant's functions."""
import numpy as np
from vtkmodules.vtkCommonCore import VTK_FLOAT
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction
from vtkmodules.vtkRenderingOpenGL2 import (vtkFramebufferPass, vtkRenderStepsPass,
                                            vtkTextureObject)
from vtkmodules.util.numpy_support import numpy_to_vtk

from . import _core, _scene
from ._mapper import vtkAdaptiveVolumeMapper

# The Python class, and the functions both variants have.
__all__ = ["vtkAdaptiveVolumeMapper", "COMPILED", "REFERENCE", "SETTINGS", "CPU_SETTINGS",
           "PAPER_STEPS", "ImageIntegrator", "apply_preset", "attach", "capture_float",
           "compare", "integrate_image", "marschner_lobb"]

COMPILED = False
REFERENCE = _core.REFERENCE  # IntegrationMethod of the CPU path's certified integrator
# The settings' names (the core's one list): both classes', and the CPU path's only.
SETTINGS = tuple(name for name, _, cpu_only in _core.settings() if not cpu_only)
CPU_SETTINGS = tuple(name for name, _, cpu_only in _core.settings() if cpu_only)
# The paper's (InitialStep, MinStep, MaxStep) for its PAPER control, CPU and GPU tunings.
PAPER_STEPS = {"cpu": _core.PAPER_CPU_STEPS, "gpu": _core.PAPER_GPU_STEPS}


def attach(volume):
    """Tells the volume's adaptive mapper which volume it draws: the one extra line the Python
    variant needs (VTK calls no Python override, and a mapper does not know its volume)."""
    mapper = volume.GetMapper()
    if isinstance(mapper, vtkAdaptiveVolumeMapper):
        mapper.attach(volume)


class ImageIntegrator:
    """The CPU path over one image and volume property: one ray per pixel centre of a camera's
    image as a vtkRenderer of that size places them, the settings by their VTK names (the
    integrator's defaults for those not given; IntegrationMethod=3 is the reference). The
    core's copy of the scene is kept between renders. threads: how many to integrate with
    (0: one per core this process may run on). Ctrl-C interrupts a render."""

    def __init__(self, image, prop, threads=0):
        self.image, self.prop, self.threads = image, prop, threads
        self._cache = _scene.SceneCache()

    def render(self, camera, width, height, **settings):
        """(rgba (h*w, 4) float32 premultiplied, evaluations (h*w,), truncated rays), rows
        bottom-up as VTK's images; ValueError on what cannot be integrated."""
        self._cache.update(self.image, self.prop)
        rgba, evaluations, truncated = self._cache.scene.integrate(
            _scene.ndc_to_world(camera, width, height), width, height, settings, self.threads)
        return rgba.reshape(-1, 4), evaluations.reshape(-1), truncated


def compare(image, reference, tolerance, covered=None, evaluations=None):
    """The error of an RGBA image (pixels, 4) against a reference, as
    vtkAdaptiveVolumeImageComparison measures it (the core's rule): per channel R, G, B, A over
    the covered pixels (default: where either image has alpha) the fraction above the
    tolerance ("above", NaN counted there), the "max" and "mean" error; "within", the fraction
    within it in every channel, and "mean_evaluations" of the image's evaluations if given."""
    def per_pixel(values):
        return None if values is None else np.asarray(values, np.float64).ravel()
    return _core.compare(np.asarray(image, np.float64), np.asarray(reference, np.float64),
                         tolerance, per_pixel(covered), per_pixel(evaluations))


def integrate_image(image, prop, camera, width, height, threads=0, **settings):
    """One image of the CPU path (ImageIntegrator.render, without keeping the scene)."""
    return ImageIntegrator(image, prop, threads).render(camera, width, height, **settings)


def _render_float(renderer):
    window = renderer.GetRenderWindow()
    # An ordinary frame first: a GPU mapper draws nothing through a framebuffer pass before
    # it has drawn once without one (VTK 9.1 to 9.7).
    window.Render()
    framebuffer = vtkFramebufferPass()
    framebuffer.SetColorFormat(vtkTextureObject.Float32)
    framebuffer.SetDelegatePass(vtkRenderStepsPass())
    previous = renderer.GetPass()
    renderer.SetPass(framebuffer)
    window.Render()
    renderer.SetPass(previous)
    window.MakeCurrent()
    texture = framebuffer.GetColorTexture()
    width, height = texture.GetWidth(), texture.GetHeight()
    rgba = np.zeros((height, width, 4), np.float32)
    texture.Download().Download2D(VTK_FLOAT, rgba, [width, height], 4, [0, 0])
    framebuffer.ReleaseGraphicsResources(window)
    return rgba.reshape(-1, 4)


def capture_float(renderer, mapper=None):
    """The renderer's premultiplied RGBA as 32-bit floats (h*w, 4), and with an adaptive mapper
    its evaluations per pixel and truncated rays (else None, 0)."""
    rgba = _render_float(renderer)
    if mapper is None:
        return rgba, None, 0
    was = mapper.GetEvaluationOutput()
    mapper.EvaluationOutputOn()
    counts = _render_float(renderer)
    mapper.SetEvaluationOutput(was)
    return rgba, counts[:, 0].astype(np.int32), int((counts[:, 2] < 0).sum())


def marschner_lobb(size, frequency=6.0, alpha=0.25):
    """The Marschner-Lobb test volume as vtkMarschnerLobbSource makes it (float, spacing 1)."""
    image = vtkImageData()
    image.SetDimensions(size, size, size)
    values = numpy_to_vtk(_core.marschner_lobb(size, frequency, alpha).ravel(), deep=True)
    values.SetName("MarschnerLobb")
    image.GetPointData().SetScalars(values)
    return image


def apply_preset(name, prop, low=0.0, high=1.0):
    """Sets a named preset (vtkAdaptiveVolumePresets) on a vtkVolumeProperty over [low, high]."""
    for preset in _core.presets():
        if preset["name"] == name:
            opacity = vtkPiecewiseFunction()
            for x, a in preset["opacity"]:
                opacity.AddPoint(low + (high - low) * x, a)
            color = vtkColorTransferFunction()
            color.SetColorSpaceToRGB()
            for x, r, g, b in preset["color"]:
                color.AddRGBPoint(low + (high - low) * x, r, g, b)
            prop.SetScalarOpacity(opacity)
            prop.SetColor(color)
            prop.SetScalarOpacityUnitDistance(preset["unit_distance"])
            return True
    raise ValueError('Unknown preset "%s".' % name)
