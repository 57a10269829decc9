# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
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
