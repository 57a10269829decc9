// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Bad input gives one clear error, no output garbage, and the next valid call works.
#include "vtkAdaptiveVolumeIntegrator.h"
#include "vtkAdaptiveVolumePresets.h"
#include "vtkMarschnerLobbSource.h"

#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

namespace
{
int failures = 0;

void Report(bool ok, const std::string& what)
{
  std::printf("%s %s\n", ok ? "  ok  " : "FAILED", what.c_str());
  failures += ok ? 0 : 1;
}

double MaxAlpha(vtkImageData* image)
{
  vtkDataArray* rgba = image->GetPointData()->GetArray("RGBA");
  double m = -1.0;
  for (vtkIdType i = 0; rgba && i < rgba->GetNumberOfTuples(); ++i)
  {
    m = std::max(m, rgba->GetComponent(i, 3));
  }
  return m;
}
} // namespace

int TestIntegratorBadInput(int, char*[])
{
  vtkNew<vtkMarschnerLobbSource> source;
  source->SetSize(16);
  source->Update();
  vtkNew<vtkImageData> volume;
  volume->DeepCopy(source->GetOutput());

  vtkNew<vtkVolumeProperty> property;
  vtkAdaptiveVolumePresets::Apply("MarschnerLobbSmooth", property);
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(7.5, 7.5, 7.5);
  camera->SetPosition(40.0, 20.0, 30.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(14.0);

  vtkNew<vtkAdaptiveVolumeIntegrator> integrator;
  vtkNew<vtkTest::ErrorObserver> observer;
  integrator->AddObserver(vtkCommand::ErrorEvent, observer);
  integrator->AddObserver(vtkCommand::WarningEvent, observer);
  integrator->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  integrator->SetOutputSize(16, 16);

  auto makeValid = [&]() {
    integrator->SetInputData(volume);
    integrator->SetVolumeProperty(property);
    integrator->SetCamera(camera);
    integrator->SetOutputSize(16, 16);
    integrator->SetTolerance(0.005);
    integrator->SetInitialStep(0.5);
    integrator->SetMinStep(0.1);
    integrator->SetMaxStep(2.0);
  };
  // The valid call after each bad one must render, without errors.
  auto validWorks = [&](const std::string& after) {
    makeValid();
    observer->Clear();
    integrator->Update();
    Report(!observer->GetError() && MaxAlpha(integrator->GetOutput()) > 0.01,
      "after " + after + ": the next valid Update renders");
  };
  auto expectError = [&](const std::string& what, const std::string& message,
                       const std::function<void()>& breakIt) {
    makeValid();
    breakIt();
    observer->Clear();
    integrator->Modified();
    integrator->Update();
    const bool said =
      observer->GetError() && observer->GetErrorMessage().find(message) != std::string::npos;
    Report(said, what + ": error says \"" + message + "\"");
    if (!said)
    {
      std::printf("        got: %s\n", observer->GetErrorMessage().c_str());
    }
    Report(integrator->GetOutput()->GetNumberOfPoints() == 0, what + ": empty output");
    validWorks(what);
  };

  validWorks("set-up");
  expectError("no input", "No input image data", [&]() { integrator->SetInputData(nullptr); });
  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(8, 8, 8);
  expectError(
    "no point scalars", "no point scalars", [&]() { integrator->SetInputData(noScalars); });
  vtkNew<vtkImageData> threeComponents;
  threeComponents->SetDimensions(8, 8, 8);
  threeComponents->AllocateScalars(VTK_FLOAT, 3);
  expectError(
    "three components", "3 components", [&]() { integrator->SetInputData(threeComponents); });
  vtkNew<vtkImageData> empty;
  empty->SetExtent(0, -1, 0, -1, 0, -1);
  expectError("empty extent", "extent is empty", [&]() { integrator->SetInputData(empty); });
  expectError(
    "no volume property", "No volume property", [&]() { integrator->SetVolumeProperty(nullptr); });
  vtkNew<vtkVolumeProperty> noNodes;
  vtkNew<vtkPiecewiseFunction> emptyOpacity;
  noNodes->SetScalarOpacity(emptyOpacity);
  expectError("opacity function without nodes", "scalar opacity function has no nodes",
    [&]() { integrator->SetVolumeProperty(noNodes); });
  expectError(
    "tolerance 0", "Tolerance must be positive", [&]() { integrator->SetTolerance(0.0); });
  expectError("tolerance NaN", "Tolerance must be positive",
    [&]() { integrator->SetTolerance(std::numeric_limits<double>::quiet_NaN()); });
  expectError("negative step", "MinStep must be positive", [&]() { integrator->SetMinStep(-0.1); });
  expectError(
    "h_min > h_max", "MinStep (3) exceeds MaxStep (2)", [&]() { integrator->SetMinStep(3.0); });
  expectError("h0 outside [h_min, h_max]", "InitialStep (5) lies outside",
    [&]() { integrator->SetInitialStep(5.0); });
  expectError(
    "output size 0", "image must be at least 1 x 1", [&]() { integrator->SetOutputSize(0, 16); });
  expectError("no camera", "No camera", [&]() { integrator->SetCamera(nullptr); });

  // Per ray: a zero direction is an error (-1), a ray that misses is zeros, not an error.
  makeValid();
  double rgba[4] = { 9, 9, 9, 9 };
  const double origin[3] = { -10.0, 7.5, 7.5 };
  const double none[3] = { 0.0, 0.0, 0.0 };
  observer->Clear();
  const int zero = integrator->IntegrateRay(origin, none, rgba);
  Report(zero == -1 && observer->GetError() && rgba[0] == 0.0 && rgba[3] == 0.0,
    "zero-length direction: -1, an error, rgba zero");
  const double away[3] = { -1.0, 0.0, 0.0 };
  observer->Clear();
  const int missed = integrator->IntegrateRay(origin, away, rgba);
  Report(missed == 0 && !observer->GetError() && rgba[3] == 0.0, "a ray that misses: 0, no error");
  const double toward[3] = { 1.0, 0.01, 0.02 };
  const int hit = integrator->IntegrateRay(origin, toward, rgba);
  Report(
    hit > 0 && rgba[3] > 0.0 && !observer->GetError(), "then a ray through the volume integrates");

  // Degenerate data renders: a single slice, and NaN / Inf scalars (transparent).
  vtkNew<vtkImageData> slice;
  slice->SetDimensions(16, 16, 1);
  slice->AllocateScalars(VTK_DOUBLE, 1);
  vtkDataArray* sliceScalars = slice->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < sliceScalars->GetNumberOfTuples(); ++i)
  {
    sliceScalars->SetTuple1(i, 0.8);
  }
  makeValid();
  integrator->SetInputData(slice);
  const double down[3] = { 0.0, 0.0, -1.0 };
  const double above[3] = { 7.0, 7.0, 5.0 };
  observer->Clear();
  integrator->IntegrateRay(above, down, rgba);
  // One spacing of s = 0.8: alpha = 1 - (1 - 0.4 * 0.8)^1.
  Report(!observer->GetError() && std::abs(rgba[3] - 0.32) < 1e-9,
    "single slice: a one-spacing slab, alpha = 0.32 exactly through it");

  vtkNew<vtkImageData> holes;
  holes->DeepCopy(volume);
  vtkDataArray* s = holes->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); i += 7)
  {
    s->SetTuple1(i,
      (i % 2) ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity());
  }
  makeValid();
  integrator->SetInputData(holes);
  for (int method : { vtkAdaptiveVolumeIntegrator::RIEMANN, vtkAdaptiveVolumeIntegrator::COUPLED,
         vtkAdaptiveVolumeIntegrator::DECOUPLED, vtkAdaptiveVolumeIntegrator::REFERENCE })
  {
    integrator->SetIntegrationMethod(method);
    observer->Clear();
    integrator->Update();
    vtkDataArray* out = integrator->GetOutput()->GetPointData()->GetArray("RGBA");
    bool finite = out != nullptr;
    for (vtkIdType i = 0; finite && i < out->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        finite = finite && std::isfinite(out->GetComponent(i, c)) && out->GetComponent(i, c) >= 0.0;
      }
    }
    Report(!observer->GetError() && finite,
      std::string("NaN and Inf scalars: finite output, ") +
        integrator->GetIntegrationMethodAsString());
  }
  integrator->SetIntegrationMethodToCoupled();

  std::printf("%d failed\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
