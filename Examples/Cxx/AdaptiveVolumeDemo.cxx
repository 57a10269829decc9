// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The README's main job: renders the embedded default dataset (Marschner-Lobb 64^3) with the
// GPU mapper (vtkAdaptiveVolumeMapper, read back as float), coupled epsilon = 0.005 against
// Riemann h = 0.5, beside the CPU reference of the same view, for a smooth and a spike transfer
// function; writes the images and a montage with error maps, and prints a speed/error table
// (the CPU integrator's coupled run included).
//
//   AdaptiveVolumeDemo [--out DIR] [--size PIXELS] [--volume POINTS]
#include "vtkAdaptiveVolumeFloatCapture.h"
#include "vtkAdaptiveVolumeImageComparison.h"
#include "vtkAdaptiveVolumeIntegrator.h"
#include "vtkAdaptiveVolumeMapper.h"
#include "vtkAdaptiveVolumePresets.h"
#include "vtkMarschnerLobbSource.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
constexpr double DemoTolerance = 0.005;
constexpr double DemoRiemannStep = 0.5;
constexpr int TimedFrames = 3; // the median of these, after one untimed frame

struct Run
{
  std::string Label;
  vtkSmartPointer<vtkImageData> Image;
  double Seconds;
};

Run Render(vtkAdaptiveVolumeIntegrator* integrator, const std::string& label)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  integrator->Modified();
  integrator->Update();
  timer->StopTimer();
  Run run{ label, vtkSmartPointer<vtkImageData>::New(), timer->GetElapsedTime() };
  run.Image->DeepCopy(integrator->GetOutput());
  return run;
}

// The GPU mapper's image (float, with its evaluation counts) and the median time of a frame.
Run Render(
  vtkRenderWindow* window, vtkAdaptiveVolumeFloatCapture* capture, const std::string& label)
{
  window->Render();
  std::vector<double> seconds;
  for (int k = 0; k < TimedFrames; ++k)
  {
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    window->Render();
    timer->StopTimer();
    seconds.push_back(timer->GetElapsedTime());
  }
  std::sort(seconds.begin(), seconds.end());
  Run run{ label, vtkSmartPointer<vtkImageData>::New(), seconds[TimedFrames / 2] };
  run.Image->DeepCopy(capture->Capture());
  return run;
}

// The OpenGL renderer string (e.g. llvmpipe), from the window's capabilities report.
std::string RendererName(vtkRenderWindow* window)
{
  const std::string report = window->ReportCapabilities() ? window->ReportCapabilities() : "";
  const std::string key = "OpenGL renderer string:";
  const size_t at = report.find(key);
  if (at == std::string::npos)
  {
    return "unknown";
  }
  const size_t begin = report.find_first_not_of(' ', at + key.size());
  return report.substr(begin, report.find('\n', begin) - begin);
}

// Premultiplied RGBA over black, as 8-bit RGB.
void ToRGB(vtkImageData* image, int width, int height, std::vector<unsigned char>& rgb)
{
  vtkDataArray* rgba = image->GetPointData()->GetScalars();
  rgb.resize(static_cast<size_t>(3) * width * height);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(width) * height; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[3 * i + c] = static_cast<unsigned char>(
        std::lround(255.0 * std::min(std::max(rgba->GetComponent(i, c), 0.0), 1.0)));
    }
  }
}

// Largest channel error in units of the tolerance: grey up to the tolerance, red beyond it.
void ToErrorMap(vtkImageData* image, vtkImageData* reference, int width, int height,
  std::vector<unsigned char>& rgb)
{
  vtkDataArray* x = image->GetPointData()->GetScalars();
  vtkDataArray* y = reference->GetPointData()->GetScalars();
  rgb.resize(static_cast<size_t>(3) * width * height);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(width) * height; ++i)
  {
    double e = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      e = std::max(e, std::abs(x->GetComponent(i, c) - y->GetComponent(i, c)));
    }
    const double v = e / DemoTolerance;
    const unsigned char grey = static_cast<unsigned char>(std::lround(200.0 * std::min(v, 1.0)));
    const bool over = v > 1.0;
    rgb[3 * i + 0] = over ? 255 : grey;
    rgb[3 * i + 1] = over ? 40 : grey;
    rgb[3 * i + 2] = over ? 30 : grey;
  }
}

void WritePNG(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetNumberOfComponents(3);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  std::copy(rgb.begin(), rgb.end(), pixels->GetPointer(0));
  image->GetPointData()->SetScalars(pixels);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
}
} // namespace

