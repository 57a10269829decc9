# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The Debian-VTK side of the ParaView tests (Module/run-python.sh runs it):

    prepare DIR [PIXELS]  writes DIR/volume.vti (the scene's volume), DIR/cells.vti and
                          DIR/vectors.vti (inputs the integrator does not model), and
                          DIR/reference.npy, the CPU reference image of the whole volume
                          (rgba, evaluations, and whether the ray crosses the seam), at the
                          scene's image size or PIXELS x PIXELS
    compare DIR EPS PNG   the PNG (a ParaView screenshot on black) against the reference:
                          fails unless 99.9% of covered pixels are within EPS + 1/255
    same PNG PNG          fails unless the two screenshots agree within 1/255
"""
import os
import sys

import numpy as np
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
from vtkmodules.vtkRenderingCore import vtkCamera, vtkColorTransferFunction, vtkVolumeProperty
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.util.numpy_support import vtk_to_numpy

import adaptivevolume
from adaptivevolume import vtkAdaptiveVolumeIntegrator

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import avr_pvscene as scene  # noqa: E402


def volume_property():
    prop = vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    opacity = vtkPiecewiseFunction()
    for x, a in scene.OPACITY:
        opacity.AddPoint(x, a)
    color = vtkColorTransferFunction()
    for x, r, g, b in scene.COLOR:
        color.AddRGBPoint(x, r, g, b)
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    prop.SetScalarOpacityUnitDistance(scene.UNIT_DISTANCE)
    return prop


def camera():
    c = vtkCamera()
    c.ParallelProjectionOn()
    c.SetFocalPoint(scene.CENTER)
    c.SetPosition(scene.POSITION)
    c.SetViewUp(scene.VIEW_UP)
    c.SetParallelScale(scene.PARALLEL_SCALE)
    return c


def write(image, path):
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.Write()


def prepare(directory, pixels=scene.PIXELS):
    os.makedirs(directory, exist_ok=True)
    data = adaptivevolume.marschner_lobb(scene.SIZE)
    write(data, os.path.join(directory, "volume.vti"))
    cells = vtkImageData()
    cells.ShallowCopy(data)
    cells.GetPointData().RemoveArray(scene.ARRAY)
    values = vtkFloatArray()
    values.SetName(scene.ARRAY)
    values.SetNumberOfTuples(cells.GetNumberOfCells())
    values.Fill(0.5)
    cells.GetCellData().SetScalars(values)
    write(cells, os.path.join(directory, "cells.vti"))
    vectors = vtkImageData()
    vectors.ShallowCopy(data)
    three = vtkFloatArray()
    three.SetName(scene.ARRAY)
    three.SetNumberOfComponents(3)
    three.SetNumberOfTuples(data.GetNumberOfPoints())
    three.Fill(0.5)
    vectors.GetPointData().SetScalars(three)
    write(vectors, os.path.join(directory, "vectors.vti"))
    width, height = pixels
    rgba, evaluations, _ = adaptivevolume.integrate_image(
        data, volume_property(), camera(), width, height,
        IntegrationMethod=adaptivevolume.REFERENCE)
    # The rays that meet both halves of the volume, either side of the seam.
    halves = []
    for z0, z1 in ((0, scene.SEAM), (scene.SEAM, scene.SIZE - 1)):
        voi = vtkExtractVOI()
        voi.SetInputData(data)
        voi.SetVOI(0, scene.SIZE - 1, 0, scene.SIZE - 1, z0, z1)
        voi.Update()
        halves.append(adaptivevolume.integrate_image(
            voi.GetOutput(), volume_property(), camera(), width, height,
            IntegrationMethod=vtkAdaptiveVolumeIntegrator.RIEMANN)[1] > 0)
    np.save(os.path.join(directory, "reference.npy"),
            np.column_stack([rgba, evaluations, halves[0] & halves[1]]))


def read_png(path, count=None):
    """The screenshot's RGB in [0, 1], rows bottom-up as VTK's images and the reference; with
    count, checked to hold that many pixels."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()) / 255.0
    if count is not None and len(pixels) != count:
        raise SystemExit("%s: %d pixels, not %d" % (path, len(pixels), count))
    return pixels[:, :3]


def errors(directory, path):
    """The screenshot's largest channel error per pixel against the reference, and the masks
    of the covered pixels and of those whose rays cross the seam."""
    table = np.load(os.path.join(directory, "reference.npy"))
    error = np.abs(read_png(path, len(table)) - table[:, :3]).max(axis=1)
    return error, table[:, 4] > 0, table[:, 5] > 0


def compare(directory, eps, path):
    each, covered, crossing = errors(directory, path)
    error = each[covered]
    within = (error <= eps + scene.QUANTUM).mean()
    print("%s: eps %g: %.2f%% of %d covered pixels within eps + 1/255; max error %.4f, "
          "mean %.5f; on the %d rays crossing the seam z = %d: max %.4f" % (
              os.path.basename(path), eps, 100 * within, covered.sum(), error.max(),
              error.mean(), crossing.sum(), scene.SEAM, each[crossing].max()))
    return within >= 0.999


def same(first, second):
    one = read_png(first)
    difference = np.abs(one - read_png(second, len(one))).max()
    print("%s against %s: max difference %.4f" % (os.path.basename(first),
                                                   os.path.basename(second), difference))
    return difference <= scene.QUANTUM


if __name__ == "__main__":
    command, arguments = sys.argv[1], sys.argv[2:]
    if command == "prepare":
        prepare(arguments[0], *([(int(arguments[1]),) * 2] if len(arguments) > 1 else []))
        ok = True
    elif command == "compare":
        ok = compare(arguments[0], float(arguments[1]), arguments[2])
    elif command == "same":
        ok = same(arguments[0], arguments[1])
    else:
        raise SystemExit(__doc__)
    sys.exit(0 if ok else 1)
