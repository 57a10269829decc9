# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkAdaptiveVolumePresets
  vtkMarschnerLobbSource)

vtk_module_add_module(AdaptiveVolume::Data
  CLASSES ${classes})
# The formula and the presets' table are the core's (avrMarschnerLobb.h, avrPresets.h):
# headers only, so the core's objects stay in AdaptiveVolume::Rendering alone.
vtk_module_include(AdaptiveVolume::Data
  PRIVATE "$<TARGET_PROPERTY:AdaptiveVolumeCore,INTERFACE_INCLUDE_DIRECTORIES>")
