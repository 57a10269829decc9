// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The camera inside the volume: Marschner-Lobb 64^3 seen from a point inside it, looking
// along the diagonal (coupled, perspective, wide view angle; smooth transfer function, its
// opacity per 32 voxels). Rays start at the near plane.
#include "avrMapperTestScene.h"

#include "vtkRegressionTestImage.h"

int TestAdaptiveVolumeMapperCameraInside(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> data = avrtest::MarschnerLobb(64);
  vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property("MarschnerLobbSmooth", data);
  property->SetScalarOpacityUnitDistance(32.0);
  avrtest::Scene scene(data, property, 200, 200);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(20.0, 12.0, 16.0);
  camera->SetFocalPoint(50.0, 45.0, 40.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(70.0);
  camera->SetClippingRange(0.5, 200.0);
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return result == vtkTesting::FAILED ? 1 : 0;
}
