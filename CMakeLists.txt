# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(AdaptiveVolume VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
# VTK modules are shared libraries here, so that the Python wrapping can load them.
set(BUILD_SHARED_LIBS ON)
include(CTest)

# Debian's VTK links some test-side modules to MPI (a C library) without finding it itself.
find_package(MPI COMPONENTS C QUIET)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  CommonExecutionModel
  CommonMath
  CommonSystem
  IOImage
  RenderingCore
  RenderingOpenGL2
  RenderingVolume
  RenderingVolumeOpenGL2
  WrappingPythonCore
  Python
  OPTIONAL_COMPONENTS
  FiltersSources
  ImagingCore
  InteractionStyle
  TestingCore
  TestingRendering)
find_package(glm REQUIRED)

if (BUILD_TESTING)
  # vtk_add_test_cxx goes through ExternalData; every baseline is a real file in the tree.
  include(ExternalData)
  set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
endif ()

vtk_module_find_modules(module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering"
  "${CMAKE_CURRENT_SOURCE_DIR}/Data")
vtk_module_scan(
  MODULE_FILES      ${module_files}
  REQUEST_MODULES   AdaptiveVolume::Rendering AdaptiveVolume::Data
  PROVIDES_MODULES  modules
  ENABLE_TESTS      "${BUILD_TESTING}")

# Where the Python package goes (the Python tests, added by vtk_module_build, need it).
vtk_module_python_default_destination(python_destination)

# The tests live in the top-level Testing/, which is ../Testing seen from Rendering/ (and
# does not exist seen from Data/Generators/, so it is added once).
vtk_module_build(
  MODULES             ${modules}
  PACKAGE             AdaptiveVolume
  INSTALL_EXPORT      AdaptiveVolume
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/AdaptiveVolume"
  TEST_DIRECTORY_NAME "../Testing"
  TEST_DATA_TARGET    AdaptiveVolumeTestData
  TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")

vtk_module_wrap_python(
  MODULES             ${modules}
  TARGET              AdaptiveVolume::Python
  WRAPPED_MODULES     wrapped_modules
  PYTHON_PACKAGE      adaptivevolume
  MODULE_DESTINATION  "${python_destination}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/AdaptiveVolume"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_EXPORT      AdaptiveVolumePython
  BUILD_STATIC        OFF)

# Packaging: the Python package's __init__ and the find_package(AdaptiveVolume) files.
add_subdirectory(Module)

add_subdirectory(Examples)

if (BUILD_TESTING)
  ExternalData_Add_Target(AdaptiveVolumeTestData)
endif ()
