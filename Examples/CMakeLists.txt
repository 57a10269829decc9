# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The main job of the README: render the default dataset with the GPU mapper, beside the CPU
# reference.
add_executable(AdaptiveVolumeDemo Cxx/AdaptiveVolumeDemo.cxx)
target_link_libraries(AdaptiveVolumeDemo PRIVATE
  AdaptiveVolume::Rendering
  AdaptiveVolume::Data
  VTK::CommonCore
  VTK::CommonSystem
  VTK::IOImage
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
# FreeType draws the picture's labels.
vtk_module_autoinit(TARGETS AdaptiveVolumeDemo
  MODULES VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
