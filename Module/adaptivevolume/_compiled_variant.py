"""The package on a VTK that the compiled module was built against (e.g. Debian's VTK 9.1):
the compiled classes, and the Python variant's functions on top of them."""
from vtkmodules.util.numpy_support import vtk_to_numpy

from .AdaptiveVolumeData import *  # noqa: F401,F403
from .AdaptiveVolumeRendering import *  # noqa: F401,F403
from .AdaptiveVolumeData import vtkAdaptiveVolumePresets, vtkMarschnerLobbSource
from .AdaptiveVolumeRendering import vtkAdaptiveVolumeFloatCapture, vtkAdaptiveVolumeIntegrator

COMPILED = True


def attach(volume):
    """Nothing to do: the compiled mapper learns its volume when VTK renders it. (The Python
    variant needs this call; one script runs on both.)"""


def integrate_image(image, prop, camera, width, height, **settings):
    """The CPU path (vtkAdaptiveVolumeIntegrator): (rgba (h*w, 4) float32, evaluations (h*w,),
    truncated rays)."""
    integrator = vtkAdaptiveVolumeIntegrator()
    integrator.SetInputData(image)
    integrator.SetVolumeProperty(prop)
    integrator.SetCamera(camera)
    integrator.SetOutputSize(width, height)
    for name, value in settings.items():
        getattr(integrator, "Set" + name)(value)
    integrator.Update()
    data = integrator.GetOutput().GetPointData()
    if data.GetArray("RGBA") is None:
        raise ValueError("vtkAdaptiveVolumeIntegrator produced no image (see its error above)")
    return (vtk_to_numpy(data.GetArray("RGBA")).copy(),
            vtk_to_numpy(data.GetArray("Evaluations")).copy(),
            integrator.GetLastTruncatedRays())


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
