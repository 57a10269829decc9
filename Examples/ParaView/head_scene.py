# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The MRI head for the ParaView example, on Debian's VTK (ParaView 5.11 reads no .nii.gz):
writes DIR/head.vti and DIR/head-transfer.json, the project's "MRIHead" preset over the data's
range. Run as: bash Module/run-python.sh Examples/ParaView/head_scene.py DIR"""
import json
import os
import sys

from vtkmodules.vtkIOImage import vtkNIFTIImageReader
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
from vtkmodules.vtkRenderingCore import vtkVolumeProperty

import adaptivevolume

HEAD = "/usr/share/mricron/templates/ch2.nii.gz"  # Debian's mricron-data
PRESET = "MRIHead"

directory = sys.argv[1]
os.makedirs(directory, exist_ok=True)
reader = vtkNIFTIImageReader()
reader.SetFileName(HEAD)
reader.Update()
head = reader.GetOutput()
head.GetPointData().GetScalars().SetName("T1")
writer = vtkXMLImageDataWriter()
writer.SetInputData(head)
writer.SetFileName(os.path.join(directory, "head.vti"))
writer.Write()

prop = vtkVolumeProperty()
adaptivevolume.apply_preset(PRESET, prop, *head.GetPointData().GetScalars().GetRange())
opacity, color = prop.GetScalarOpacity(), prop.GetRGBTransferFunction()
transfer = {"array": "T1", "opacity": [], "color": []}
for i in range(opacity.GetSize()):
    nodes = [0.0] * 4  # x, value, midpoint, sharpness: ParaView's Points, as they are
    opacity.GetNodeValue(i, nodes)
    transfer["opacity"] += nodes
for i in range(color.GetSize()):
    nodes = [0.0] * 6  # x, r, g, b, midpoint, sharpness: ParaView's RGBPoints take x, r, g, b
    color.GetNodeValue(i, nodes)
    transfer["color"] += nodes[:4]
with open(os.path.join(directory, "head-transfer.json"), "w") as f:
    json.dump(transfer, f)
