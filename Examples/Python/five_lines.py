# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
import vtk, adaptivevolume  # run with VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow on PyPI's vtk
mapper = adaptivevolume.vtkAdaptiveVolumeMapper(); mapper.SetInputData(adaptivevolume.marschner_lobb(64))
volume = vtk.vtkVolume(); volume.SetMapper(mapper); adaptivevolume.attach(volume); volume.GetProperty().SetInterpolationTypeToLinear(); adaptivevolume.apply_preset("MarschnerLobbSmooth", volume.GetProperty())
renderer = vtk.vtkRenderer(); renderer.AddVolume(volume); window = vtk.vtkRenderWindow(); window.SetOffScreenRendering(1); window.AddRenderer(renderer); window.Render()
grab = vtk.vtkWindowToImageFilter(); grab.SetInput(window); png = vtk.vtkPNGWriter(); png.SetInputConnection(grab.GetOutputPort()); png.SetFileName("volume.png"); png.Write()
