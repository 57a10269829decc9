// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The MRI head (ch2.nii.gz, Debian's mricron-data; skipped where absent), coupled at epsilon 0.005,
// parallel projection, from the left side: the profile of the face.
#include "avrMapperTestScene.h"

#include "vtkRegressionTestImage.h"

int TestAdaptiveVolumeMapperHead(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> data = avrtest::Head();
  if (!data)
  {
    return VTK_SKIP_RETURN_CODE;
  }
  vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property("MRIHead", data);
  avrtest::Scene scene(data, property, 160, 160);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetPosition(-1.0, 0.0, 0.0); // from the left (+x is the subject's right)
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  scene.View(0.0, 0.0, true);
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return result == vtkTesting::FAILED ? 1 : 0;
}
