# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""ParaView's side of the ParaView tests: renders the scene (avr_pvscene) shown as "Adaptive
Volume" and saves one 8-bit screenshot per tolerance. Run by pvbatch (one rank or several under
MPI) or by pvpython connected to a pvserver:

    pvbatch avr_pvrender.py PLUGIN DIR PREFIX [--connect PORT] [--ranks N]

reads DIR/volume.vti and writes PREFIX-EPS.png; with --connect, renders on the pvserver at
localhost:PORT; --ranks checks that the data is split into N pieces.
"""
import argparse
import os
import sys

from paraview import servermanager
from paraview.simple import (Connect, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, Render, SaveScreenshot,
                             Show, XMLImageDataReader)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import avr_pvscene as scene  # noqa: E402


def flat(rows):
    return [value for row in rows for value in row]


def setup_view(pixels=scene.PIXELS):
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = list(pixels)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    # ParaView's default anti-aliasing filters the composited image (it changes pixels along
    # every edge when the image is composited from several ranks).
    view.UseFXAA = 0
    return view


def set_camera(view):
    """The scene's camera, after a first render (which resets the camera)."""
    Render(view)
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = list(scene.CENTER)
    view.CameraPosition = list(scene.POSITION)
    view.CameraViewUp = list(scene.VIEW_UP)
    view.CameraParallelScale = scene.PARALLEL_SCALE


def show_adaptive(source, view):
    """source shown as "Adaptive Volume" with the scene's transfer functions, in RGB."""
    display = Show(source, view)
    display.SetRepresentationType("Adaptive Volume")
    display.ColorArrayName = ["POINTS", scene.ARRAY]
    lut = GetColorTransferFunction(scene.ARRAY)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.Discretize = 0
    lut.RGBPoints = flat(scene.COLOR)
    pwf = GetOpacityTransferFunction(scene.ARRAY)
    pwf.Points = flat((x, a, 0.5, 0.0) for x, a in scene.OPACITY)
    display.LookupTable = lut
    display.ScalarOpacityFunction = pwf
    display.ScalarOpacityUnitDistance = scene.UNIT_DISTANCE
    display.VolumeRenderingMode = "GPU Based"
    return display


def save(view, path):
    SaveScreenshot(path, view, ImageResolution=list(view.ViewSize), TransparentBackground=0)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("plugin")
    parser.add_argument("directory")
    parser.add_argument("prefix")
    parser.add_argument("--connect", type=int)
    parser.add_argument("--ranks", type=int)
    args = parser.parse_args()
    if args.connect:
        Connect("localhost", args.connect)
        LoadPlugin(args.plugin, remote=True, ns=globals())
    LoadPlugin(args.plugin, remote=False, ns=globals())
    if args.ranks:
        pieces = servermanager.ActiveConnection.GetNumberOfDataPartitions()
        if pieces != args.ranks:
            raise RuntimeError("the data is in %d pieces, not %d" % (pieces, args.ranks))
    reader = XMLImageDataReader(FileName=[os.path.join(args.directory, "volume.vti")])
    reader.PointArrayStatus = [scene.ARRAY]
    view = setup_view()
    display = show_adaptive(reader, view)
    set_camera(view)
    for eps in scene.TOLERANCES:
        display.Tolerance = eps
        Render(view)
        save(view, "%s-%g.png" % (args.prefix, eps))


if __name__ == "__main__":
    main()
