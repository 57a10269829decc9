// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Renders Marschner-Lobb with the CPU integrator in an ordinary VTK pipeline and writes the
// image as a PNG: source -> vtkAdaptiveVolumeIntegrator -> colour over black -> vtkPNGWriter.
//
//   IntegrateImage OUTPUT.png
#include "vtkAdaptiveVolumeIntegrator.h"
#include "vtkAdaptiveVolumePresets.h"
#include "vtkMarschnerLobbSource.h"

#include "vtkCamera.h"
#include "vtkImageExtractComponents.h"
#include "vtkImageShiftScale.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkVolumeProperty.h"

#include <cstdio>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: %s OUTPUT.png\n", argv[0]);
    return 2;
  }
  vtkNew<vtkMarschnerLobbSource> source;
  source->SetSize(48);

  vtkNew<vtkVolumeProperty> property;
  vtkAdaptiveVolumePresets::Apply("MarschnerLobbSmooth", property);
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(23.5, 23.5, 23.5);
  camera->SetPosition(120.0, -60.0, 90.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);

  vtkNew<vtkAdaptiveVolumeIntegrator> integrator;
  integrator->SetInputConnection(source->GetOutputPort());
  integrator->SetVolumeProperty(property);
  integrator->SetCamera(camera);
  integrator->SetOutputSize(200, 200);
  integrator->SetIntegrationMethodToCoupled();
  integrator->SetTolerance(0.005);

  // Premultiplied RGB over black is the RGB itself: keep it, as 8 bits.
  vtkNew<vtkImageExtractComponents> rgb;
  rgb->SetInputConnection(integrator->GetOutputPort());
  rgb->SetComponents(0, 1, 2);
  vtkNew<vtkImageShiftScale> bytes;
  bytes->SetInputConnection(rgb->GetOutputPort());
  bytes->SetScale(255.0);
  bytes->SetOutputScalarTypeToUnsignedChar();
  bytes->ClampOverflowOn();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(bytes->GetOutputPort());
  writer->SetFileName(argv[1]);
  writer->Write();
  std::printf("%s: %lld integrand evaluations\n", argv[1],
    static_cast<long long>(integrator->GetLastEvaluations()));
  return integrator->GetLastEvaluations() > 0 ? 0 : 1;
}
