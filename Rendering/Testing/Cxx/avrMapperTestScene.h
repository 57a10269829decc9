// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// What the GPU mapper's tests share: the datasets, a window with one mapper in it, the float
// image of the window and the CPU reference image of the same view, and their comparison.
#ifndef avrMapperTestScene_h
#define avrMapperTestScene_h

#include "vtkAdaptiveVolumeFloatCapture.h"
#include "vtkAdaptiveVolumeImageComparison.h"
#include "vtkAdaptiveVolumeIntegrator.h"
#include "vtkAdaptiveVolumeMapper.h"
#include "vtkAdaptiveVolumePresets.h"
#include "vtkMarschnerLobbSource.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace avrtest
{
// The Colin27 T1 head, 181 x 217 x 181, 8-bit, 1 mm: ch2.nii.gz in the folder the CMake cache
// variable AdaptiveVolume_MRI_DIR names (Debian's mricron-data), which CTest passes to the tests
// in their environment under the same name.
constexpr const char* HeadFolderVariable = "AdaptiveVolume_MRI_DIR";
constexpr const char* HeadName = "ch2.nii.gz";

// What float arithmetic adds to a GPU image on top of the integrator's own error, as an
// allowance beside epsilon: GPU and CPU integrating the same midpoint sum (h = 0.1 voxels)
// differ by at most 6e-5 on Marschner-Lobb, the head, the spike and the band (the transfer
// functions are evaluated from their nodes on both paths; TestAdaptiveVolumeMapperAgreement
// prints it).
constexpr double FloatFloor = 2e-4;

inline vtkSmartPointer<vtkImageData> MarschnerLobb(int size)
{
  vtkNew<vtkMarschnerLobbSource> source;
  source->SetSize(size);
  source->Update();
  return source->GetOutput();
}

// The head, or null with a message saying why the check that needs it is skipped.
inline vtkSmartPointer<vtkImageData> Head()
{
  const char* folder = std::getenv(HeadFolderVariable);
  const std::string path = std::string(folder ? folder : "") + "/" + HeadName;
  if (!folder || !std::ifstream(path).good())
  {
    std::printf("skipped: no %s in %s = '%s' (install Debian's mricron-data, or set the CMake "
                "cache variable to the folder that holds it)\n",
      HeadName, HeadFolderVariable, folder ? folder : "");
    return nullptr;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

// A property with a named preset over the data's range and trilinear interpolation.
inline vtkSmartPointer<vtkVolumeProperty> Property(const char* preset, vtkImageData* data)
{
  double range[2];
  data->GetPointData()->GetScalars()->GetRange(range);
  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  vtkAdaptiveVolumePresets::Apply(preset, property, range[0], range[1]);
  return property;
}

// The one render window of the process: Xlib sometimes aborts when a second window is made
// after the first is destroyed.
inline vtkRenderWindow* SharedWindow()
{
  static vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  return window;
}

// One renderer with one volume drawn by an adaptive mapper, black background, in the shared
// window.
struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window = SharedWindow();
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkAdaptiveVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkAdaptiveVolumeFloatCapture> Capture;

  Scene(vtkImageData* data, vtkVolumeProperty* property, int width, int height)
  {
    this->Window->SetSize(width, height);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Mapper->SetInputData(data);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(property);
    this->Renderer->AddVolume(this->Volume);
    this->Capture->SetRenderer(this->Renderer);
  }

  ~Scene()
  {
    this->Renderer->ReleaseGraphicsResources(this->Window);
    this->Window->RemoveRenderer(this->Renderer);
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // An oblique view of the whole volume: azimuth and elevation in degrees.
  void View(double azimuth, double elevation, bool parallel)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetParallelProjection(parallel);
    this->Renderer->ResetCamera();
    camera->Azimuth(azimuth);
    camera->Elevation(elevation);
    camera->OrthogonalizeViewUp();
    this->Renderer->ResetCamera();
    this->Renderer->ResetCameraClippingRange();
  }

  // The window's float colour ("RGBA", premultiplied), a copy.
  vtkSmartPointer<vtkImageData> Colour()
  {
    vtkNew<vtkImageData> copy;
    copy->DeepCopy(this->Capture->Capture());
    return copy;
  }

  // The window's float colour with the mapper's "Evaluations" per pixel, a copy; the number
  // of truncated rays in \p truncated.
  vtkSmartPointer<vtkImageData> ColourAndEvaluations(int* truncated)
  {
    this->Capture->SetMapper(this->Mapper);
    vtkNew<vtkImageData> copy;
    copy->DeepCopy(this->Capture->Capture());
    *truncated = static_cast<int>(this->Capture->GetTruncatedRays());
    this->Capture->SetMapper(nullptr);
    return copy;
  }

  // Mean evaluations per ray over the pixels \p reference covers; the number of truncated
  // rays in \p truncated.
  double Evaluations(vtkImageData* reference, int* truncated)
  {
    vtkNew<vtkAdaptiveVolumeImageComparison> comparison;
    comparison->Compare(this->ColourAndEvaluations(truncated), reference, 1.0);
    return comparison->GetMeanEvaluations();
  }

  // The CPU reference image of the renderer's current view and size.
  // The CPU path over this scene's data, property and view; the caller sets the method.
  vtkSmartPointer<vtkAdaptiveVolumeIntegrator> Integrator()
  {
    vtkNew<vtkAdaptiveVolumeIntegrator> integrator;
    integrator->SetInputData(this->Mapper->GetInput());
    integrator->SetVolumeProperty(this->Volume->GetProperty());
    integrator->SetCamera(this->Renderer->GetActiveCamera());
    const int* size = this->Window->GetSize();
    integrator->SetOutputSize(size[0], size[1]);
    return integrator;
  }

  // The integrator's image, kept when the integrator runs again.
  static vtkSmartPointer<vtkImageData> Run(vtkAdaptiveVolumeIntegrator* integrator)
  {
    integrator->Update();
    vtkNew<vtkImageData> copy;
    copy->DeepCopy(integrator->GetOutput());
    return copy;
  }

  vtkSmartPointer<vtkImageData> Reference()
  {
    vtkSmartPointer<vtkAdaptiveVolumeIntegrator> integrator = this->Integrator();
    integrator->SetIntegrationMethodToReference();
    return Run(integrator);
  }
};

// The largest channel difference of two images' "RGBA" arrays over all pixels, or over those
// where \p evaluations (of \p a) and \p b hold the same "Evaluations" (the same steps).
inline double MaxDifference(vtkImageData* a, vtkImageData* b, vtkImageData* evaluations = nullptr)
{
  vtkDataArray* x = a->GetPointData()->GetArray("RGBA");
  vtkDataArray* y = b->GetPointData()->GetArray("RGBA");
  vtkDataArray* steps =
    evaluations ? evaluations->GetPointData()->GetArray("Evaluations") : nullptr;
  vtkDataArray* otherSteps = b->GetPointData()->GetArray("Evaluations");
  double worst = 0.0;
  for (vtkIdType p = 0; p < x->GetNumberOfTuples(); ++p)
  {
    if (steps && steps->GetTuple1(p) != otherSteps->GetTuple1(p))
    {
      continue;
    }
    for (int c = 0; c < 4; ++c)
    {
      worst = std::max(worst, std::abs(x->GetComponent(p, c) - y->GetComponent(p, c)));
    }
  }
  return worst;
}

// The fraction of the pixels \p reference covers on which two images hold the same
// "Evaluations".
inline double SameEvaluations(vtkImageData* a, vtkImageData* b, vtkImageData* reference)
{
  vtkDataArray* x = a->GetPointData()->GetArray("Evaluations");
  vtkDataArray* y = b->GetPointData()->GetArray("Evaluations");
  vtkDataArray* covered = reference->GetPointData()->GetArray("Evaluations");
  vtkIdType same = 0, count = 0;
  for (vtkIdType p = 0; p < covered->GetNumberOfTuples(); ++p)
  {
    if (covered->GetTuple1(p) > 0.0)
    {
      ++count;
      same += x->GetTuple1(p) == y->GetTuple1(p) ? 1 : 0;
    }
  }
  return count ? static_cast<double>(same) / count : 1.0;
}

// Compares at tolerance + FloatFloor, prints the per-channel percentages within and
// the largest error, and returns the worst channel's fraction within.
inline double Agreement(const std::string& label, vtkImageData* image, vtkImageData* reference,
  double tolerance, double floor = FloatFloor)
{
  vtkNew<vtkAdaptiveVolumeImageComparison> comparison;
  comparison->Compare(image, reference, tolerance + floor);
  double worst = 1.0;
  std::printf("  %-44s within eps + %.4g: R %6.2f%%  G %6.2f%%  B %6.2f%%  A %6.2f%%   max %.4f\n",
    label.c_str(), floor, 100.0 * (1.0 - comparison->GetFractionAbove(0)),
    100.0 * (1.0 - comparison->GetFractionAbove(1)),
    100.0 * (1.0 - comparison->GetFractionAbove(2)),
    100.0 * (1.0 - comparison->GetFractionAbove(3)),
    std::max(std::max(comparison->GetMaxError(0), comparison->GetMaxError(1)),
      std::max(comparison->GetMaxError(2), comparison->GetMaxError(3))));
  for (int c = 0; c < 4; ++c)
  {
    worst = std::min(worst, 1.0 - comparison->GetFractionAbove(c));
  }
  return worst;
}
} // namespace avrtest

#endif
