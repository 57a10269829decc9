// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// What a user of the stock mapper relies on, and the mapper's own promises: changing a
// tolerance or a step re-renders without a new shader program, changing the method builds one
// that holds that method's code only;
// a user's replacement on another tag still applies; renders after a resize and after
// ReleaseGraphicsResources() agree with the first; what the integrator does not model falls
// back to the stock ray caster with one warning (blend mode, cropping, shading), and a
// clipping plane gives the integral over what it keeps; bad settings are errors and a missing input
// draws nothing, never a crash. PrintSelf prints every setting.
#include "avrMapperTestScene.h"

#include "vtkExecutive.h"
#include "vtkExtractVOI.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"
#include "vtkTestErrorObserver.h"

#include <sstream>

namespace
{
int failures = 0;

void Expect(bool condition, const char* what)
{
  std::printf("  %-70s %s\n", what, condition ? "ok" : "FAILED");
  failures += condition ? 0 : 1;
}

// The program the mapper drew its last frame with (the window's last is the capture's copy).
struct ProgramSpy : public vtkCommand
{
  static ProgramSpy* New() { return new ProgramSpy; }
  void Execute(vtkObject*, unsigned long, void*) override
  {
    this->Program =
      vtkOpenGLRenderWindow::SafeDownCast(this->Window)->GetShaderCache()->GetLastShaderBound();
  }
  vtkRenderWindow* Window = nullptr;
  vtkShaderProgram* Program = nullptr;
};

// Largest channel difference of two float images of the same size.
double Difference(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  double worst = 0.0;
  for (vtkIdType p = 0; p < x->GetNumberOfTuples(); ++p)
  {
    for (int c = 0; c < 4; ++c)
    {
      worst = std::max(worst, std::abs(x->GetComponent(p, c) - y->GetComponent(p, c)));
    }
  }
  return worst;
}

double Sum(vtkImageData* image, int channel)
{
  vtkDataArray* x = image->GetPointData()->GetScalars();
  double sum = 0.0;
  for (vtkIdType p = 0; p < x->GetNumberOfTuples(); ++p)
  {
    sum += x->GetComponent(p, channel);
  }
  return sum;
}
} // namespace

