#include "vtkAdaptiveVolumeFloatCapture.h"

#include "vtkFloatArray.h"
#include "vtkFramebufferPass.h"
#include "vtkImageData.h"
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
  this->Pass->Delete();
  this->Image->Delete();
}

//------------------------------------------------------------------------------
vtkImageData* vtkAdaptiveVolumeFloatCapture::Capture()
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
  const int width = static_cast<int>(texture->GetWidth());
  const int height = static_cast<int>(texture->GetHeight());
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
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  std::copy(data, data + 4 * static_cast<size_t>(width) * height, rgba->GetPointer(0));
  pixels->UnmapPackedBuffer();
  pixels->Delete();
  // The pass's framebuffer is made again for the next capture: none outlives the window.
  this->Pass->ReleaseGraphicsResources(window);

  this->Image->Initialize();
  this->Image->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  this->Image->GetPointData()->SetScalars(rgba);
  return this->Image;
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeFloatCapture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Renderer: " << this->Renderer << "\n";
}
