# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests with a baseline image in Testing/Data/Baseline/<Test>.png.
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
