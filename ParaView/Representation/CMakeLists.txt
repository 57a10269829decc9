# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(AdaptiveVolumeRepresentation
  CLASSES vtkAdaptiveVolumeRepresentation)
# The panel's defaults are the core's: a program built from its header prints them, and the
# server-manager XML is configured with them (configure runs again when the header changes).
set(core_dir "${CMAKE_CURRENT_SOURCE_DIR}/../../Core")
try_run(defaults_ran defaults_built "${CMAKE_CURRENT_BINARY_DIR}/defaults"
  "${CMAKE_CURRENT_SOURCE_DIR}/avrPrintDefaults.cxx"
  CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${core_dir}"
  CXX_STANDARD 17
  COMPILE_OUTPUT_VARIABLE defaults_log
  RUN_OUTPUT_VARIABLE defaults)
if (NOT defaults_built OR NOT defaults_ran EQUAL 0)
  message(FATAL_ERROR "Could not print the core's defaults for the XML:\n${defaults_log}")
endif ()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${core_dir}/avrIntegrator.h")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/defaults.cmake" "${defaults}")
include("${CMAKE_CURRENT_BINARY_DIR}/defaults.cmake")
configure_file(AdaptiveVolumeRepresentation.xml.in AdaptiveVolumeRepresentation.xml @ONLY)
paraview_add_server_manager_xmls(
  XMLS "${CMAKE_CURRENT_BINARY_DIR}/AdaptiveVolumeRepresentation.xml")
# The core's constants (the paper's step tunings): its headers only, its code is the module's.
vtk_module_include(AdaptiveVolumeRepresentation PRIVATE
  "$<TARGET_PROPERTY:AdaptiveVolumeCore,INTERFACE_INCLUDE_DIRECTORIES>")
