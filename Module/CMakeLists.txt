# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The Python package: the wrapped modules land in <python_destination>/adaptivevolume; the
# package's Python files go beside them, in the build tree and when installed. (The pip
# package, Module/Python, installs the same files beside its own extension instead.)
set(python_package_dir "${CMAKE_BINARY_DIR}/${python_destination}/adaptivevolume")
file(GLOB python_package_files RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/adaptivevolume"
  CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/adaptivevolume/*.py")
foreach (file IN LISTS python_package_files)
  configure_file("adaptivevolume/${file}" "${python_package_dir}/${file}" COPYONLY)
  install(FILES "${python_package_dir}/${file}"
    DESTINATION "${python_destination}/adaptivevolume"
    COMPONENT python)
endforeach ()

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
