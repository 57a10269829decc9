"""The package on a VTK that the compiled module was built against (e.g. Debian's VTK 9.1):
the compiled classes, and the Python variant's functions on top of them."""
import signal
import threading

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkSMPTools

from . import AdaptiveVolumeData, AdaptiveVolumeRendering
from .AdaptiveVolumeData import *  # noqa: F401,F403
from .AdaptiveVolumeRendering import *  # noqa: F401,F403
from .AdaptiveVolumeData import vtkAdaptiveVolumePresets, vtkMarschnerLobbSource
from .AdaptiveVolumeRendering import vtkAdaptiveVolumeFloatCapture, vtkAdaptiveVolumeIntegrator

# The compiled classes, and the functions both variants have.
__all__ = [name for module in (AdaptiveVolumeData, AdaptiveVolumeRendering)
           for name in dir(module) if name.startswith("vtk")] + [
    "COMPILED", "REFERENCE", "ImageIntegrator", "apply_preset", "attach", "capture_float",
    "integrate_image", "marschner_lobb"]

COMPILED = True
REFERENCE = vtkAdaptiveVolumeIntegrator.REFERENCE  # the CPU path's certified integrator


def attach(volume):
    """Nothing to do: the compiled mapper learns its volume when VTK renders it. (The Python
    variant needs this call; one script runs on both.)"""


# The integrator's settings by their VTK names, and their defaults.
_SETTINGS = ("IntegrationMethod", "ErrorControl", "RiemannPlacement", "Tolerance",
             "InitialStep", "MinStep", "MaxStep", "RiemannStep", "ReferenceTolerance",
             "MaxStepsPerRay")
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
