# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Memory of the CPU path and the mapper on an n^3 uint8 volume, in one process: resident and
peak (VmRSS, VmHWM) over the input's, after each. The peak is reset once the input is made.

    bash Module/run-python.sh Testing/Benchmarks/avr_memory.py [--size N] [--no-gl]
"""
import argparse
import time

import numpy as np
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkRenderWindow, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factories)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

import adaptivevolume

PIXELS = 64
GIB = 2.0 ** 30


def memory():
    """(resident, peak) in GiB."""
    with open("/proc/self/status") as status:
        fields = dict(line.split(":", 1) for line in status)
    return tuple(int(fields[key].split()[0]) * 1024 / GIB for key in ("VmRSS", "VmHWM"))


def make_volume(n):
    """A smooth 8-bit field, made a slice at a time (no float copy of the whole)."""
    axis = np.arange(n, dtype=np.float32)
    yx = np.cos(axis[:, None] / 50.0) * np.cos(axis[None, :] / 60.0)
    values = np.empty((n, n, n), np.uint8)
    for k in range(n):
        values[k] = 127.5 + 127.5 * np.sin(k / 40.0) * yx
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    array = numpy_to_vtk(values.ravel(), deep=False)
    array.SetName("scalars")
    image.GetPointData().SetScalars(array)
    return image, values  # the array refers to values, which must live as long


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--no-gl", action="store_true", help="the CPU path only")
    args = parser.parse_args()
    n = args.size
    image, values = make_volume(n)
    with open("/proc/self/clear_refs", "w") as refs:
        refs.write("5")  # the peak from here on
    base, _ = memory()
    print("input %d^3 uint8: %.2f GiB; resident %.2f GiB" % (n, values.nbytes / GIB, base))
    prop = vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    adaptivevolume.apply_preset("MRIHead", prop, 0.0, 255.0)
    camera = vtkCamera()
    centre = (n - 1) / 2.0
    camera.SetFocalPoint(centre, centre, centre)
    camera.SetPosition(centre + 2.2 * n, centre + 1.5 * n, centre + 3.0 * n)
    camera.SetClippingRange(0.5 * n, 8.0 * n)
    start = time.time()
    integrator = adaptivevolume.ImageIntegrator(image, prop)  # kept, as a user keeps it
    rgba, evaluations, _ = integrator.render(camera, PIXELS, PIXELS)
    resident, peak = memory()
    print("CPU path, %d^2 rays: %.1f s, %.0f evaluations per ray; resident +%.2f GiB, peak "
          "+%.2f GiB over the input" % (PIXELS, time.time() - start, evaluations.mean(),
                                        resident - base, peak - base))
    if args.no_gl:
        return
    mapper = adaptivevolume.vtkAdaptiveVolumeMapper()
    mapper.SetInputData(image)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetActiveCamera(camera)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(PIXELS, PIXELS)
    window.AddRenderer(renderer)
    adaptivevolume.attach(volume)
    start = time.time()
    image_gl, _, _ = adaptivevolume.capture_float(renderer, mapper)
    after, peak = memory()
    print("mapper, %d^2 pixels: %.1f s; resident +%.2f GiB more (the OpenGL driver's copy of "
          "the texture included), peak +%.2f GiB over the input; GL against CPU: %.1e"
          % (PIXELS, time.time() - start, after - resident, peak - base,
             np.abs(image_gl - rgba).max()))


if __name__ == "__main__":
    main()
