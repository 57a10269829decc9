// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Hard cases on the GPU path, each against the CPU reference of the same view (Marschner-Lobb
// 64^3, 64 x 64, coupled): the spike transfer function, an alpha = 1 band, a tolerance below
// what float keeps (raised to it, with one warning; MaxStepsPerRay bounds every ray, and
// bounded rays are reported), NaN scalars, and a single-slice volume (a slab one spacing
// thick, as on the CPU path), and transfer functions of 1,024 opacity and 256 colour nodes, as
// colour maps bring (adaptive, not the stock fallback, at the cost of the curve they sample).
#include "avrMapperTestScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkExtractVOI.h"
#include "vtkFloatArray.h"
#include "vtkOutputWindow.h"
#include "vtkPiecewiseFunction.h"

#include <cmath>
#include <limits>

namespace
{
constexpr double RequiredFraction = 0.999;
// The same midpoint sum on both paths, the transfer functions evaluated from their nodes on
// both (measured at h = 0.05: 1.4e-4 on the spike, 9e-5 on the band).
constexpr double MidpointFloorBound = 2e-4;

// The largest difference of GPU and CPU integrating the same midpoint sum (h = 0.05,
// termination too late to matter). Leaves the mapper coupled.
double MidpointFloor(avrtest::Scene& scene)
{
  constexpr double Step = 0.05, LateTermination = 1e-5;
  vtkSmartPointer<vtkAdaptiveVolumeIntegrator> cpu = scene.Integrator();
  cpu->SetIntegrationMethodToRiemann();
  cpu->SetRiemannStep(Step);
  cpu->SetTolerance(LateTermination);
  cpu->Update();
  scene.Mapper->SetIntegrationMethodToRiemann();
  scene.Mapper->SetRiemannStep(Step);
  scene.Mapper->SetTolerance(LateTermination);
  const double floor = avrtest::MaxDifference(scene.Colour(), cpu->GetOutput());
  scene.Mapper->SetIntegrationMethodToCoupled();
  return floor;
}

// Agreement at eps + avrtest::FloatFloor, no truncated ray: true if it holds.
bool Agrees(avrtest::Scene& scene, vtkImageData* reference, const char* what, double eps)
{
  scene.Mapper->SetTolerance(eps);
  int truncated = 0;
  const double cost = scene.Evaluations(reference, &truncated);
  char label[96];
  std::snprintf(label, sizeof(label), "%s, eps %g (%.0f evals/ray)", what, eps, cost);
  const bool ok =
    avrtest::Agreement(label, scene.Colour(), reference,
      std::max(eps, vtkAdaptiveVolumeMapper::GetMinTolerance())) >= RequiredFraction &&
    truncated == 0;
  if (!ok)
  {
    std::printf("    FAILED (%d truncated rays)\n", truncated);
  }
  return ok;
}

// Counts the warnings an object gives.
struct WarningCount : vtkCommand
{
  static WarningCount* New() { return new WarningCount; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};
} // namespace

int TestAdaptiveVolumeMapperHardCases(int, char*[])
{
  int failures = 0;
  vtkSmartPointer<vtkImageData> data = avrtest::MarschnerLobb(64);

  // The spike and the band: their midpoint floors first.
  for (const char* preset : { "MarschnerLobbSpike", "OpaqueBand" })
  {
    vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property(preset, data);
    avrtest::Scene scene(data, property, 64, 64);
    scene.View(30.0, 20.0, false);
    const double floor = MidpointFloor(scene);
    std::printf("  %s: midpoint floor (GPU vs CPU, Riemann h = 0.05) %.2e\n", preset, floor);
    failures += floor <= MidpointFloorBound ? 0 : 1;
    vtkSmartPointer<vtkImageData> reference = scene.Reference();
    for (double eps : { 0.01, 0.001 })
    {
      failures += Agrees(scene, reference, preset, eps) ? 0 : 1;
    }
  }

  // A tolerance below what float keeps, on the band: raised to it, with one warning.
  {
    vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property("OpaqueBand", data);
    avrtest::Scene scene(data, property, 64, 64);
    scene.View(30.0, 20.0, false);
    vtkSmartPointer<vtkImageData> reference = scene.Reference();
    vtkNew<WarningCount> warnings;
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
    const bool agrees = Agrees(scene, reference, "alpha = 1 band", 1e-5);
    scene.Colour();
    vtkOutputWindow::GetInstance()->SetDisplayModeToDefault();
    std::printf("  tolerance 1e-5: %d warning(s), integrated at %g\n", warnings->Count,
      vtkAdaptiveVolumeMapper::GetMinTolerance());
    failures += agrees && warnings->Count == 1 ? 0 : 1;
    // The step bound: a tiny budget of steps ends every ray, and each one says so.
    scene.Mapper->SetMaxStepsPerRay(20);
    int truncated = 0;
    scene.Evaluations(reference, &truncated);
    vtkIdType covered = 0;
    vtkDataArray* counts = reference->GetPointData()->GetArray("Evaluations");
    for (vtkIdType p = 0; p < counts->GetNumberOfTuples(); ++p)
    {
      covered += counts->GetTuple1(p) > 0.0 ? 1 : 0;
    }
    std::printf("  MaxStepsPerRay 20: %d of %lld covered rays truncated\n", truncated,
      static_cast<long long>(covered));
    failures += truncated > covered / 2 ? 0 : 1;
  }

  // NaN scalars: a block of them inside the smooth volume is transparent on both paths.
  {
    vtkNew<vtkImageData> holed;
    holed->DeepCopy(data);
    vtkDataArray* scalars = holed->GetPointData()->GetScalars();
    for (int k = 20; k < 40; ++k)
      for (int j = 10; j < 30; ++j)
        for (int i = 25; i < 64; ++i)
        {
          scalars->SetTuple1((k * 64 + j) * 64 + i, std::numeric_limits<double>::quiet_NaN());
        }
    vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property("MarschnerLobbSmooth", data);
    property->SetScalarOpacityUnitDistance(16.0);
    avrtest::Scene scene(holed, property, 64, 64);
    scene.View(30.0, 20.0, false);
    vtkSmartPointer<vtkImageData> reference = scene.Reference();
    failures += Agrees(scene, reference, "NaN block", 0.005) ? 0 : 1;
  }

  // A single slice (z = 20 of the smooth volume): the slab one spacing thick on both paths.
  {
    vtkNew<vtkExtractVOI> slice;
    slice->SetInputData(data);
    slice->SetVOI(0, 63, 0, 63, 20, 20);
    slice->Update();
    vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property("MarschnerLobbSmooth", data);
    avrtest::Scene scene(slice->GetOutput(), property, 64, 64);
    scene.View(0.0, 30.0, false);
    vtkSmartPointer<vtkImageData> reference = scene.Reference();
    failures += Agrees(scene, reference, "single slice", 0.005) ? 0 : 1;
  }
  // Many nodes, as colour maps bring them: a smooth opacity curve sampled at 1,024 nodes and a
  // colour map of 256 render adaptively, within epsilon, and cost what the same curve sampled
  // at 64 nodes costs: a densely sampled curve is the smooth function it samples.
  {
    constexpr int ColourNodes = 256, FewNodes = 64, ManyNodes = 1024;
    constexpr double CostGrowthBound = 1.1; // measured on the CPU path: 1.02 (16^2 rays)
    double range[2];
    data->GetPointData()->GetScalars()->GetRange(range);
    auto sampled = [&](int nodes) {
      vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property("MarschnerLobbSmooth", data);
      vtkNew<vtkPiecewiseFunction> opacity;
      for (int i = 0; i < nodes; ++i)
      {
        const double x = static_cast<double>(i) / (nodes - 1);
        opacity->AddPoint(
          range[0] + x * (range[1] - range[0]), 0.1 * x * (1.0 + std::sin(40.0 * x)));
      }
      vtkNew<vtkColorTransferFunction> colour;
      for (int i = 0; i < ColourNodes; ++i)
      {
        const double x = static_cast<double>(i) / (ColourNodes - 1);
        colour->AddRGBPoint(
          range[0] + x * (range[1] - range[0]), x, std::fabs(std::sin(7.0 * x)), 1.0 - x);
      }
      property->SetScalarOpacity(opacity);
      property->SetColor(colour);
      return property;
    };
    double cost[2] = { 0.0, 0.0 };
    for (int n : { FewNodes, ManyNodes })
    {
      avrtest::Scene scene(data, sampled(n), 48, 48);
      scene.View(30.0, 20.0, false);
      vtkSmartPointer<vtkImageData> reference = scene.Reference();
      char what[64];
      std::snprintf(what, sizeof(what), "%d opacity nodes", n);
      failures += Agrees(scene, reference, what, 0.005) ? 0 : 1;
      int truncated = 0;
      cost[n == ManyNodes] = scene.Evaluations(reference, &truncated);
      const bool adaptive = std::string(scene.Mapper->GetFallbackReason()).empty();
      std::printf("  %s: %s\n", what, adaptive ? "adaptive" : scene.Mapper->GetFallbackReason());
      failures += adaptive ? 0 : 1;
    }
    const bool same = cost[1] <= CostGrowthBound * cost[0];
    std::printf("  evaluations per ray, %d against %d nodes: %.2fx %s\n", ManyNodes, FewNodes,
      cost[1] / cost[0], same ? "" : "FAILED");
    failures += same ? 0 : 1;
  }
  std::printf("%s\n", failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
