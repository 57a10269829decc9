set(classes
  vtkAdaptiveVolumePresets
  vtkMarschnerLobbSource)

vtk_module_add_module(AdaptiveVolume::Data
  CLASSES ${classes})
