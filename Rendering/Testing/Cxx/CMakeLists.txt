# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests with a baseline image in ../Data/Baseline/<Test>.png.
vtk_add_test_cxx(AdaptiveVolumeRenderingCxxTests tests
  TestAdaptiveVolumeMapperCameraInside.cxx
  TestAdaptiveVolumeMapperGeometry.cxx
  TestAdaptiveVolumeMapperHead.cxx
  TestAdaptiveVolumeMapperMethods.cxx)
# Tests that check numbers.
vtk_add_test_cxx(AdaptiveVolumeRenderingCxxTests tests
  NO_VALID
  TestAdaptiveVolumeMapperAPI.cxx
  TestAdaptiveVolumeMapperAgreement.cxx
  TestAdaptiveVolumeMapperHardCases.cxx
  TestAdaptiveVolumeMapperStock.cxx
  TestIntegratorBadInput.cxx
  TestIntegratorCamera.cxx
  TestIntegratorErrorControl.cxx
  TestIntegratorScalarTypes.cxx)
vtk_test_cxx_executable(AdaptiveVolumeRenderingCxxTests tests
  RENDERING_FACTORY)

# The tests that read the MRI head find its folder in their environment (skipped without it).
set_property(TEST
  AdaptiveVolume::RenderingCxx-TestAdaptiveVolumeMapperAgreement
  AdaptiveVolume::RenderingCxx-TestAdaptiveVolumeMapperHead
  APPEND PROPERTY ENVIRONMENT "AdaptiveVolume_MRI_DIR=${AdaptiveVolume_MRI_DIR}")
