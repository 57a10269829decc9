# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
paraview_add_plugin(AdaptiveVolume
  VERSION "${PROJECT_VERSION}"
  MODULES AdaptiveVolumeRepresentation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Representation/vtk.module"
  # The Qt help it would generate needs Qt development files; pvpython and pvbatch show none.
  XML_DOCUMENTATION OFF)
