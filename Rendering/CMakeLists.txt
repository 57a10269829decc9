# The VTK-free numerical core, built once and shared by the module and its unit test.
add_subdirectory(Core)

set(classes
  vtkAdaptiveVolumeImageComparison
  vtkAdaptiveVolumeIntegrator)

vtk_module_add_module(AdaptiveVolume::Rendering
  CLASSES ${classes})
vtk_module_link(AdaptiveVolume::Rendering
  PRIVATE AdaptiveVolumeCore)
