"""vtkAdaptiveVolumeMapper in a Python VTK pipeline: the MRI head to a PNG, offscreen.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/render_volume.py head.png

Needs an X server on Debian's VTK 9.1 (Examples/run-demo.sh and the tests start Xvfb).
"""
import sys

import vtk
from adaptivevolume import vtkAdaptiveVolumeMapper, vtkAdaptiveVolumePresets

reader = vtk.vtkNIFTIImageReader()
reader.SetFileName("/usr/share/mricron/templates/ch2.nii.gz")  # Debian's mricron-data

prop = vtk.vtkVolumeProperty()
prop.SetInterpolationTypeToLinear()
vtkAdaptiveVolumePresets.Apply("MRIHead", prop, 0, 254)

mapper = vtkAdaptiveVolumeMapper()  # where vtkGPUVolumeRayCastMapper would be
mapper.SetInputConnection(reader.GetOutputPort())
mapper.SetTolerance(0.005)  # per ray, in every channel

volume = vtk.vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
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
