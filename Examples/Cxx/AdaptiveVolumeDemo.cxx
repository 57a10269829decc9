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
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"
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

// The montage's layout, in pixels: a title band above the panels, a band left of each row for
// its name, a band below for the error scale; labels at this font size.
constexpr int TitleBand = 48;
constexpr int RowBand = 30;
constexpr int ScaleBand = 56;
constexpr int FontSize = 15;
constexpr int TextDpi = 72; // font sizes are in points: one pixel each at 72 dpi
// The error maps: grey up to the tolerance (this level of grey at it), red above.
constexpr int ErrorGreyAtTolerance = 200;
constexpr unsigned char ErrorRed[3] = { 255, 40, 30 };
// The share of the error scale's bar that stands for everything above the tolerance.
constexpr double ScaleShareAbove = 1.0 / 6.0;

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

// printf into a string, for the labels.
template<typename... Values>
std::string Format(const char* format, Values... values)
{
  char text[128];
  std::snprintf(text, sizeof(text), format, values...);
  return text;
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

// An error in units of the tolerance as the error maps show it.
void ErrorColour(double v, unsigned char* rgb)
{
  const unsigned char grey =
    static_cast<unsigned char>(std::lround(ErrorGreyAtTolerance * std::min(v, 1.0)));
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = v > 1.0 ? ErrorRed[c] : grey;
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
    ErrorColour(e / DemoTolerance, &rgb[3 * i]);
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

// The montage: RGB in VTK's image order (row 0 at the bottom), placed from the top-left.
struct Canvas
{
  int Width;
  int Height;
  std::vector<unsigned char> RGB;

  Canvas(int width, int height)
    : Width(width)
    , Height(height)
    , RGB(static_cast<size_t>(3) * width * height, 0)
  {}

  unsigned char* At(int x, int yFromTop)
  {
    return &RGB[3 * (static_cast<size_t>(Height - 1 - yFromTop) * Width + x)];
  }

  // A tile in VTK's image order with its top-left corner at (x, yFromTop).
  void Paste(const std::vector<unsigned char>& tile, int width, int height, int x, int yFromTop)
  {
    for (int j = 0; j < height; ++j)
    {
      std::copy_n(
        &tile[static_cast<size_t>(3) * (height - 1 - j) * width], 3 * width, At(x, yFromTop + j));
    }
  }

  // White text centred on (x, yFromTop), turned by the angle (degrees, counter-clockwise).
  void Text(const std::string& text, int x, int yFromTop, double angle = 0.0)
  {
    vtkNew<vtkTextProperty> style;
    style->SetFontSize(FontSize);
    style->SetColor(1.0, 1.0, 1.0);
    style->SetOrientation(angle);
    vtkNew<vtkImageData> image;
    int size[2];
    if (!vtkTextRenderer::GetInstance() ||
      !vtkTextRenderer::GetInstance()->RenderString(style, text, image, size, TextDpi))
    {
      return; // labels are a courtesy: the picture is written without them
    }
    int extent[6];
    image->GetExtent(extent);
    const int x0 = x - size[0] / 2;
    const int y0 = yFromTop + size[1] / 2; // the text's bottom row, from the top
    for (int j = 0; j < size[1]; ++j)
    {
      for (int i = 0; i < size[0]; ++i)
      {
        const int px = x0 + i;
        const int py = y0 - j;
        if (px < 0 || px >= Width || py < 0 || py >= Height)
        {
          continue;
        }
        const auto* texel =
          static_cast<unsigned char*>(image->GetScalarPointer(extent[0] + i, extent[2] + j, 0));
        unsigned char* pixel = At(px, py);
        for (int c = 0; c < 3; ++c)
        {
          pixel[c] =
            static_cast<unsigned char>((texel[c] * texel[3] + pixel[c] * (255 - texel[3])) / 255);
        }
      }
    }
  }
};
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
  Canvas montage(RowBand + panels * size, TitleBand + 2 * size + ScaleBand);
  const std::string eps = "eps = " + Format("%g", DemoTolerance);
  const std::string columns[panels] = { "CPU reference",
    "GPU Riemann h = " + Format("%g", DemoRiemannStep), "GPU coupled " + eps, "error of Riemann",
    "error of coupled" };
  for (int k = 0; k < panels; ++k)
  {
    montage.Text(columns[k], RowBand + k * size + size / 2, TitleBand - FontSize);
  }
  montage.Text(Format("Marschner-Lobb %d^3, %d x %d rays; errors: the largest channel's, against "
                      "the reference",
                 volume, size, size),
    montage.Width / 2, FontSize);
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
    const int top = TitleBand + row * size;
    for (int k = 0; k < panels; ++k)
    {
      montage.Paste(tiles[k], size, size, RowBand + k * size, top);
    }
    montage.Text(presets[row], RowBand / 2, top + size / 2, 90.0);
  }
  // The error scale under the two error maps, centred: 0 to the tolerance in grey, then red.
  const int scaleWidth = 3 * size / 2;
  const int scaleLeft = RowBand + 3 * size + (2 * size - scaleWidth) / 2;
  const int barHeight = ScaleBand / 4;
  const int scaleTop = TitleBand + 2 * size + barHeight / 2;
  const int toleranceAt = static_cast<int>((1.0 - ScaleShareAbove) * (scaleWidth - 1));
  for (int i = 0; i < scaleWidth; ++i)
  {
    const double v = static_cast<double>(i) / toleranceAt;
    for (int j = 0; j < barHeight; ++j)
    {
      ErrorColour(v, montage.At(scaleLeft + i, scaleTop + j));
    }
  }
  const int labelRow = scaleTop + barHeight + FontSize;
  montage.Text("0", scaleLeft, labelRow);
  montage.Text(eps, scaleLeft + toleranceAt, labelRow);
  montage.Text("> eps", scaleLeft + scaleWidth + 2 * FontSize, scaleTop + barHeight / 2);
  montage.Text("error scale", scaleLeft - 3 * FontSize, scaleTop + barHeight / 2);
  WritePNG(out + "/demo.png", montage.RGB, montage.Width, montage.Height);
  std::printf("\nColumns of %s/demo.png: the CPU reference, the GPU mapper's Riemann h=0.5 and "
              "coupled eps=0.005, then the largest channel error of those two (grey up to eps, "
              "red above).\nTimes: the CPU integrator's Update(), the median of %d window "
              "renders for the GPU mapper; compare within a path.\n",
    out.c_str(), TimedFrames);
  return 0;
}
