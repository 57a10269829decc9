// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// RIEMANN with the stock placement and the texture unit's filtering is the stock mapper: the
// same view of Marschner-Lobb 64^3 rendered by vtkOpenGLGPUVolumeRayCastMapper at the same
// step differs by no more than AllowedMax in any channel of any pixel, AllowedMean on
// average. With an early termination at Tolerance / 4 = 1 / 255 both stop where VTK's
// threshold stops the stock ray.
#include "avrMapperTestScene.h"

#include "vtkOpenGLGPUVolumeRayCastMapper.h"

namespace
{
// Both read VTK's opacity table, but built for different sample distances (the step, a
// voxel), so its linear interpolation differs where the opacity bends: measured here at most
// 0.0052 (one silhouette pixel) and 1.3e-4 on average (the spike), 1.3 and 0.03 levels of an
// 8-bit window.
constexpr double AllowedMax = 0.006;
constexpr double AllowedMean = 2e-4;
const double Steps[2] = { 0.5, 0.25 };
} // namespace

int TestAdaptiveVolumeMapperStock(int, char*[])
{
  vtkSmartPointer<vtkImageData> data = avrtest::MarschnerLobb(64);
  int failures = 0;
  for (const char* preset : { "MarschnerLobbSmooth", "MarschnerLobbSpike" })
  {
    vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property(preset, data);
    avrtest::Scene scene(data, property, 96, 96);
    scene.View(30.0, 20.0, false);
    scene.Mapper->SetIntegrationMethodToRiemann();
    scene.Mapper->SetRiemannPlacementToStock();
    scene.Mapper->ExactInterpolationOff();
    scene.Mapper->SetTolerance(4.0 / 255.0);

    vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stockMapper;
    stockMapper->SetInputData(data);
    stockMapper->AutoAdjustSampleDistancesOff();
    vtkNew<vtkVolume> stockVolume;
    stockVolume->SetMapper(stockMapper);
    stockVolume->SetProperty(property);
    for (double h : Steps)
    {
      scene.Mapper->SetRiemannStep(h);
      scene.Renderer->RemoveAllViewProps();
      scene.Renderer->AddVolume(scene.Volume);
      vtkSmartPointer<vtkImageData> ours = scene.Colour();
      stockMapper->SetSampleDistance(static_cast<float>(h));
      scene.Renderer->RemoveAllViewProps();
      scene.Renderer->AddVolume(stockVolume);
      vtkSmartPointer<vtkImageData> stock = scene.Colour();

      vtkDataArray* a = ours->GetPointData()->GetScalars();
      vtkDataArray* b = stock->GetPointData()->GetScalars();
      double worst = 0.0, sum = 0.0;
      for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
      {
        for (int c = 0; c < 4; ++c)
        {
          const double d = std::abs(a->GetComponent(p, c) - b->GetComponent(p, c));
          worst = std::max(worst, d);
          sum += d;
        }
      }
      const double mean = sum / (4.0 * a->GetNumberOfTuples());
      const bool ok = worst <= AllowedMax && mean <= AllowedMean && sum > 0.0;
      std::printf("%-20s h = %-4g  max |ours - stock| %.5f, mean %.2e  %s\n", preset, h, worst,
        mean, ok ? "ok" : "FAILED");
      failures += ok ? 0 : 1;
    }
  }
  return failures ? 1 : 0;
}
