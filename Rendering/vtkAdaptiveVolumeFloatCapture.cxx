// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAdaptiveVolumeFloatCapture.h"

#include "vtkAdaptiveVolumeMapper.h"
#include "vtkFloatArray.h"
#include "vtkFramebufferPass.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPixelBufferObject.h"
#include "vtkPointData.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include <algorithm>

vtkStandardNewMacro(vtkAdaptiveVolumeFloatCapture);
vtkCxxSetObjectMacro(vtkAdaptiveVolumeFloatCapture, Renderer, vtkRenderer);
vtkCxxSetObjectMacro(vtkAdaptiveVolumeFloatCapture, Mapper, vtkAdaptiveVolumeMapper);

//------------------------------------------------------------------------------
vtkAdaptiveVolumeFloatCapture::vtkAdaptiveVolumeFloatCapture()
  : Pass(vtkFramebufferPass::New())
  , Image(vtkImageData::New())
{
  vtkNew<vtkRenderStepsPass> steps;
  this->Pass->SetDelegatePass(steps);
  this->Pass->SetColorFormat(vtkTextureObject::Float32);
}

//------------------------------------------------------------------------------
vtkAdaptiveVolumeFloatCapture::~vtkAdaptiveVolumeFloatCapture()
{
  this->SetRenderer(nullptr);
  this->SetMapper(nullptr);
  this->Pass->Delete();
  this->Image->Delete();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkFloatArray> vtkAdaptiveVolumeFloatCapture::RenderFloat(int& width, int& height)
{
  vtkRenderer* ren = this->Renderer;
  vtkOpenGLRenderWindow* window =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!window)
  {
    vtkErrorMacro(<< "No renderer in an OpenGL render window: call SetRenderer().");
    return nullptr;
  }
  // An ordinary frame first: in VTK 9.1 a GPU mapper's first frame through a framebuffer
  // pass draws nothing, and after such a frame later ones through the pass stay empty.
  window->Render();
  vtkSmartPointer<vtkRenderPass> previous = ren->GetPass();
  ren->SetPass(this->Pass);
  window->Render();
  ren->SetPass(previous);

  window->MakeCurrent();
  vtkTextureObject* texture = this->Pass->GetColorTexture();
  if (!texture || texture->GetComponents() != 4)
  {
    vtkErrorMacro(<< "The framebuffer pass has no RGBA colour texture.");
    return nullptr;
  }
  width = static_cast<int>(texture->GetWidth());
  height = static_cast<int>(texture->GetHeight());
  vtkPixelBufferObject* pixels = texture->Download();
  const float* data = pixels ? static_cast<const float*>(pixels->MapPackedBuffer()) : nullptr;
  if (!data)
  {
    vtkErrorMacro(<< "Could not read the float colour texture back.");
    if (pixels)
    {
      pixels->Delete();
    }
    return nullptr;
  }
  auto rgba = vtkSmartPointer<vtkFloatArray>::New();
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  std::copy(data, data + 4 * static_cast<size_t>(width) * height, rgba->GetPointer(0));
  pixels->UnmapPackedBuffer();
  pixels->Delete();
  // The pass's framebuffer is made again for the next capture: none outlives the window.
  this->Pass->ReleaseGraphicsResources(window);
  return rgba;
}

//------------------------------------------------------------------------------
vtkImageData* vtkAdaptiveVolumeFloatCapture::Capture()
{
  this->TruncatedRays = 0;
  int width = 0, height = 0;
  vtkSmartPointer<vtkFloatArray> rgba = this->RenderFloat(width, height);
  if (!rgba)
  {
    return nullptr;
  }
  rgba->SetName("RGBA");
  this->Image->Initialize();
  this->Image->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  this->Image->GetPointData()->SetScalars(rgba);
  if (this->Mapper)
  {
    // Counts per pixel: (evaluations, steps, -1 if truncated, 0), added to a black background.
    const bool wasOn = this->Mapper->GetEvaluationOutput();
    this->Mapper->EvaluationOutputOn();
    int w = 0, h = 0;
    vtkSmartPointer<vtkFloatArray> counts = this->RenderFloat(w, h);
    this->Mapper->SetEvaluationOutput(wasOn);
    if (!counts || w != width || h != height)
    {
      return nullptr;
    }
    vtkNew<vtkIntArray> evaluations;
    evaluations->SetName("Evaluations");
    evaluations->SetNumberOfTuples(counts->GetNumberOfTuples());
    for (vtkIdType p = 0; p < counts->GetNumberOfTuples(); ++p)
    {
      evaluations->SetValue(p, static_cast<int>(counts->GetComponent(p, 0)));
      this->TruncatedRays += counts->GetComponent(p, 2) < 0.0 ? 1 : 0;
    }
    this->Image->GetPointData()->AddArray(evaluations);
  }
  return this->Image;
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeFloatCapture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Renderer: " << this->Renderer << "\n";
  os << indent << "Mapper: " << this->Mapper << "\n";
  os << indent << "TruncatedRays: " << this->TruncatedRays << "\n";
}
