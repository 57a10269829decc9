# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The package on a VTK that the compiled module was built against (e.g. Debian's VTK 9.1):
the compiled classes, and the Python variant's functions on top of them."""
import signal
import threading

from vtkmodules.util.misc import calldata_type
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.vtkCommonDataModel import vtkImageData

from . import AdaptiveVolumeData, AdaptiveVolumeRendering
from .AdaptiveVolumeData import *  # noqa: F401,F403
from .AdaptiveVolumeRendering import *  # noqa: F401,F403
from .AdaptiveVolumeData import vtkAdaptiveVolumePresets, vtkMarschnerLobbSource
from .AdaptiveVolumeRendering import (vtkAdaptiveVolumeFloatCapture,
                                      vtkAdaptiveVolumeImageComparison,
                                      vtkAdaptiveVolumeIntegrator)

# The compiled classes, and the functions both variants have.
__all__ = [name for module in (AdaptiveVolumeData, AdaptiveVolumeRendering)
           for name in dir(module) if name.startswith("vtk")] + [
    "COMPILED", "REFERENCE", "SETTINGS", "CPU_SETTINGS", "PAPER_STEPS", "ImageIntegrator",
    "apply_preset", "attach", "capture_float", "compare", "integrate_image", "marschner_lobb"]

COMPILED = True
REFERENCE = vtkAdaptiveVolumeIntegrator.REFERENCE  # the CPU path's certified integrator
# The settings' names (the core's one list): both classes', and the CPU path's only.
_NAMES = [vtkAdaptiveVolumeIntegrator.GetSettingName(i)
          for i in range(vtkAdaptiveVolumeIntegrator.GetNumberOfSettings())]
SETTINGS = tuple(_NAMES[:vtkAdaptiveVolumeIntegrator.GetNumberOfSharedSettings()])
CPU_SETTINGS = tuple(_NAMES[len(SETTINGS):])


def _paper_steps(tuning):
    steps = [0.0, 0.0, 0.0]
    vtkAdaptiveVolumeIntegrator.GetPaperSteps(tuning, steps)
    return tuple(steps)


# The paper's (InitialStep, MinStep, MaxStep) for its PAPER control, CPU and GPU tunings.
PAPER_STEPS = {"cpu": _paper_steps(vtkAdaptiveVolumeIntegrator.PAPER_CPU_STEPS),
               "gpu": _paper_steps(vtkAdaptiveVolumeIntegrator.PAPER_GPU_STEPS)}


def attach(volume):
    """Nothing to do: the compiled mapper learns its volume when VTK renders it. (The Python
    variant needs this call; one script runs on both.)"""


# The integrator's settings by their VTK names, and their defaults.
_SETTINGS = SETTINGS + CPU_SETTINGS
_DEFAULTS = {name: getattr(vtkAdaptiveVolumeIntegrator(), "Get" + name)() for name in _SETTINGS}


class ImageIntegrator:
    """The CPU path (vtkAdaptiveVolumeIntegrator) over one image and volume property, kept
    between renders; the settings by their VTK names, the defaults for those not given.
    threads: how many VTK's SMP backend integrates with (0: its default; the setting is
    process-wide, as vtkSMPTools.Initialize's). Ctrl-C interrupts a render."""

    def __init__(self, image, prop, threads=0):
        self.integrator = vtkAdaptiveVolumeIntegrator()
        self.integrator.SetInputData(image)
        self.integrator.SetVolumeProperty(prop)
        self.threads = threads

    def render(self, camera, width, height, **settings):
        """(rgba (h*w, 4) float32 premultiplied, evaluations (h*w,), truncated rays)."""
        unknown = set(settings) - set(_SETTINGS)
        if unknown:
            raise ValueError("unknown settings: %s" % ", ".join(sorted(unknown)))
        for name, value in settings.items():
            integer = isinstance(_DEFAULTS[name], int)
            number = hasattr(value, "__index__" if integer else "__float__")
            if isinstance(value, bool) or not number:
                raise ValueError("%s must be %s (got %r)" % (name, "an integer" if integer
                                                            else "a number", value))
        integrator = self.integrator
        values = dict(_DEFAULTS, **settings)
        # Steps widened first, so that no intermediate state is invalid.
        integrator.SetMinStep(min(values["MinStep"], integrator.GetMinStep()))
        integrator.SetMaxStep(max(values["MaxStep"], integrator.GetMaxStep()))
        for name in _SETTINGS:
            getattr(integrator, "Set" + name)(values[name])
            if getattr(integrator, "Get" + name)() != values[name]:
                raise ValueError("%s must be one of the class's constants (got %r)"
                                 % (name, values[name]))  # VTK's Set clamped it
        if self.threads > 0:
            vtkSMPTools.Initialize(self.threads)
        integrator.SetCamera(camera)
        integrator.SetOutputSize(width, height)
        integrator.Modified()  # the camera may have moved without a new one
        _update_interruptible(integrator)
        data = integrator.GetOutput().GetPointData()
        if data.GetArray("RGBA") is None:
            raise ValueError("vtkAdaptiveVolumeIntegrator produced no image")
        return (vtk_to_numpy(data.GetArray("RGBA")).copy(),
                vtk_to_numpy(data.GetArray("Evaluations")).copy(),
                integrator.GetLastTruncatedRays())


