// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Error control on Marschner-Lobb 64^3 (fM = 6, alpha = 0.25), 128^2 oblique parallel view,
// smooth and spike transfer functions: under the budget control, coupled and decoupled stay
// within epsilon of the reference on at least 99.9% of rays in every channel, for epsilon in
// {0.01, 0.005, 0.001}. Their cost is printed beside the largest Riemann step that reaches the
// same accuracy (4 voxels down to 0.005); on the spike they must be cheaper, and keep epsilon
// where Riemann h = 0.1 does not. The paper control's numbers are printed.
#include "vtkAdaptiveVolumeImageComparison.h"
#include "vtkAdaptiveVolumeIntegrator.h"
#include "vtkAdaptiveVolumePresets.h"
#include "vtkMarschnerLobbSource.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
constexpr double RequiredFraction = 0.999;
const double Tolerances[3] = { 0.01, 0.005, 0.001 };
const double RiemannSteps[] = { 4.0, 3.0, 2.0, 1.5, 1.0, 0.75, 0.5, 0.4, 0.3, 0.2, 0.1, 0.05, 0.025,
  0.01, 0.005 };
// The paper's finest step: on the spike it keeps no epsilon, where the budget control does.
constexpr double PaperFinestStep = 0.1;

struct Outcome
{
  double Within;      // worst channel's fraction of covered rays within epsilon
  double Evaluations; // mean per covered ray
  double MaxError;
};

Outcome Measure(vtkAdaptiveVolumeIntegrator* integrator, vtkImageData* reference, double eps)
{
  integrator->Update();
  vtkImageData* image = integrator->GetOutput();
  vtkNew<vtkAdaptiveVolumeImageComparison> comparison;
  comparison->Compare(image, reference, eps);
  Outcome o{ 1.0, 0.0, 0.0 };
  for (int c = 0; c < 4; ++c)
  {
    o.Within = std::min(o.Within, 1.0 - comparison->GetFractionAbove(c));
    o.MaxError = std::max(o.MaxError, comparison->GetMaxError(c));
  }
  o.Evaluations = comparison->GetMeanEvaluations();
  return o;
}
} // namespace

int TestIntegratorErrorControl(int, char*[])
{
  vtkNew<vtkMarschnerLobbSource> source;
  source->SetSize(64);
  const double c = 31.5;
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(c, c, c);
  camera->SetPosition(c + 140.8, c - 89.6, c + 102.4);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(57.6);
  camera->SetClippingRange(0.1, 640.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkAdaptiveVolumeIntegrator> integrator;
  integrator->SetInputConnection(source->GetOutputPort());
  integrator->SetVolumeProperty(property);
  integrator->SetCamera(camera);
  integrator->SetOutputSize(128, 128);

  int failures = 0;
  for (const char* preset : { "MarschnerLobbSmooth", "MarschnerLobbSpike" })
  {
    vtkAdaptiveVolumePresets::Apply(preset, property);
    integrator->SetIntegrationMethodToReference();
    integrator->Update();
    vtkNew<vtkImageData> reference;
    reference->DeepCopy(integrator->GetOutput());

    // The cheapest (largest) Riemann step that keeps each epsilon on 99.9% of rays.
    double riemannStep[3] = { 0, 0, 0 }, riemannCost[3] = { 0, 0, 0 };
    integrator->SetIntegrationMethodToRiemann();
    for (double h : RiemannSteps)
    {
      integrator->SetRiemannStep(h);
      bool all = true;
      for (int k = 0; k < 3; ++k)
      {
        if (riemannStep[k] == 0.0)
        {
          integrator->SetTolerance(Tolerances[k]); // early termination follows epsilon too
          const Outcome o = Measure(integrator, reference, Tolerances[k]);
          if (o.Within >= RequiredFraction)
          {
            riemannStep[k] = h;
            riemannCost[k] = o.Evaluations;
          }
        }
        all = all && riemannStep[k] > 0.0;
      }
      if (all)
      {
        break;
      }
    }

    vtkNew<vtkAdaptiveVolumeImageComparison> self;
    self->Compare(reference, reference, 1.0);
    std::printf("\n%s: reference %.0f evaluations per ray\n", preset, self->GetMeanEvaluations());
    std::printf("| control | method | eps | rays within eps (worst channel) | max error | "
                "evaluations per ray | Riemann step reaching it | its evaluations | ratio |\n");
    for (int control : { vtkAdaptiveVolumeIntegrator::BUDGET, vtkAdaptiveVolumeIntegrator::PAPER })
    {
      integrator->SetErrorControl(control);
      for (int method :
        { vtkAdaptiveVolumeIntegrator::COUPLED, vtkAdaptiveVolumeIntegrator::DECOUPLED })
      {
        integrator->SetIntegrationMethod(method);
        for (int k = 0; k < 3; ++k)
        {
          integrator->SetTolerance(Tolerances[k]);
          const Outcome o = Measure(integrator, reference, Tolerances[k]);
          const double ratio = riemannCost[k] > 0.0 ? riemannCost[k] / o.Evaluations : 0.0;
          std::printf("| %s | %s | %g | %.3f%% | %.2e | %.1f | %g | %.1f | %.2fx |\n",
            integrator->GetErrorControlAsString(), integrator->GetIntegrationMethodAsString(),
            Tolerances[k], 100.0 * o.Within, o.MaxError, o.Evaluations, riemannStep[k],
            riemannCost[k], ratio);
          if (control != vtkAdaptiveVolumeIntegrator::BUDGET)
          {
            continue; // the paper's scheme is reproduced, not held to the promise
          }
          if (o.Within < RequiredFraction)
          {
            std::printf("FAILED: fewer than 99.9%% of rays within eps\n");
            ++failures;
          }
          // On the smooth function the coarsest midpoint Riemann sum within eps is cheaper
          // (its errors cancel along the ray; the estimates that certify each step cannot know
          // that): there the ratio is reported, not required. On the spike the budget control
          // must be cheaper than the Riemann step of the same accuracy, and keep what Riemann
          // at the paper's finest step does not.
          if (std::string(preset) == "MarschnerLobbSpike" &&
            (!(riemannCost[k] > o.Evaluations) ||
              (riemannStep[k] >= PaperFinestStep && riemannStep[k] > 0.0)))
          {
            std::printf("FAILED: no cheaper than the Riemann step of the same accuracy, or "
                        "Riemann h = %g keeps it\n",
              PaperFinestStep);
            ++failures;
          }
        }
      }
    }
  }
  integrator->SetErrorControlToBudget();
  std::printf("%d failed\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
