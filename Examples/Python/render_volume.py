# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkAdaptiveVolumeMapper in a Python VTK pipeline: the MRI head to a PNG, offscreen. Runs on
Debian's VTK with the compiled module (which needs an X server: the tests start Xvfb) and on
VTK from PyPI with the pip package (OSMesa, no X server):

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/render_volume.py head.png
    VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow python Examples/Python/render_volume.py head.png

A second argument names the head's file, if not Debian's mricron-data's.
"""
import sys

import vtk

import adaptivevolume
from adaptivevolume import vtkAdaptiveVolumeMapper

reader = vtk.vtkNIFTIImageReader()
head = sys.argv[2] if len(sys.argv) > 2 else "/usr/share/mricron/templates/ch2.nii.gz"
reader.SetFileName(head)

prop = vtk.vtkVolumeProperty()
prop.SetInterpolationTypeToLinear()
adaptivevolume.apply_preset("MRIHead", prop, 0, 254)

mapper = vtkAdaptiveVolumeMapper()  # where vtkGPUVolumeRayCastMapper would be
mapper.SetInputConnection(reader.GetOutputPort())
mapper.SetTolerance(0.005)  # per ray, in every channel

volume = vtk.vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
adaptivevolume.attach(volume)  # the Python variant's one extra line (no-op when compiled)
renderer = vtk.vtkRenderer()
renderer.AddVolume(volume)
camera = renderer.GetActiveCamera()
camera.SetPosition(-1, 0, 0)
camera.SetViewUp(0, 0, 1)
renderer.ResetCamera()
window = vtk.vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(256, 256)
window.AddRenderer(renderer)
window.Render()

grab = vtk.vtkWindowToImageFilter()
grab.SetInput(window)
writer = vtk.vtkPNGWriter()
writer.SetInputConnection(grab.GetOutputPort())
writer.SetFileName(sys.argv[1] if len(sys.argv) > 1 else "head.png")
writer.Write()
