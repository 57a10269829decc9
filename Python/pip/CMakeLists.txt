# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The pip package (pyproject.toml at the top): the numerical core as the extension
# adaptivevolume._core, the package's Python files, and the mapper's GLSL as package data,
# from the same files the VTK module builds from. Needs no VTK SDK: PyPI's wheels have none.
cmake_minimum_required(VERSION 3.15)
project(adaptivevolume_python LANGUAGES CXX)

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
find_package(glm REQUIRED) # header-only: Debian's libglm-dev

set(avr_root "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_subdirectory("${avr_root}/Core" core)
include("${avr_root}/Rendering/Shaders/avrShaderFiles.cmake")

pybind11_add_module(_core avrPythonCore.cxx)
target_link_libraries(_core PRIVATE AdaptiveVolumeCore)

set(package_dir adaptivevolume)
install(TARGETS _core DESTINATION "${package_dir}")
file(GLOB package_files "${avr_root}/Python/adaptivevolume/*.py")
install(FILES ${package_files} DESTINATION "${package_dir}")
install(FILES ${avr_shader_files} DESTINATION "${package_dir}/shaders")
