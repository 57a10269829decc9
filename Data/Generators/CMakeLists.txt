# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkAdaptiveVolumePresets
  vtkMarschnerLobbSource)

vtk_module_add_module(AdaptiveVolume::Data
  CLASSES ${classes})
