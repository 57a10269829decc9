# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# A downstream project: vtkAdaptiveVolumeMapper in place of vtkGPUVolumeRayCastMapper.
cmake_minimum_required(VERSION 3.16)
project(RenderVolume LANGUAGES C CXX)

find_package(MPI COMPONENTS C QUIET) # see the module's own CMakeLists.txt
find_package(AdaptiveVolume REQUIRED)
find_package(VTK REQUIRED COMPONENTS
  CommonCore IOImage RenderingCore RenderingOpenGL2 RenderingVolumeOpenGL2)

add_executable(RenderVolume RenderVolume.cxx)
target_link_libraries(RenderVolume PRIVATE
  AdaptiveVolume::Rendering AdaptiveVolume::Data
  VTK::CommonCore VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS RenderVolume
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
