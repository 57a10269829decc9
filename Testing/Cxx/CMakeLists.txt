vtk_add_test_cxx(AdaptiveVolumeRenderingCxxTests tests
  NO_VALID
  TestIntegratorBadInput.cxx
  TestIntegratorCamera.cxx
  TestIntegratorErrorControl.cxx
  TestIntegratorScalarTypes.cxx)
vtk_test_cxx_executable(AdaptiveVolumeRenderingCxxTests tests
  RENDERING_FACTORY)
