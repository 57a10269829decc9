"""The package on a VTK that the compiled module was built against (e.g. Debian's VTK 9.1):
the compiled classes, and the Python variant's functions on top of them."""
from vtkmodules.util.numpy_support import vtk_to_numpy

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
    between renders; the settings by their VTK names, the defaults for those not given."""

    def __init__(self, image, prop):
        self.integrator = vtkAdaptiveVolumeIntegrator()
        self.integrator.SetInputData(image)
        self.integrator.SetVolumeProperty(prop)

    def render(self, camera, width, height, **settings):
        """(rgba (h*w, 4) float32 premultiplied, evaluations (h*w,), truncated rays)."""
        unknown = set(settings) - set(_SETTINGS)
        if unknown:
            raise ValueError("unknown settings: %s" % ", ".join(sorted(unknown)))
        integrator = self.integrator
        values = dict(_DEFAULTS, **settings)
        # Steps widened first, so that no intermediate state is invalid.
        integrator.SetMinStep(min(values["MinStep"], integrator.GetMinStep()))
        integrator.SetMaxStep(max(values["MaxStep"], integrator.GetMaxStep()))
        for name in _SETTINGS:
            getattr(integrator, "Set" + name)(values[name])
        integrator.SetCamera(camera)
        integrator.SetOutputSize(width, height)
        integrator.Modified()  # the camera may have moved without a new one
        integrator.Update()
        data = integrator.GetOutput().GetPointData()
        if data.GetArray("RGBA") is None:
            raise ValueError("vtkAdaptiveVolumeIntegrator produced no image (see its error)")
        return (vtk_to_numpy(data.GetArray("RGBA")).copy(),
                vtk_to_numpy(data.GetArray("Evaluations")).copy(),
                integrator.GetLastTruncatedRays())


def integrate_image(image, prop, camera, width, height, **settings):
    """One image of the CPU path (ImageIntegrator.render, without keeping the integrator)."""
    return ImageIntegrator(image, prop).render(camera, width, height, **settings)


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
