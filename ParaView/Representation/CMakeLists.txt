# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(AdaptiveVolumeRepresentation
  CLASSES vtkAdaptiveVolumeRepresentation)
paraview_add_server_manager_xmls(
  XMLS AdaptiveVolumeRepresentation.xml)
# The core's constants (the paper's step tunings): its headers only, its code is the module's.
vtk_module_include(AdaptiveVolumeRepresentation PRIVATE
  "$<TARGET_PROPERTY:AdaptiveVolumeCore,INTERFACE_INCLUDE_DIRECTORIES>")
