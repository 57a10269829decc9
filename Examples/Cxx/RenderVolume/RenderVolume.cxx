// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkAdaptiveVolumeMapper in an ordinary VTK pipeline, where vtkGPUVolumeRayCastMapper would
// be: source -> mapper -> volume -> renderer -> window -> PNG.
//
//   RenderVolume OUTPUT.png
#include "vtkAdaptiveVolumeMapper.h"
#include "vtkAdaptiveVolumePresets.h"
#include "vtkMarschnerLobbSource.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: %s OUTPUT.png\n", argv[0]);
    return 2;
  }
  vtkNew<vtkMarschnerLobbSource> source;
  source->SetSize(64);

  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  vtkAdaptiveVolumePresets::Apply("MarschnerLobbSpike", property);

  vtkNew<vtkAdaptiveVolumeMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetIntegrationMethodToCoupled();
  mapper->SetTolerance(0.005);

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(35.0);
  renderer->ResetCamera();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(argv[1]);
  writer->Write();
  return 0;
}
