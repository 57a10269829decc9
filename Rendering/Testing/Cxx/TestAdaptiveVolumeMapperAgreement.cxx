// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The GPU mapper against the CPU path, read back as float, on Marschner-Lobb 64^3 (smooth,
// perspective), the MRI head (parallel), the opacity spike and the alpha = 1 band:
// - the same midpoint sum on both paths agrees to float (the transfer functions are evaluated
//   from their nodes on both): the floor, printed and bounded;
// - coupled and decoupled under the budget control keep at least 99.9% of covered pixels
//   within epsilon + avrtest::FloatFloor of the reference in every channel, at epsilon = 0.01,
//   0.005 and 0.001, with no truncated ray, at the CPU path's cost on average (the share of
//   pixels whose rays took the very same steps is printed, beside the share of the CPU path's
//   own that a camera moved by ParityShift leaves the same);
// - the paper control gives the CPU path's image of that control, ray for ray;
// - the same midpoint sum agrees to float on every scalar type VTK uploads in its own way
//   (8- and 16-bit integers as normalised texels, the others as float), on the spike.
#include "avrMapperTestScene.h"

#include "vtkCamera.h"
#include "vtkImageShiftScale.h"
#include "vtkMath.h"
#include "vtkType.h"

namespace
{
constexpr double RequiredFraction = 0.999;
const double Tolerances[3] = { 0.01, 0.005, 0.001 };
// GPU and CPU integrate the same algorithm, the GPU in float: their mean cost per ray differs
// by round-off decisions only (measured: under 1% on these scenes at these tolerances; 3.3% on
// the head's thin band at epsilon = 0.001 while the GPU's floor held its round-off margin).
constexpr double CostRatioBound = 1.02;
// The same midpoint sum on both paths (measured: 6e-5 at most, on the spike).
constexpr double MidpointFloorBound = 1e-4;
// The paper control on both paths, on the rays that take the same steps (measured: 1.5e-4 at
// most, on the head's thin band), and how many do (measured: all but 0.1% there, where float
// turns a step's acceptance, and the images differ by up to 1e-2, as the control's errors do).
constexpr double PaperFloorBound = 2e-4;
constexpr double PaperSameSteps = 0.99;
// How far the CPU path's camera is moved to show how many of its own steps float-sized
// changes of a ray decide otherwise: about what float resolves of a position 100 voxels from
// the origin (100 x 2^-24 = 6e-6 voxels), which the GL path's rays differ from the CPU's by.
// Measured on these scenes: the CPU against itself moved so takes the same steps on 54-100%
// of the pixels, the GL path against the CPU on 49-99%.
constexpr double ParityShift = 1e-5;

// The CPU path with the mapper's settings; with the camera moved sideways by \p shift voxels
// (of the smallest spacing) where it is not 0.
vtkSmartPointer<vtkImageData> Cpu(
  avrtest::Scene& scene, vtkAdaptiveVolumeMapper* settings, double shift = 0.0)
{
  vtkSmartPointer<vtkAdaptiveVolumeIntegrator> cpu = scene.Integrator();
  cpu->SetIntegrationMethod(settings->GetIntegrationMethod());
  cpu->SetErrorControl(settings->GetErrorControl());
  cpu->SetTolerance(settings->GetTolerance());
  cpu->SetRiemannStep(settings->GetRiemannStep());
  vtkNew<vtkCamera> camera;
  camera->DeepCopy(scene.Renderer->GetActiveCamera());
  double side[3], position[3], focus[3];
  vtkMath::Cross(camera->GetDirectionOfProjection(), camera->GetViewUp(), side);
  vtkMath::Normalize(side);
  const double* spacing = vtkImageData::SafeDownCast(scene.Mapper->GetInput())->GetSpacing();
  const double length = shift * std::min(spacing[0], std::min(spacing[1], spacing[2]));
  camera->GetPosition(position);
  camera->GetFocalPoint(focus);
  for (int k = 0; k < 3; ++k)
  {
    position[k] += length * side[k];
    focus[k] += length * side[k];
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focus);
  cpu->SetCamera(camera);
  return avrtest::Scene::Run(cpu);
}

int Check(const char* name, vtkImageData* data, const char* preset, int size, bool parallel)
{
  std::printf(
    "%s, %s, %d x %d, %s\n", name, preset, size, size, parallel ? "parallel" : "perspective");
  vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property(preset, data);
  avrtest::Scene scene(data, property, size, size);
  scene.View(30.0, 20.0, parallel);
  vtkSmartPointer<vtkImageData> reference = scene.Reference();
  int failures = 0;

  // The floor: the same midpoint sum on both paths, with early termination too late to
  // matter (else a ray may stop one step apart on the two paths).
  scene.Mapper->SetIntegrationMethodToRiemann();
  scene.Mapper->SetRiemannStep(0.1);
  scene.Mapper->SetTolerance(1e-5);
  const double floor = avrtest::MaxDifference(scene.Colour(), Cpu(scene, scene.Mapper));
  std::printf("  floor: GPU vs CPU, Riemann h = 0.1: max %.2e %s\n", floor,
    floor <= MidpointFloorBound ? "" : "FAILED");
  failures += floor <= MidpointFloorBound ? 0 : 1;

  for (int method : { vtkAdaptiveVolumeMapper::COUPLED, vtkAdaptiveVolumeMapper::DECOUPLED })
  {
    scene.Mapper->SetIntegrationMethod(method);
    for (double eps : Tolerances)
    {
      scene.Mapper->SetTolerance(eps);
      vtkSmartPointer<vtkImageData> cpu = Cpu(scene, scene.Mapper);
      int truncated = 0;
      vtkSmartPointer<vtkImageData> gpu = scene.ColourAndEvaluations(&truncated);
      vtkNew<vtkAdaptiveVolumeImageComparison> cpuCost, gpuCost;
      cpuCost->Compare(cpu, reference, eps);
      gpuCost->Compare(gpu, reference, eps);
      const double ratio = gpuCost->GetMeanEvaluations() / cpuCost->GetMeanEvaluations();
      char label[160];
      std::snprintf(label, sizeof(label),
        "%s eps %-5g (%4.0f evals/ray, CPU %4.0f, same on %3.0f%%, CPU moved %3.0f%%)",
        scene.Mapper->GetIntegrationMethodAsString(), eps, gpuCost->GetMeanEvaluations(),
        cpuCost->GetMeanEvaluations(), 100.0 * avrtest::SameEvaluations(gpu, cpu, reference),
        100.0 * avrtest::SameEvaluations(Cpu(scene, scene.Mapper, ParityShift), cpu, reference));
      const double within = avrtest::Agreement(label, scene.Colour(), reference, eps);
      if (within < RequiredFraction || truncated > 0 || ratio > CostRatioBound ||
        1.0 / ratio > CostRatioBound)
      {
        std::printf("    FAILED (%d truncated rays, cost ratio %.3f)\n", truncated, ratio);
        ++failures;
      }
    }
  }

  // The paper control: the GPU image against the CPU image of that control (not the
  // reference: the control misses epsilon by design), ray for ray.
  scene.Mapper->SetIntegrationMethodToCoupled();
  scene.Mapper->SetErrorControlToPaper();
  scene.Mapper->SetTolerance(Tolerances[1]);
  {
    vtkSmartPointer<vtkImageData> cpu = Cpu(scene, scene.Mapper);
    int truncated = 0;
    vtkSmartPointer<vtkImageData> gpu = scene.ColourAndEvaluations(&truncated);
    const double same = avrtest::SameEvaluations(gpu, cpu, reference);
    vtkSmartPointer<vtkImageData> colour = scene.Colour();
    const double difference = avrtest::MaxDifference(colour, cpu, gpu);
    const bool ok = difference <= PaperFloorBound && same >= PaperSameSteps && truncated == 0;
    std::printf("  paper control vs CPU paper: the same evaluations on %.1f%%, max %.2e there "
                "(%.2e on all) %s\n",
      100.0 * same, difference, avrtest::MaxDifference(colour, cpu), ok ? "" : "FAILED");
    failures += ok ? 0 : 1;
  }
  scene.Mapper->SetErrorControlToBudget();
  return failures;
}

// The midpoint floor with \p data's values spread over each type's whole range, which the
// mapper uploads shifted for the signed ones (measured before the shader mapped 16-bit texels
// itself: 7.0e-4 on unsigned short here).
int CheckScalarTypes(vtkImageData* data)
{
  struct Type
  {
    int Id;
    double Low, High;
  };
  const Type types[] = { { VTK_UNSIGNED_CHAR, 0, VTK_UNSIGNED_CHAR_MAX },
    { VTK_SIGNED_CHAR, VTK_SIGNED_CHAR_MIN, VTK_SIGNED_CHAR_MAX },
    { VTK_UNSIGNED_SHORT, 0, VTK_UNSIGNED_SHORT_MAX }, { VTK_SHORT, VTK_SHORT_MIN, VTK_SHORT_MAX },
    { VTK_INT, -1e6, 1e6 }, { VTK_FLOAT, -1.0, 1.0 } };
  double range[2];
  data->GetPointData()->GetScalars()->GetRange(range);
  int failures = 0;
  for (const Type& type : types)
  {
    vtkNew<vtkImageShiftScale> cast;
    cast->SetInputData(data);
    cast->SetOutputScalarType(type.Id);
    cast->SetShift(-range[0] + type.Low * (range[1] - range[0]) / (type.High - type.Low));
    cast->SetScale((type.High - type.Low) / (range[1] - range[0]));
    cast->ClampOverflowOn();
    cast->Update();
    vtkImageData* typed = cast->GetOutput();
    avrtest::Scene scene(typed, avrtest::Property("MarschnerLobbSpike", typed), 32, 32);
    scene.View(30.0, 20.0, true);
    scene.Mapper->SetIntegrationMethodToRiemann();
    scene.Mapper->SetRiemannStep(0.1);
    scene.Mapper->SetTolerance(1e-5);
    const double floor = avrtest::MaxDifference(scene.Colour(), Cpu(scene, scene.Mapper));
    const bool ok = floor <= MidpointFloorBound;
    std::printf("  %-14s floor: GPU vs CPU, Riemann h = 0.1: max %.2e %s\n",
      typed->GetScalarTypeAsString(), floor, ok ? "" : "FAILED");
    failures += ok ? 0 : 1;
  }
  return failures;
}
} // namespace

int TestAdaptiveVolumeMapperAgreement(int, char*[])
{
  vtkSmartPointer<vtkImageData> ml = avrtest::MarschnerLobb(64);
  int failures = Check("Marschner-Lobb 64^3", ml, "MarschnerLobbSmooth", 64, false);
  if (vtkSmartPointer<vtkImageData> head = avrtest::Head())
  {
    failures += Check("MRI head (ch2)", head, "MRIHead", 48, true);
    failures += Check("MRI head (ch2)", head, "MRIHeadBand", 48, true);
  }
  failures += Check("Marschner-Lobb 64^3", ml, "MarschnerLobbSpike", 48, true);
  failures += Check("Marschner-Lobb 64^3", ml, "OpaqueBand", 48, true);
  std::printf("Marschner-Lobb 32^3 in each scalar type, MarschnerLobbSpike, 32 x 32, parallel\n");
  failures += CheckScalarTypes(avrtest::MarschnerLobb(32));
  std::printf("%s\n", failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
