# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
include("${CMAKE_CURRENT_SOURCE_DIR}/Module/AdaptiveVolumeVersion.cmake")
project(AdaptiveVolume VERSION ${AdaptiveVolume_RELEASE} LANGUAGES C CXX)
include("${CMAKE_CURRENT_SOURCE_DIR}/Module/AdaptiveVolumeDefaults.cmake")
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
  RenderingFreeType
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

# The data the head tests and the benchmark's head scenes read: Debian's mricron-data (which
# Module/setup.sh installs). Tests that need it are skipped with a message where it is absent;
# Module/setup.sh exports it to the scripts as the environment variable of the same name.
find_path(AdaptiveVolume_MRI_DIR ch2.nii.gz
  PATHS /usr/share/mricron/templates
  DOC "Folder holding the MRI templates ch2.nii.gz and ch2better.nii.gz")

# The VTK-free numerical core, a library of its own that the VTK modules link.
add_subdirectory(Core)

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

# Each module's tests are in its own Testing/ folder.
vtk_module_build(
  MODULES             ${modules}
  PACKAGE             AdaptiveVolume
  INSTALL_EXPORT      AdaptiveVolume
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/AdaptiveVolume"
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

# The Python package's files beside the wrapped modules, and the find_package files.
add_subdirectory(Python)
add_subdirectory(Module)

add_subdirectory(Examples)

if (BUILD_TESTING)
  # The core's unit tests, and the tests of the whole: installing, the benchmark's quick mode.
  add_subdirectory(Core/Testing)
  add_subdirectory(Testing)
  ExternalData_Add_Target(AdaptiveVolumeTestData)
endif ()
