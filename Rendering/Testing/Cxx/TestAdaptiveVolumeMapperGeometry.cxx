// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Opaque geometry through the volume: a sphere half inside Marschner-Lobb 64^3 (smooth
// transfer function, its opacity per 16 voxels). The volume ends at the depth buffer (coupled,
// perspective): the half of the sphere inside the volume is veiled by what lies in front of it,
// the half outside is bare, and the volume behind the sphere is hidden.
#include "avrMapperTestScene.h"

#include "vtkActor.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkSphereSource.h"

int TestAdaptiveVolumeMapperGeometry(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> data = avrtest::MarschnerLobb(64);
  vtkSmartPointer<vtkVolumeProperty> property = avrtest::Property("MarschnerLobbSmooth", data);
  property->SetScalarOpacityUnitDistance(16.0);
  avrtest::Scene scene(data, property, 200, 200);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(63.0, 31.5, 40.0);
  sphere->SetRadius(18.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  sphereActor->GetProperty()->SetColor(0.9, 0.3, 0.2);
  scene.Renderer->AddActor(sphereActor);

  scene.View(40.0, 25.0, false);
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return result == vtkTesting::FAILED ? 1 : 0;
}
