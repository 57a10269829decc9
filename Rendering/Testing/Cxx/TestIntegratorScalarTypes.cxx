// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The budget control keeps epsilon whatever the scalar type (uint8, int16, float, double),
// each against the reference on the same data.
#include "vtkAdaptiveVolumeImageComparison.h"
#include "vtkAdaptiveVolumeIntegrator.h"
#include "vtkAdaptiveVolumePresets.h"
#include "vtkMarschnerLobbSource.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstdio>

int TestIntegratorScalarTypes(int, char*[])
{
  const double eps = 0.005;
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(15.5, 15.5, 15.5);
  camera->SetPosition(60.0, -30.0, 45.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(40.0);
  camera->SetClippingRange(1.0, 200.0);
  int failures = 0;
  struct Type
  {
    int Id;
    const char* Name;
    double Max; // the source maps [0, 1] onto [0, Max]
  };
  for (const Type& type :
    { Type{ VTK_UNSIGNED_CHAR, "uint8", 255.0 }, Type{ VTK_SHORT, "int16", 32767.0 },
      Type{ VTK_FLOAT, "float", 1.0 }, Type{ VTK_DOUBLE, "double", 1.0 } })
  {
    vtkNew<vtkMarschnerLobbSource> source;
    source->SetSize(32);
    source->SetOutputScalarType(type.Id);
    vtkNew<vtkVolumeProperty> property;
    vtkAdaptiveVolumePresets::Apply("MarschnerLobbSpike", property, 0.0, type.Max);
    vtkNew<vtkAdaptiveVolumeIntegrator> integrator;
    integrator->SetInputConnection(source->GetOutputPort());
    integrator->SetVolumeProperty(property);
    integrator->SetCamera(camera);
    integrator->SetOutputSize(64, 64);
    integrator->SetTolerance(eps);
    integrator->SetIntegrationMethodToReference();
    integrator->Update();
    vtkNew<vtkImageData> reference;
    reference->DeepCopy(integrator->GetOutput());
    for (int method :
      { vtkAdaptiveVolumeIntegrator::COUPLED, vtkAdaptiveVolumeIntegrator::DECOUPLED })
    {
      integrator->SetIntegrationMethod(method);
      integrator->Update();
      vtkNew<vtkAdaptiveVolumeImageComparison> comparison;
      comparison->Compare(integrator->GetOutput(), reference, eps);
      double worst = 0.0, maxError = 0.0;
      for (int c = 0; c < 4; ++c)
      {
        worst = std::max(worst, comparison->GetFractionAbove(c));
        maxError = std::max(maxError, comparison->GetMaxError(c));
      }
      const bool ok = comparison->GetCoveredPixels() > 1000 && worst <= 0.001;
      std::printf("%s %-6s %-9s covered %lld, rays above eps %.3f%%, max error %.2e\n",
        ok ? "  ok  " : "FAILED", type.Name, integrator->GetIntegrationMethodAsString(),
        static_cast<long long>(comparison->GetCoveredPixels()), 100.0 * worst, maxError);
      failures += ok ? 0 : 1;
    }
  }
  std::printf("%d failed\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
