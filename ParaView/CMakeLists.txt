# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin: the project's VTK module built again, against ParaView's own VTK (a
# module built against another VTK cannot load into ParaView), static and position-independent,
# and linked into the plugin with the representation that draws with it.
cmake_minimum_required(VERSION 3.16)
include("${CMAKE_CURRENT_SOURCE_DIR}/../Module/AdaptiveVolumeVersion.cmake")
project(AdaptiveVolumeParaView VERSION ${AdaptiveVolume_RELEASE} LANGUAGES C CXX)
include("${CMAKE_CURRENT_SOURCE_DIR}/../Module/AdaptiveVolumeDefaults.cmake")

# ParaView's exported targets name its Python modules: Python first.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(ParaView REQUIRED COMPONENTS RemotingViews)
find_package(glm REQUIRED)

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

set(BUILD_SHARED_LIBS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_subdirectory(../Core core)
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/../Rendering/vtk.module"
  REQUEST_MODULES   AdaptiveVolume::Rendering
  PROVIDES_MODULES  modules
  ENABLE_TESTS      OFF)
vtk_module_build(
  MODULES           ${modules}
  INSTALL_HEADERS   OFF
  PACKAGE           AdaptiveVolumeModule)

# The plugin itself is a shared library ParaView loads.
set(BUILD_SHARED_LIBS ON)
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS              ${plugins}
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  AUTOLOAD             ${plugins})
