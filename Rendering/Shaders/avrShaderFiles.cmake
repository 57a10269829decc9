# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The mapper's GLSL and the core's constants it pastes in: the one list the VTK module encodes
# into its library (Rendering/CMakeLists.txt) and the pip package installs beside its Python
# class (Python/pip/CMakeLists.txt).
set(avr_shader_files
  "${CMAKE_CURRENT_LIST_DIR}/avrBudget.glsl"
  "${CMAKE_CURRENT_LIST_DIR}/avrModel.glsl"
  "${CMAKE_CURRENT_LIST_DIR}/avrPaper.glsl"
  "${CMAKE_CURRENT_LIST_DIR}/avrProxy.glsl"
  "${CMAKE_CURRENT_LIST_DIR}/avrRayCast.glsl"
  "${CMAKE_CURRENT_LIST_DIR}/avrRiemann.glsl"
  "${CMAKE_CURRENT_LIST_DIR}/../../Core/avrConstants.h")
