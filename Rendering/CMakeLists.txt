# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkAdaptiveVolumeFloatCapture
  vtkAdaptiveVolumeImageComparison
  vtkAdaptiveVolumeIntegrator
  vtkAdaptiveVolumeMapper)

set(private_sources
  vtkAdaptiveVolumeModel.cxx)
set(private_headers
  vtkAdaptiveVolumeModel.h
  vtkAdaptiveVolumeSettings.h)

# The mapper's GLSL, and the constants it shares with the core, as C strings.
include(Shaders/avrShaderFiles.cmake)
set(shader_sources)
set(shader_headers)
foreach (file IN LISTS avr_shader_files)
  get_filename_component(name "${file}" NAME_WE)
  vtk_encode_string(
    INPUT         "${file}"
    NAME          "${name}FS"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(AdaptiveVolume::Rendering
  CLASSES ${classes}
  SOURCES ${private_sources} ${shader_sources}
  PRIVATE_HEADERS ${private_headers} ${shader_headers})
# The core (Core/, added by the project that builds this module) is compiled into the library.
vtk_module_link(AdaptiveVolume::Rendering
  PRIVATE AdaptiveVolumeCore)
