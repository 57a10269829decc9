# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# find_package(AdaptiveVolume) from a downstream project, against an installed copy.
add_test(NAME AdaptiveVolumeInstall-FindPackage
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/FindPackage"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestFindPackage.cmake")
