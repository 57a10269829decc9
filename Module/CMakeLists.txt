# The Python package: the wrapped modules land in <python_destination>/adaptivevolume; the
# package's __init__ goes beside them, in the build tree and when installed.
set(python_package_dir "${CMAKE_BINARY_DIR}/${python_destination}/adaptivevolume")
configure_file(adaptivevolume/__init__.py "${python_package_dir}/__init__.py" COPYONLY)
install(FILES "${python_package_dir}/__init__.py"
  DESTINATION "${python_destination}/adaptivevolume"
  COMPONENT python)

# The package configuration downstream find_package(AdaptiveVolume) reads.
include(CMakePackageConfigHelpers)
set(cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/AdaptiveVolume")
configure_file(AdaptiveVolumeConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${cmake_destination}/AdaptiveVolumeConfig.cmake" @ONLY)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${cmake_destination}/AdaptiveVolumeConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${cmake_destination}/AdaptiveVolumeConfig.cmake"
  "${CMAKE_BINARY_DIR}/${cmake_destination}/AdaptiveVolumeConfigVersion.cmake"
  DESTINATION "${cmake_destination}"
  COMPONENT development)
