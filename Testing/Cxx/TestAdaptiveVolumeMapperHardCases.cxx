// Hard cases on the GPU path, each against the CPU reference of the same view (Marschner-Lobb
// 64^3, 64 x 64, coupled): the spike transfer function, an alpha = 1 band, NaN scalars, a tiny
// epsilon (it finishes: MaxStepsPerRay bounds every ray, and bounded rays are reported), and
// a single-slice volume (a slab one spacing thick, as on the CPU path).
#include "avrMapperTestScene.h"

#include "vtkFloatArray.h"
#include "vtkExtractVOI.h"

#include <cmath>
#include <limits>

namespace
{
constexpr double RequiredFraction = 0.99;
// VTK's opacity table is linear between entries (at least 1024 over the data range): the spike,
// 0.02 of the range wide, spans some 20 of them and its peak falls between two. Measured here as the difference of GPU
// and CPU integrating the same midpoint sum; it must stay below this.
constexpr double SpikeTableFloorBound = 0.02;
// The band's ramp into alpha = 1 is steep in tau = -ln(1 - alpha): the table's linear
// interpolation of alpha there is not the model's.
constexpr double BandTableFloorBound = 0.02;

// The floor of the GPU path in this view: the largest difference of GPU and CPU integrating the
// same midpoint sum (h = 0.05, termination too late to matter). Leaves the mapper coupled.
double TableFloor(avrtest::Scene& scene)
{
  constexpr double Step = 0.05, LateTermination = 1e-5;
  vtkNew<vtkAdaptiveVolumeIntegrator> cpu;
  cpu->SetInputData(scene.Mapper->GetInput());
  cpu->SetVolumeProperty(scene.Volume->GetProperty());
  cpu->SetCamera(scene.Renderer->GetActiveCamera());
  const int* size = scene.Window->GetSize();
  cpu->SetOutputSize(size[0], size[1]);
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

// Agreement at eps + floor, no truncated ray: true if it holds.
bool Agrees(avrtest::Scene& scene, vtkImageData* reference, const char* what, double eps,
  double floor = avrtest::FloatAndTableFloor)
{
  scene.Mapper->SetTolerance(eps);
  int truncated = 0;
  const double cost = scene.Evaluations(reference, &truncated);
  char label[96];
  std::snprintf(label, sizeof(label), "%s, eps %g (%.0f evals/ray)", what, eps, cost);
  const bool ok =
    avrtest::Agreement(label, scene.Colour(), reference, eps, floor) >= RequiredFraction &&
    truncated == 0;
  if (!ok)
  {
    std::printf("    FAILED (%d truncated rays)\n", truncated);
  }
  return ok;
}
} // namespace

int TestAdaptiveVolumeMapperHardCases(int, char*[])
{
  int failures = 0;
  vtkSmartPointer<vtkImageData> data = avrtest::MarschnerLobb(64);

  // The spike: its table floor first.
  {
    vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property("MarschnerLobbSpike", data);
    avrtest::Scene scene(data, property, 64, 64);
    scene.View(30.0, 20.0, false);
    const double floor = TableFloor(scene);
    std::printf("  spike: table floor (GPU vs CPU, Riemann h = 0.05) %.4f\n", floor);
    failures += floor <= SpikeTableFloorBound ? 0 : 1;
    vtkSmartPointer<vtkImageData> reference = scene.Reference();
    for (double eps : { 0.01, 0.001 })
    {
      failures += Agrees(scene, reference, "spike", eps, floor) ? 0 : 1;
    }
  }

  // An alpha = 1 band, and the tiny epsilon on it.
  {
    vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property("OpaqueBand", data);
    avrtest::Scene scene(data, property, 64, 64);
    scene.View(30.0, 20.0, false);
    const double floor = TableFloor(scene);
    std::printf("  alpha = 1 band: table floor (GPU vs CPU, Riemann h = 0.05) %.4f\n", floor);
    failures += floor <= BandTableFloorBound ? 0 : 1;
    vtkSmartPointer<vtkImageData> reference = scene.Reference();
    for (double eps : { 0.005, 1e-5 })
    {
      failures += Agrees(scene, reference, "alpha = 1 band", eps, floor) ? 0 : 1;
    }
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
    std::printf("  MaxStepsPerRay 20 at eps 1e-5: %d of %lld covered rays truncated\n", truncated,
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
  std::printf("%s\n", failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
