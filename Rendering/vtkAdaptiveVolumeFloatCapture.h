// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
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
 * With a mapper set (SetMapper()), each capture also renders that vtkAdaptiveVolumeMapper's
 * evaluation counts (EvaluationOutput) and adds them as the "Evaluations" array, as the CPU
 * integrator's output has it, and counts the rays it truncated (GetTruncatedRays()).
 *
 * Each capture renders one ordinary frame before the float one: in VTK 9.1 a GPU mapper's
 * first frame through a framebuffer pass draws nothing, and its later ones then stay empty.
 */
#ifndef vtkAdaptiveVolumeFloatCapture_h
#define vtkAdaptiveVolumeFloatCapture_h

#include "AdaptiveVolumeRenderingModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For RenderFloat

class vtkFloatArray;
class vtkAdaptiveVolumeMapper;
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

  ///@{
  /**
   * The mapper whose evaluation counts each capture adds (default none).
   */
  void SetMapper(vtkAdaptiveVolumeMapper* mapper);
  vtkGetObjectMacro(Mapper, vtkAdaptiveVolumeMapper);
  ///@}

  /// Rays the mapper truncated in the last capture (0 without a mapper).
  vtkGetMacro(TruncatedRays, vtkIdType);

  /**
   * Renders the window and returns the renderer's float colour, or nullptr (with an error)
   * if it cannot. The image belongs to this object and is overwritten by the next capture.
   */
  vtkImageData* Capture();

protected:
  vtkAdaptiveVolumeFloatCapture();
  ~vtkAdaptiveVolumeFloatCapture() override;

  vtkRenderer* Renderer = nullptr;
  vtkAdaptiveVolumeMapper* Mapper = nullptr;
  vtkIdType TruncatedRays = 0;
  vtkFramebufferPass* Pass;
  vtkImageData* Image;

private:
  // One float frame of the renderer, or nullptr.
  vtkSmartPointer<vtkFloatArray> RenderFloat(int& width, int& height);

  vtkAdaptiveVolumeFloatCapture(const vtkAdaptiveVolumeFloatCapture&) = delete;
  void operator=(const vtkAdaptiveVolumeFloatCapture&) = delete;
};

#endif
