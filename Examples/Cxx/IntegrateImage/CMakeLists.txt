# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# A downstream project: find the installed module with find_package and use it in a pipeline.
cmake_minimum_required(VERSION 3.16)
project(IntegrateImage LANGUAGES C CXX)

find_package(MPI COMPONENTS C QUIET) # see the module's own CMakeLists.txt
find_package(AdaptiveVolume REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore IOImage ImagingCore RenderingCore)

add_executable(IntegrateImage IntegrateImage.cxx)
target_link_libraries(IntegrateImage PRIVATE
  AdaptiveVolume::Rendering AdaptiveVolume::Data
  VTK::CommonCore VTK::IOImage VTK::ImagingCore VTK::RenderingCore)
vtk_module_autoinit(TARGETS IntegrateImage MODULES AdaptiveVolume::Rendering VTK::RenderingCore)
