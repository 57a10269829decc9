# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The MRI head in ParaView, shown as "Adaptive Volume" at a tolerance of 0.005 beside the
stock "Volume" representation, written as one labelled side-by-side PNG. Run by run-head.sh:

    [mpirun -np N] pvbatch head_side_by_side.py PLUGIN DIR OUTPUT.png

with DIR as head_scene.py writes it (head.vti, head-transfer.json)."""
import json
import os
import sys

from paraview.simple import (AssignViewToLayout, CreateLayout, CreateView,
                             GetColorTransferFunction, GetOpacityTransferFunction, LoadPlugin,
                             Render, SaveScreenshot, Show, Text, XMLImageDataReader)

TOLERANCE = 0.005
VIEW_SIZE = [400, 460]

plugin, directory, output = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())
with open(os.path.join(directory, "head-transfer.json")) as f:
    transfer = json.load(f)
head = XMLImageDataReader(FileName=[os.path.join(directory, "head.vti")])

lut = GetColorTransferFunction(transfer["array"])
lut.AutomaticRescaleRangeMode = "Never"
lut.ColorSpace = "RGB"  # what the adaptive model integrates
lut.Discretize = 0
lut.RGBPoints = transfer["color"]
pwf = GetOpacityTransferFunction(transfer["array"])
pwf.Points = transfer["opacity"]

layout = CreateLayout("Adaptive against stock")
views = []
for representation, label in (
        ("Adaptive Volume", "Adaptive Volume (coupled, budget), tolerance %g" % TOLERANCE),
        ("Volume", "Volume (ParaView's stock ray caster)")):
    view = CreateView("RenderView")
    AssignViewToLayout(view=view, layout=layout, hint=len(views))
    view.ViewSize = VIEW_SIZE
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    view.UseFXAA = 0
    display = Show(head, view)
    display.SetRepresentationType(representation)
    display.ColorArrayName = ["POINTS", transfer["array"]]
    display.LookupTable = lut
    display.ScalarOpacityFunction = pwf
    if representation == "Adaptive Volume":
        display.Tolerance = TOLERANCE
    text = Show(Text(Text=label), view)
    text.WindowLocation = "Upper Center"
    text.FontSize = 14
    Render(view)
    # Face on, from the front of the head (the NIfTI frame: +y anterior, +z up).
    camera = view.GetActiveCamera()
    camera.SetViewUp(0.0, 0.0, 1.0)
    center = camera.GetFocalPoint()
    camera.SetPosition(center[0], center[1] + 3.0 * camera.GetDistance(), center[2])
    view.ResetCamera()
    views.append(view)
SaveScreenshot(output, layout, ImageResolution=[2 * VIEW_SIZE[0], VIEW_SIZE[1]],
               TransparentBackground=0)
