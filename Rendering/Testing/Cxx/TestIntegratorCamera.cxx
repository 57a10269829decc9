// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Pixel centres are the renderer's: a small blob seen by vtkAdaptiveVolumeIntegrator and by
// VTK's GPU ray caster in the same (non-square) view lands on the same spot, to a fraction
// of a pixel, in a parallel and in a perspective projection.
#include "vtkAdaptiveVolumeIntegrator.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdio>

namespace
{
constexpr int Width = 120;
constexpr int Height = 90;
constexpr double AllowedShift = 0.1; // pixels

// Centroid of the red channel (premultiplied or not: a white blob on black).
bool Centroid(vtkImageData* image, double centroid[2])
{
  vtkDataArray* pixels = image->GetPointData()->GetScalars();
  double sum = 0.0, x = 0.0, y = 0.0;
  for (int j = 0; j < Height; ++j)
  {
    for (int i = 0; i < Width; ++i)
    {
      const double w = pixels->GetComponent(static_cast<vtkIdType>(j) * Width + i, 0);
      sum += w;
      x += w * i;
      y += w * j;
    }
  }
  centroid[0] = x / sum;
  centroid[1] = y / sum;
  return sum > 0.0;
}
} // namespace

int TestIntegratorCamera(int, char*[])
{
  // A Gaussian blob off the volume's centre, so that an offset of half a pixel shows.
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(32, 32, 32);
  volume->SetSpacing(1.0, 1.0, 1.0);
  volume->AllocateScalars(VTK_FLOAT, 1);
  const double centre[3] = { 11.3, 19.6, 14.2 };
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
      {
        const double r2 = (i - centre[0]) * (i - centre[0]) + (j - centre[1]) * (j - centre[1]) +
          (k - centre[2]) * (k - centre[2]);
        volume->SetScalarComponentFromDouble(i, j, k, 0, std::exp(-r2 / (2.0 * 1.6 * 1.6)));
      }

  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, 0.6);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();

  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(volume);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.05);
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(actor);
  renderer->SetBackground(0.0, 0.0, 0.0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(Width, Height);
  window->AddRenderer(renderer);
  window->SetMultiSamples(0);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(15.5, 15.5, 15.5);
  camera->SetPosition(70.0, -20.0, 40.0);
  camera->SetViewUp(0.0, 0.0, 1.0);

  vtkNew<vtkAdaptiveVolumeIntegrator> integrator;
  integrator->SetInputData(volume);
  integrator->SetVolumeProperty(property);
  integrator->SetCamera(camera);
  integrator->SetOutputSize(Width, Height);
  integrator->SetIntegrationMethodToReference();

  int failures = 0;
  for (bool parallel : { true, false })
  {
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(18.0);
    camera->SetViewAngle(35.0);
    renderer->ResetCameraClippingRange();
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->Update();
    integrator->Modified();
    integrator->Update();
    double rendered[2], integrated[2];
    const bool both =
      Centroid(grab->GetOutput(), rendered) && Centroid(integrator->GetOutput(), integrated);
    const double shift = std::hypot(rendered[0] - integrated[0], rendered[1] - integrated[1]);
    const bool ok = both && shift < AllowedShift;
    std::printf("%s %s: centroid rendered (%.3f, %.3f), integrated (%.3f, %.3f), shift %.3f px "
                "(allowed %.2f)\n",
      ok ? "  ok  " : "FAILED", parallel ? "parallel" : "perspective", rendered[0], rendered[1],
      integrated[0], integrated[1], shift, AllowedShift);
    failures += ok ? 0 : 1;
  }
  std::printf("%d failed\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