int main(int argc, char* argv[])
{
  std::string out = "demo-output";
  int size = 256;
  int volume = 64;
  for (int i = 1; i < argc; ++i)
  {
    const bool hasValue = i + 1 < argc;
    if (!std::strcmp(argv[i], "--out") && hasValue)
    {
      out = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--size") && hasValue)
    {
      size = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--volume") && hasValue)
    {
      volume = std::atoi(argv[++i]);
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--out DIR] [--size PIXELS] [--volume POINTS]\n", argv[0]);
      return 2;
    }
  }
  if (size < 8 || volume < 2)
  {
    std::fprintf(stderr, "--size must be at least 8 and --volume at least 2\n");
    return 2;
  }
  mkdir(out.c_str(), 0755);

  vtkNew<vtkMarschnerLobbSource> source;
  source->SetSize(volume);
  source->Update();
  const double center = 0.5 * (volume - 1);
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(center, center, center);
  camera->SetPosition(center + 2.2 * volume, center - 1.4 * volume, center + 1.6 * volume);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.9 * volume);
  camera->SetClippingRange(0.1, 10.0 * volume);

  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkAdaptiveVolumeIntegrator> integrator;
  integrator->SetInputConnection(source->GetOutputPort());
  integrator->SetVolumeProperty(property);
  integrator->SetCamera(camera);
  integrator->SetOutputSize(size, size);
  integrator->SetTolerance(DemoTolerance);

  vtkNew<vtkAdaptiveVolumeMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetTolerance(DemoTolerance);
  mapper->SetRiemannStep(DemoRiemannStep);
  vtkNew<vtkVolume> prop;
  prop->SetMapper(mapper);
  prop->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetActiveCamera(camera);
  renderer->AddVolume(prop);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkAdaptiveVolumeFloatCapture> capture;
  capture->SetRenderer(renderer);
  capture->SetMapper(mapper);
  window->Render();

  std::printf("Marschner-Lobb %d^3, %d x %d rays, tolerance %g; OpenGL renderer: %s\n\n", volume,
    size, size, DemoTolerance, RendererName(window).c_str());
  std::printf("| transfer function | path | method | time (s) | evaluations per ray (rays that "
              "meet the volume) | rays > eps (R, G, B, A) %% | max error |\n");
  std::printf("|---|---|---|---|---|---|---|\n");

  const int panels = 5;
  std::vector<unsigned char> montage(static_cast<size_t>(3) * panels * size * 2 * size, 0);
  const char* presets[2] = { "MarschnerLobbSmooth", "MarschnerLobbSpike" };
  for (int row = 0; row < 2; ++row)
  {
    vtkAdaptiveVolumePresets::Apply(presets[row], property);
    integrator->SetIntegrationMethodToReference();
    const Run reference = Render(integrator, "Reference");
    integrator->SetIntegrationMethodToCoupled();
    const Run cpuCoupled = Render(integrator, "Coupled eps=0.005");
    mapper->SetIntegrationMethodToRiemann();
    const Run riemann = Render(window, capture, "Riemann h=0.5");
    mapper->SetIntegrationMethodToCoupled();
    const Run coupled = Render(window, capture, "Coupled eps=0.005");

    std::vector<std::vector<unsigned char>> tiles(panels);
    const Run* runs[4] = { &reference, &cpuCoupled, &riemann, &coupled };
    const char* paths[4] = { "CPU", "CPU", "GPU", "GPU" };
    for (int k = 0; k < 4; ++k)
    {
      std::string name = runs[k]->Label.substr(0, runs[k]->Label.find(' '));
      std::transform(name.begin(), name.end(), name.begin(), ::tolower);
      std::vector<unsigned char> rgb;
      ToRGB(runs[k]->Image, size, size, rgb);
      WritePNG(out + "/" + presets[row] + "-" + paths[k] + "-" + name + ".png", rgb, size, size);
      vtkNew<vtkAdaptiveVolumeImageComparison> comparison;
      comparison->Compare(runs[k]->Image, reference.Image, DemoTolerance);
      double maxError = 0.0;
      for (int c = 0; c < 4; ++c)
      {
        maxError = std::max(maxError, comparison->GetMaxError(c));
      }
      std::printf("| %s | %s | %s | %.2f | %.1f | %.2f, %.2f, %.2f, %.2f | %.2e |\n", presets[row],
        paths[k], runs[k]->Label.c_str(), runs[k]->Seconds, comparison->GetMeanEvaluations(),
        100.0 * comparison->GetFractionAbove(0), 100.0 * comparison->GetFractionAbove(1),
        100.0 * comparison->GetFractionAbove(2), 100.0 * comparison->GetFractionAbove(3), maxError);
    }
    ToRGB(reference.Image, size, size, tiles[0]);
    ToRGB(riemann.Image, size, size, tiles[1]);
    ToRGB(coupled.Image, size, size, tiles[2]);
    ToErrorMap(riemann.Image, reference.Image, size, size, tiles[3]);
    ToErrorMap(coupled.Image, reference.Image, size, size, tiles[4]);
    // The montage's rows run bottom-up in VTK's image order: the first preset goes on top.
    const int top = 1 - row;
    for (int k = 0; k < panels; ++k)
    {
      for (int j = 0; j < size; ++j)
      {
        std::copy_n(&tiles[k][static_cast<size_t>(3) * j * size], 3 * size,
          &montage[3 * ((static_cast<size_t>(top) * size + j) * panels * size + k * size)]);
      }
    }
  }
  WritePNG(out + "/demo.png", montage, panels * size, 2 * size);
  std::printf("\nColumns of %s/demo.png: the CPU reference, the GPU mapper's Riemann h=0.5 and "
              "coupled eps=0.005, then the largest channel error of those two (grey up to eps, "
              "red above).\nTimes: the CPU integrator's Update(), the median of %d window "
              "renders for the GPU mapper; compare within a path.\n",
    out.c_str(), TimedFrames);
  return 0;
}