int TestAdaptiveVolumeMapperAPI(int, char*[])
{
  vtkSmartPointer<vtkImageData> data = avrtest::MarschnerLobb(32);
  vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property("MarschnerLobbSmooth", data);
  avrtest::Scene scene(data, property, 48, 40);
  scene.View(30.0, 20.0, false);
  vtkAdaptiveVolumeMapper* mapper = scene.Mapper;
  vtkNew<vtkTest::ErrorObserver> messages;
  mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  mapper->AddObserver(vtkCommand::WarningEvent, messages);

  // Defaults are the CPU integrator's.
  vtkNew<vtkAdaptiveVolumeIntegrator> cpu;
  Expect(mapper->GetIntegrationMethod() == cpu->GetIntegrationMethod() &&
      mapper->GetErrorControl() == cpu->GetErrorControl() &&
      mapper->GetRiemannPlacement() == cpu->GetRiemannPlacement() &&
      mapper->GetTolerance() == cpu->GetTolerance() &&
      mapper->GetInitialStep() == cpu->GetInitialStep() &&
      mapper->GetMinStep() == cpu->GetMinStep() && mapper->GetMaxStep() == cpu->GetMaxStep() &&
      mapper->GetRiemannStep() == cpu->GetRiemannStep() &&
      mapper->GetMaxStepsPerRay() == cpu->GetMaxStepsPerRay(),
    "defaults equal vtkAdaptiveVolumeIntegrator's");

  vtkNew<ProgramSpy> spy;
  spy->Window = scene.Window;
  mapper->AddObserver(vtkCommand::VolumeMapperRenderEndEvent, spy);
  vtkSmartPointer<vtkImageData> first = scene.Colour();
  vtkShaderProgram* program = spy->Program;
  mapper->SetTolerance(0.001);
  mapper->SetMaxStep(1.0);
  vtkSmartPointer<vtkImageData> finer = scene.Colour();
  Expect(program && spy->Program == program && Difference(first, finer) > 0.0,
    "new tolerance and step: new image, same shader program");
  auto source = [&spy]() { return std::string(spy->Program->GetFragmentShader()->GetSource()); };
  Expect(source().find("avrIntegrateBudget") != std::string::npos &&
      source().find("avrIntegrateRiemann") == std::string::npos &&
      source().find("avrIntegratePaper") == std::string::npos,
    "the budget control's shader holds no Riemann or paper code");
  mapper->SetIntegrationMethodToDecoupled();
  scene.Colour();
  Expect(spy->Program != program, "new method: new shader program");
  mapper->SetIntegrationMethodToRiemann();
  scene.Colour();
  Expect(source().find("avrIntegrateRiemann") != std::string::npos &&
      source().find("avrIntegrateBudget") == std::string::npos &&
      source().find("avrIntegratePaper") == std::string::npos,
    "the Riemann shader holds no adaptive code");

  // A user's own replacement on another tag: halve the colour at the end of the ray cast.
  mapper->SetIntegrationMethodToCoupled();
  vtkSmartPointer<vtkImageData> plain = scene.Colour();
  scene.Volume->GetShaderProperty()->AddFragmentShaderReplacement(
    "//VTK::Picking::Exit", true, "//VTK::Picking::Exit\n  g_fragColor.rgb *= 0.5;\n", false);
  vtkSmartPointer<vtkImageData> halved = scene.Colour();
  const double ratio = Sum(halved, 0) / Sum(plain, 0);
  Expect(std::abs(ratio - 0.5) < 1e-3, "a user's replacement on another tag applies");
  scene.Volume->GetShaderProperty()->ClearFragmentShaderReplacement("//VTK::Picking::Exit", true);

  // Resize and back, release and render again: the same image.
  scene.Window->SetSize(64, 30);
  scene.Colour();
  scene.Window->SetSize(48, 40);
  vtkSmartPointer<vtkImageData> resized = scene.Colour();
  mapper->ReleaseGraphicsResources(scene.Window);
  vtkSmartPointer<vtkImageData> released = scene.Colour();
  Expect(Difference(resized, plain) < 1e-6 && Difference(released, plain) < 1e-6,
    "after a resize and after ReleaseGraphicsResources, the same image");

  // A clipping plane keeps x >= 16: the CPU reference of that half of the grid.
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(16.0, 0.0, 0.0);
    plane->SetNormal(1.0, 0.0, 0.0);
    vtkNew<vtkPlaneCollection> planes;
    planes->AddItem(plane);
    mapper->SetClippingPlanes(planes);
    mapper->SetTolerance(0.005);
    vtkSmartPointer<vtkImageData> clipped = scene.Colour();
    vtkNew<vtkExtractVOI> half;
    half->SetInputData(data);
    half->SetVOI(16, 31, 0, 31, 0, 31);
    half->Update();
    vtkNew<vtkAdaptiveVolumeIntegrator> reference;
    reference->SetInputConnection(half->GetOutputPort());
    reference->SetVolumeProperty(property);
    reference->SetCamera(scene.Renderer->GetActiveCamera());
    reference->SetOutputSize(48, 40);
    reference->SetIntegrationMethodToReference();
    reference->Update();
    avrtest::Agreement("clipped at x = 16, eps 0.005", clipped, reference->GetOutput(), 0.005);
    // With clipping planes VTK's ray set-up discards the fragments whose first stock sample,
    // one sample distance (a voxel here) in, lies outside the box: grazing rays, which must be
    // few. Of the pixels drawn, 99% must be within eps + floor.
    vtkDataArray* gpu = clipped->GetPointData()->GetScalars();
    vtkDataArray* cpu = reference->GetOutput()->GetPointData()->GetScalars();
    vtkIdType drawn = 0, drawnOff = 0, discarded = 0;
    for (vtkIdType p = 0; p < gpu->GetNumberOfTuples(); ++p)
    {
      if (gpu->GetComponent(p, 3) == 0.0)
      {
        discarded += cpu->GetComponent(p, 3) > avrtest::FloatFloor ? 1 : 0;
        continue;
      }
      double off = 0.0;
      for (int c = 0; c < 4; ++c)
      {
        off = std::max(off, std::abs(gpu->GetComponent(p, c) - cpu->GetComponent(p, c)));
      }
      ++drawn;
      drawnOff += off > 0.005 + avrtest::FloatFloor ? 1 : 0;
    }
    std::printf("  clipped: %lld pixels drawn, %lld of them off; %lld discarded\n",
      static_cast<long long>(drawn), static_cast<long long>(drawnOff),
      static_cast<long long>(discarded));
    Expect(drawn > 0 && drawnOff <= drawn / 100 && discarded <= gpu->GetNumberOfTuples() / 50 &&
        std::string(mapper->GetFallbackReason()).empty(),
      "a clipping plane: the integral over the kept half (less VTK's grazing discards)");
    mapper->SetClippingPlanes(static_cast<vtkPlaneCollection*>(nullptr));
    mapper->SetTolerance(0.001);
  }

  // Fallbacks: one warning, the stock image, and back.
  messages->Clear();
  mapper->SetBlendModeToMaximumIntensity();
  scene.Colour();
  const bool warned =
    messages->GetWarning() && messages->GetWarningMessage().find("blend mode") != std::string::npos;
  messages->Clear();
  vtkSmartPointer<vtkImageData> mip = scene.Colour();
  Expect(warned && !messages->GetWarning() && Sum(mip, 3) > 0.0 &&
      std::string(mapper->GetFallbackReason()).find("blend mode") != std::string::npos,
    "maximum intensity: one warning, the stock ray caster draws");
  mapper->SetBlendModeToComposite();
  mapper->CroppingOn();
  mapper->SetCroppingRegionPlanes(0.0, 20.0, 0.0, 31.0, 0.0, 31.0);
  messages->Clear();
  scene.Colour();
  Expect(messages->GetWarning() &&
      std::string(mapper->GetFallbackReason()).find("cropping") != std::string::npos,
    "cropping: warning, stock ray caster");
  mapper->CroppingOff();
  property->ShadeOn();
  messages->Clear();
  scene.Colour();
  Expect(messages->GetWarning() &&
      std::string(mapper->GetFallbackReason()).find("shading") != std::string::npos,
    "shading: warning, stock ray caster");
  property->ShadeOff();
  vtkSmartPointer<vtkImageData> again = scene.Colour();
  Expect(std::string(mapper->GetFallbackReason()).empty() && Difference(again, plain) < 1e-6,
    "back to composite without shading: the integrator's image again");

  // Bad settings and no input: errors, nothing drawn, no crash.
  messages->Clear();
  mapper->SetTolerance(-1.0);
  vtkSmartPointer<vtkImageData> invalid = scene.Colour();
  Expect(messages->GetError() &&
      messages->GetErrorMessage().find("Tolerance") != std::string::npos && Sum(invalid, 3) == 0.0,
    "negative tolerance: an error naming it, an empty image");
  mapper->SetTolerance(0.005);
  mapper->SetMinStep(3.0);
  messages->Clear();
  scene.Colour();
  Expect(messages->GetError() && messages->GetErrorMessage().find("MinStep") != std::string::npos,
    "MinStep above MaxStep: an error naming it");
  mapper->SetMinStep(0.1);
  vtkNew<vtkAdaptiveVolumeMapper> empty;
  vtkNew<vtkTest::ErrorObserver> pipelineMessages;
  empty->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, pipelineMessages);
  scene.Volume->SetMapper(empty);
  Expect(Sum(scene.Colour(), 3) == 0.0 && pipelineMessages->GetError(),
    "no input: the pipeline's error, nothing drawn");
  scene.Volume->SetMapper(mapper);

  std::ostringstream printed;
  mapper->Print(printed);
  for (const char* key : { "IntegrationMethod", "ErrorControl", "RiemannPlacement", "Tolerance",
         "InitialStep", "MinStep", "MaxStep", "RiemannStep", "MaxStepsPerRay", "ExactInterpolation",
         "EvaluationOutput", "FallbackReason" })
  {
    if (printed.str().find(key) == std::string::npos)
    {
      std::printf("  PrintSelf lacks %s\n", key);
      ++failures;
    }
  }
  std::printf("%s\n", failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
