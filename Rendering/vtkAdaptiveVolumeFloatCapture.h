/**
 * @class   vtkAdaptiveVolumeFloatCapture
 * @brief   renders a renderer into 32-bit float colour and returns it as image data
 *
 * An 8-bit window quantises at 1/510, coarser than a tolerance of 0.001, so error
 * measurements read the colour as float: Capture() renders the renderer's window through a
 * vtkFramebufferPass with a float RGBA target and returns a width x height vtkImageData with
 * the premultiplied "RGBA" float array (the layout of vtkAdaptiveVolumeIntegrator's output, so
 * that vtkAdaptiveVolumeImageComparison compares the two). The renderer's own pass is restored
 * afterwards.
 *
 * Each capture renders one ordinary frame before the float one: in VTK 9.1 a GPU mapper's
 * first frame through a framebuffer pass draws nothing, and its later ones then stay empty.
 */
#ifndef vtkAdaptiveVolumeFloatCapture_h
#define vtkAdaptiveVolumeFloatCapture_h

#include "AdaptiveVolumeRenderingModule.h" // For export macro
#include "vtkObject.h"

class vtkFramebufferPass;
class vtkImageData;
class vtkRenderer;

class ADAPTIVEVOLUMERENDERING_EXPORT vtkAdaptiveVolumeFloatCapture : public vtkObject
{
public:
  static vtkAdaptiveVolumeFloatCapture* New();
  vtkTypeMacro(vtkAdaptiveVolumeFloatCapture, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The renderer to capture (it must be in a render window).
   */
  void SetRenderer(vtkRenderer* renderer);
  vtkGetObjectMacro(Renderer, vtkRenderer);
  ///@}

  /**
   * Renders the window and returns the renderer's float colour, or nullptr (with an error)
   * if it cannot. The image belongs to this object and is overwritten by the next capture.
   */
  vtkImageData* Capture();

protected:
  vtkAdaptiveVolumeFloatCapture();
  ~vtkAdaptiveVolumeFloatCapture() override;

  vtkRenderer* Renderer = nullptr;
  vtkFramebufferPass* Pass;
  vtkImageData* Image;

private:
  vtkAdaptiveVolumeFloatCapture(const vtkAdaptiveVolumeFloatCapture&) = delete;
  void operator=(const vtkAdaptiveVolumeFloatCapture&) = delete;
};

#endif