def _update_interruptible(algorithm):
    """algorithm.Update(), its errors raised as ValueError with VTK's message, and Ctrl-C
    honoured: the signal's handler runs at the next progress event (a Python call between
    chunks of rows), where it sets AbortExecute; KeyboardInterrupt follows the Update."""
    errors, interrupted = [], []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        errors.append(message.strip())

    def on_interrupt(signum, frame):
        interrupted.append(signum)
        algorithm.AbortExecuteOn()

    observers = [algorithm.AddObserver("ErrorEvent", on_error),
                 algorithm.AddObserver("ProgressEvent", lambda caller, event: None)]
    main = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, on_interrupt) if main else None
    algorithm.AbortExecuteOff()
    try:
        algorithm.Update()
    finally:
        if main:
            signal.signal(signal.SIGINT, previous)
        for observer in observers:
            algorithm.RemoveObserver(observer)
        algorithm.AbortExecuteOff()
    if interrupted:
        raise KeyboardInterrupt
    if errors:
        raise ValueError(errors[-1].split("): ", 1)[-1])  # the text after "class (address): "


def compare(image, reference, tolerance, covered=None, evaluations=None):
    """The error of an RGBA image (pixels, 4) against a reference, measured by
    vtkAdaptiveVolumeImageComparison (the core's rule): per channel R, G, B, A over the covered
    pixels (default: where either image has alpha) the fraction above the tolerance ("above",
    NaN counted there), the "max" and "mean" error; "within", the fraction within it in every
    channel, and "mean_evaluations" of the image's evaluations if given. VTK's error, if any,
    as ValueError."""
    def as_image(rgba, counts):
        rgba = np.asarray(rgba, np.float64)
        data = vtkImageData()
        data.SetDimensions(max(len(rgba), 1), 1, 1)
        data.GetPointData().SetScalars(numpy_to_vtk(rgba.reshape(len(rgba), -1), deep=True))
        if counts is not None:
            array = numpy_to_vtk(np.asarray(counts, np.float64).ravel(), deep=True)
            array.SetName("Evaluations")
            data.GetPointData().AddArray(array)
        return data

    errors = []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        errors.append(message.strip())

    comparison = vtkAdaptiveVolumeImageComparison()
    comparison.AddObserver("ErrorEvent", on_error)
    if not comparison.Compare(as_image(image, evaluations), as_image(reference, covered),
                              tolerance):
        raise ValueError(errors[-1].split("): ", 1)[-1] if errors else "compare failed")
    return {"covered": comparison.GetCoveredPixels(),
            "above": [comparison.GetFractionAbove(c) for c in range(4)],
            "max": [comparison.GetMaxError(c) for c in range(4)],
            "mean": [comparison.GetMeanError(c) for c in range(4)],
            "within": comparison.GetFractionWithin(),
            "mean_evaluations": comparison.GetMeanEvaluations()}


def integrate_image(image, prop, camera, width, height, threads=0, **settings):
    """One image of the CPU path (ImageIntegrator.render, without keeping the integrator)."""
    return ImageIntegrator(image, prop, threads).render(camera, width, height, **settings)


def capture_float(renderer, mapper=None):
    """The renderer's premultiplied RGBA as 32-bit floats (vtkAdaptiveVolumeFloatCapture), and
    with an adaptive mapper its evaluations per pixel and truncated rays (else None, 0)."""
    capture = vtkAdaptiveVolumeFloatCapture()
    capture.SetRenderer(renderer)
    capture.SetMapper(mapper)
    data = capture.Capture().GetPointData()
    rgba = vtk_to_numpy(data.GetArray("RGBA")).copy()
    if mapper is None:
        return rgba, None, 0
    return rgba, vtk_to_numpy(data.GetArray("Evaluations")).copy(), capture.GetTruncatedRays()


def marschner_lobb(size, frequency=6.0, alpha=0.25):
    source = vtkMarschnerLobbSource()
    source.SetSize(size)
    source.SetFrequency(frequency)
    source.SetAlpha(alpha)
    source.Update()
    return source.GetOutput()


def apply_preset(name, prop, low=0.0, high=1.0):
    if not vtkAdaptiveVolumePresets.Apply(name, prop, low, high):
        raise ValueError('Unknown preset "%s".' % name)
    return True
