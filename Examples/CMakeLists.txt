# The main job of the README: render the default dataset with the CPU path.
add_executable(AdaptiveVolumeDemo Cxx/AdaptiveVolumeDemo.cxx)
target_link_libraries(AdaptiveVolumeDemo PRIVATE
  AdaptiveVolume::Rendering
  AdaptiveVolume::Data
  VTK::CommonCore
  VTK::CommonSystem
  VTK::IOImage
  VTK::RenderingCore)
