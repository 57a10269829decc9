paraview_add_plugin(AdaptiveVolume
  VERSION "${PROJECT_VERSION}"
  MODULES AdaptiveVolumeRepresentation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Representation/vtk.module"
  # The Qt help it would generate needs Qt development files; pvpython and pvbatch show none.
  XML_DOCUMENTATION OFF)
