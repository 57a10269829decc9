// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The three methods side by side (columns: Riemann h = 0.5, coupled, decoupled at the default
// epsilon 0.005) on Marschner-Lobb 64^3 in perspective, with the smooth (top, its opacity per
// 16 voxels) and the spike (bottom) transfer functions. Riemann shows the spike's banding.
#include "avrMapperTestScene.h"

#include "vtkRegressionTestImage.h"

namespace
{
constexpr double SmoothUnitDistance = 16.0;
}

int TestAdaptiveVolumeMapperMethods(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> data = avrtest::MarschnerLobb(64);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 200);
  window->SetMultiSamples(0);
  const char* presets[2] = { "MarschnerLobbSpike", "MarschnerLobbSmooth" };
  const int methods[3] = { vtkAdaptiveVolumeMapper::RIEMANN, vtkAdaptiveVolumeMapper::COUPLED,
    vtkAdaptiveVolumeMapper::DECOUPLED };
  for (int row = 0; row < 2; ++row)
  {
    vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property(presets[row], data);
    if (row == 1)
    {
      property->SetScalarOpacityUnitDistance(SmoothUnitDistance); // see inside
    }
    for (int column = 0; column < 3; ++column)
    {
      vtkNew<vtkAdaptiveVolumeMapper> mapper;
      mapper->SetInputData(data);
      mapper->SetIntegrationMethod(methods[column]);
      vtkNew<vtkVolume> volume;
      volume->SetMapper(mapper);
      volume->SetProperty(property);
      vtkNew<vtkRenderer> renderer;
      renderer->SetViewport(column / 3.0, row / 2.0, (column + 1) / 3.0, (row + 1) / 2.0);
      renderer->AddVolume(volume);
      renderer->ResetCamera();
      renderer->GetActiveCamera()->Azimuth(30.0);
      renderer->GetActiveCamera()->Elevation(20.0);
      renderer->GetActiveCamera()->OrthogonalizeViewUp();
      renderer->ResetCamera();
      window->AddRenderer(renderer);
    }
  }
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::FAILED ? 1 : 0;
}
