# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The VTK-free numerical core (C++17 and GLM): the model, the integrators, the reference, the
# image loop and what the GLSL is composed of. An object library: the VTK module, the pip
# extension and the sanitizer build each compile it into themselves.
add_library(AdaptiveVolumeCore OBJECT
  avrBudget.cxx
  avrConstants.h
  avrImage.cxx
  avrImage.h
  avrIntegrator.cxx
  avrIntegrator.h
  avrMarschnerLobb.h
  avrModel.cxx
  avrModel.h
  avrPresets.h
  avrReference.cxx
  avrShaderInputs.cxx
  avrShaderInputs.h)
set_target_properties(AdaptiveVolumeCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(AdaptiveVolumeCore PUBLIC cxx_std_17)
target_include_directories(AdaptiveVolumeCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(AdaptiveVolumeCore PUBLIC glm::glm)
