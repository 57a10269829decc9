// The README's main job: renders the embedded default dataset (Marschner-Lobb 64^3) with the
// CPU integrator, coupled epsilon = 0.005 against Riemann h = 0.5 and the reference, for a
// smooth and a spike transfer function; writes the images and a montage with error maps, and
// prints a speed/error table.
//
//   AdaptiveVolumeDemo [--out DIR] [--size PIXELS] [--volume POINTS]
#include "vtkAdaptiveVolumeImageComparison.h"
#include "vtkAdaptiveVolumeIntegrator.h"
#include "vtkAdaptiveVolumePresets.h"
#include "vtkMarschnerLobbSource.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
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
  integrator->SetRiemannStep(DemoRiemannStep);

  std::printf("Marschner-Lobb %d^3, %d x %d rays, CPU integrator, tolerance %g\n\n", volume,
    size, size, DemoTolerance);
  std::printf("| transfer function | method | time (s) | time / Riemann | evaluations per ray (rays "
              "that meet the volume) | rays > eps (R, G, B, A) %% | max error |\n");
  std::printf("|---|---|---|---|---|---|---|\n");

  const int panels = 5;
  std::vector<unsigned char> montage(static_cast<size_t>(3) * panels * size * 2 * size, 0);
  const char* presets[2] = { "MarschnerLobbSmooth", "MarschnerLobbSpike" };
  for (int row = 0; row < 2; ++row)
  {
    vtkAdaptiveVolumePresets::Apply(presets[row], property);
    integrator->SetIntegrationMethodToReference();
    const Run reference = Render(integrator, "Reference");
    integrator->SetIntegrationMethodToRiemann();
    const Run riemann = Render(integrator, "Riemann h=0.5");
    integrator->SetIntegrationMethodToCoupled();
    integrator->SetErrorControlToBudget();
    const Run coupled = Render(integrator, "Coupled eps=0.005");

    std::vector<std::vector<unsigned char>> tiles(panels);
    const Run* runs[3] = { &reference, &riemann, &coupled };
    for (int k = 0; k < 3; ++k)
    {
      ToRGB(runs[k]->Image, size, size, tiles[k]);
      std::string name = runs[k]->Label.substr(0, runs[k]->Label.find(' '));
      std::transform(name.begin(), name.end(), name.begin(), ::tolower);
      WritePNG(out + "/" + presets[row] + "-" + name + ".png", tiles[k], size, size);
      vtkNew<vtkAdaptiveVolumeImageComparison> comparison;
      comparison->Compare(runs[k]->Image, reference.Image, DemoTolerance);
      double maxError = 0.0;
      for (int c = 0; c < 4; ++c)
      {
        maxError = std::max(maxError, comparison->GetMaxError(c));
      }
      std::printf("| %s | %s | %.2f | %.2f | %.1f | %.2f, %.2f, %.2f, %.2f | %.2e |\n",
        presets[row], runs[k]->Label.c_str(), runs[k]->Seconds,
        runs[k]->Seconds / riemann.Seconds, comparison->GetMeanEvaluations(),
        100.0 * comparison->GetFractionAbove(0), 100.0 * comparison->GetFractionAbove(1),
        100.0 * comparison->GetFractionAbove(2), 100.0 * comparison->GetFractionAbove(3),
        maxError);
    }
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
  std::printf("\nColumns of %s/demo.png: reference, Riemann h=0.5, coupled eps=0.005, then the "
              "largest channel error of Riemann and of coupled (grey up to eps, red above).\n",
    out.c_str());
  return 0;
}
