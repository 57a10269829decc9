// The GPU mapper against the CPU reference of the same view, read back as float: on
// Marschner-Lobb 64^3 (smooth transfer function, perspective) and on the MRI head (parallel),
// coupled and decoupled keep at least 99% of covered pixels within epsilon + the float and
// table floor in every channel, at epsilon = 0.01, 0.005 and 0.001, with no truncated ray, at
// about the CPU path's cost; the paper's control gives the CPU path's image of that control.
// Also printed: the floor itself (GPU and CPU integrating the same midpoint sum) and what the
// texture unit's own filtering (ExactInterpolationOff) does.
#include "avrMapperTestScene.h"

namespace
{
constexpr double RequiredFraction = 0.99;
const double Tolerances[3] = { 0.01, 0.005, 0.001 };
// The GPU path evaluates the same algorithm in float: its cost may differ from the CPU
// path's, but not by more than this factor.
constexpr double CostRatioBound = 1.5;

int Check(const char* name, vtkImageData* data, const char* preset, int size, bool parallel)
{
  std::printf("%s, %s, %d x %d, %s\n", name, preset, size, size,
    parallel ? "parallel" : "perspective");
  vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property(preset, data);
  avrtest::Scene scene(data, property, size, size);
  scene.View(30.0, 20.0, parallel);
  vtkSmartPointer<vtkImageData> reference = scene.Reference();
  int failures = 0;

  // The floor: the same midpoint sum on both paths, with early termination too late to
  // matter (else a ray may stop one step apart on the two paths).
  double floor = 0.0;
  {
    constexpr double LateTermination = 1e-5;
    vtkNew<vtkAdaptiveVolumeIntegrator> cpu;
    cpu->SetInputData(data);
    cpu->SetVolumeProperty(property);
    cpu->SetCamera(scene.Renderer->GetActiveCamera());
    cpu->SetOutputSize(size, size);
    cpu->SetIntegrationMethodToRiemann();
    cpu->SetRiemannStep(0.1);
    cpu->SetTolerance(LateTermination);
    cpu->Update();
    scene.Mapper->SetIntegrationMethodToRiemann();
    scene.Mapper->SetRiemannStep(0.1);
    scene.Mapper->SetTolerance(LateTermination);
    vtkSmartPointer<vtkImageData> gpu = scene.Colour();
    avrtest::Agreement("floor: GPU vs CPU, Riemann h = 0.1", gpu, cpu->GetOutput(), 0.0);
    floor = avrtest::MaxDifference(gpu, cpu->GetOutput());
  }

  for (int method : { vtkAdaptiveVolumeMapper::COUPLED, vtkAdaptiveVolumeMapper::DECOUPLED })
  {
    scene.Mapper->SetIntegrationMethod(method);
    vtkNew<vtkAdaptiveVolumeIntegrator> cpu;
    cpu->SetInputData(data);
    cpu->SetVolumeProperty(property);
    cpu->SetCamera(scene.Renderer->GetActiveCamera());
    cpu->SetOutputSize(size, size);
    cpu->SetIntegrationMethod(method);
    for (double eps : Tolerances)
    {
      scene.Mapper->SetTolerance(eps);
      cpu->SetTolerance(eps);
      cpu->Update();
      vtkNew<vtkAdaptiveVolumeImageComparison> cost;
      cost->Compare(cpu->GetOutput(), reference, eps);
      int truncated = 0;
      const double gpuCost = scene.Evaluations(reference, &truncated);
      char label[128];
      std::snprintf(label, sizeof(label), "%s eps %-5g (%4.0f evals/ray, CPU %4.0f)",
        scene.Mapper->GetIntegrationMethodAsString(), eps, gpuCost, cost->GetMeanEvaluations());
      const double within = avrtest::Agreement(label, scene.Colour(), reference, eps);
      if (within < RequiredFraction || truncated > 0 ||
        gpuCost > CostRatioBound * cost->GetMeanEvaluations() ||
        cost->GetMeanEvaluations() > CostRatioBound * gpuCost)
      {
        std::printf("    FAILED (%d truncated rays)\n", truncated);
        ++failures;
      }
    }
  }

  // The paper's control is the same algorithm on both paths too: the GPU image against the CPU
  // image of that control (not the reference: the control misses epsilon by design), within
  // the floor just measured.
  {
    scene.Mapper->SetErrorControlToPaper();
    scene.Mapper->SetTolerance(Tolerances[1]);
    vtkNew<vtkAdaptiveVolumeIntegrator> cpu;
    cpu->SetInputData(data);
    cpu->SetVolumeProperty(property);
    cpu->SetCamera(scene.Renderer->GetActiveCamera());
    cpu->SetOutputSize(size, size);
    cpu->SetErrorControlToPaper();
    cpu->SetTolerance(Tolerances[1]);
    cpu->Update();
    vtkNew<vtkAdaptiveVolumeImageComparison> cost;
    cost->Compare(cpu->GetOutput(), reference, 1.0);
    int truncated = 0;
    const double gpuCost = scene.Evaluations(reference, &truncated);
    char label[128];
    std::snprintf(label, sizeof(label), "paper control vs CPU paper (%4.0f evals/ray, CPU %4.0f)",
      gpuCost, cost->GetMeanEvaluations());
    const double within = avrtest::Agreement(label, scene.Colour(), cpu->GetOutput(), 0.0, floor);
    if (within < RequiredFraction || truncated > 0 ||
      gpuCost > CostRatioBound * cost->GetMeanEvaluations() ||
      cost->GetMeanEvaluations() > CostRatioBound * gpuCost)
    {
      std::printf("    FAILED (%d truncated rays)\n", truncated);
      ++failures;
    }
    scene.Mapper->SetErrorControlToBudget();
  }

  // The texture unit's filtering, for comparison (not asserted).
  scene.Mapper->SetIntegrationMethodToCoupled();
  scene.Mapper->SetTolerance(Tolerances[2]);
  scene.Mapper->ExactInterpolationOff();
  avrtest::Agreement("Coupled eps 0.001, texture-unit filtering", scene.Colour(), reference,
    Tolerances[2]);
  return failures;
}
} // namespace

int TestAdaptiveVolumeMapperAgreement(int, char*[])
{
  int failures = Check("Marschner-Lobb 64^3", avrtest::MarschnerLobb(64), "MarschnerLobbSmooth", 96, false);
  failures += Check("MRI head (ch2)", avrtest::Head(), "MRIHead", 56, true);
  std::printf("%s\n", failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
