// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAdaptiveVolumeMapper
 * @brief   GPU ray caster that integrates each ray to a tolerance by adaptive Simpson rules
 *
 * A drop-in replacement for vtkGPUVolumeRayCastMapper (it is a
 * vtkOpenGLGPUVolumeRayCastMapper): VTK's ray-cast shader with its per-sample compositing
 * replaced by one of the integrators of vtkAdaptiveVolumeIntegrator, in GLSL
 * (Rendering/Shaders), with the same methods, parameters, defaults and algorithm:
 *
 * - RIEMANN: fixed step RiemannStep, midpoint samples (default) or, with
 *   SetRiemannPlacementToStock(), the stock mapper's placement: then it gives the stock image.
 * - COUPLED / DECOUPLED (default COUPLED): adaptive Simpson with the BUDGET (default) or
 *   PAPER error control, from the true entry point of each ray, stopping when what is left
 *   cannot change the pixel by Tolerance.
 *
 * Lengths are in voxel units (multiples of the smallest spacing). Tolerance, the steps and
 * MaxStepsPerRay are uniforms: setting them re-renders without recompiling the shader, so
 * their setters do not call Modified() (which makes the superclass rebuild its shader). The
 * method, error control, placement, ExactInterpolation and EvaluationOutput select which GLSL
 * is compiled: only the chosen method's code is in the shader.
 *
 * With ExactInterpolation on (the default) samples are interpolated in the shader from the
 * eight texels in float: the texture unit's filtering is coarser than the tolerances asked for
 * (on llvmpipe its weights are 8-bit: see TestAdaptiveVolumeMapperAgreement for the measured
 * difference). Off, the texture unit filters, as in the stock mapper: with
 * SetRiemannPlacementToStock() the RIEMANN method then gives the stock mapper's image.
 * Nearest interpolation fetches one texel either way.
 *
 * What this integrator does not model falls back to the stock ray caster with one warning:
 * blend modes other than composite, more than one component, shading, gradient opacity and 2D
 * transfer functions, cropping, masks, oriented images, and transfer functions of more than
 * GetMaxPieces() pieces (linear pieces between the nodes of either function: at least 1,024
 * nodes each). The shader evaluates the transfer functions from their nodes, exactly as the CPU
 * path does, not from VTK's tables. Clipping planes are honoured: each ray integrates the
 * segment VTK's ray set-up leaves between them (and between the volume's box, the near plane
 * and opaque geometry).
 *
 * A volume with one point along an axis is drawn, as on the CPU path, as a slab one spacing
 * thick (VTK's ray caster would draw no box for it). Signed 8- and 16-bit scalars that reach
 * their type's least value are uploaded through a copy shifted to the unsigned type (GL's
 * signed texels hold -128 as -127), one byte or two per voxel more. The box VTK draws is moved
 * in the vertex shader so that every ray the CPU path integrates gets a fragment: out by a
 * thousandth of its size (the rasteriser drops pixels at its outline), and for a camera
 * inside the volume VTK's cap at the near plane grows over the whole image, each ray then
 * starting at the near plane as on the CPU path. Each fragment's ray is the CPU path's ray
 * through its pixel, made from uniforms computed in double, not VTK's float ray set-up.
 *
 * With EvaluationOutput on, each pixel holds (evaluations, steps, truncated, 0) of its ray
 * instead of colour, truncated being -1 where the ray stopped before its end without reaching
 * the tolerance (MaxStepsPerRay, or a driver's own loop limit: llvmpipe ends all of a
 * shader's loops after 65535 iterations together) and 0 elsewhere. Render on a black
 * background and read it back as float (see vtkAdaptiveVolumeFloatCapture).
 *
 * @sa vtkAdaptiveVolumeIntegrator vtkAdaptiveVolumeFloatCapture
 */
#ifndef vtkAdaptiveVolumeMapper_h
#define vtkAdaptiveVolumeMapper_h

#include "AdaptiveVolumeRenderingModule.h" // For export macro
#include "vtkAdaptiveVolumeIntegrator.h"   // For the constants
#include "vtkOpenGLGPUVolumeRayCastMapper.h"

#include <string> // For FallbackReason

class vtkDataArray;
namespace avr
{
struct ShaderSceneTraits;
}

class ADAPTIVEVOLUMERENDERING_EXPORT vtkAdaptiveVolumeMapper
  : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkAdaptiveVolumeMapper* New();
  vtkTypeMacro(vtkAdaptiveVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// vtkAdaptiveVolumeIntegrator's constants (REFERENCE is CPU only).
  enum IntegrationMethods
  {
    RIEMANN = vtkAdaptiveVolumeIntegrator::RIEMANN,
    COUPLED = vtkAdaptiveVolumeIntegrator::COUPLED,
    DECOUPLED = vtkAdaptiveVolumeIntegrator::DECOUPLED
  };
  enum ErrorControls
  {
    BUDGET = vtkAdaptiveVolumeIntegrator::BUDGET,
    PAPER = vtkAdaptiveVolumeIntegrator::PAPER
  };
  enum RiemannPlacements
  {
    MIDPOINT = vtkAdaptiveVolumeIntegrator::MIDPOINT,
    STOCK = vtkAdaptiveVolumeIntegrator::STOCK
  };

  ///@{
  /**
   * Integration method (default COUPLED). Changing it recompiles the shader.
   */
  vtkSetClampMacro(IntegrationMethod, int, RIEMANN, DECOUPLED);
  vtkGetMacro(IntegrationMethod, int);
  void SetIntegrationMethodToRiemann() { this->SetIntegrationMethod(RIEMANN); }
  void SetIntegrationMethodToCoupled() { this->SetIntegrationMethod(COUPLED); }
  void SetIntegrationMethodToDecoupled() { this->SetIntegrationMethod(DECOUPLED); }
  const char* GetIntegrationMethodAsString();
  ///@}

  ///@{
  /**
   * Error control of the adaptive methods (default BUDGET). Recompiles the shader.
   */
  vtkSetClampMacro(ErrorControl, int, BUDGET, PAPER);
  vtkGetMacro(ErrorControl, int);
  void SetErrorControlToBudget() { this->SetErrorControl(BUDGET); }
  void SetErrorControlToPaper() { this->SetErrorControl(PAPER); }
  const char* GetErrorControlAsString();
  ///@}

  ///@{
  /**
   * Where the Riemann sum samples (default MIDPOINT). Recompiles the shader.
   */
  vtkSetClampMacro(RiemannPlacement, int, MIDPOINT, STOCK);
  vtkGetMacro(RiemannPlacement, int);
  void SetRiemannPlacementToMidpoint() { this->SetRiemannPlacement(MIDPOINT); }
  void SetRiemannPlacementToStock() { this->SetRiemannPlacement(STOCK); }
  ///@}

  ///@{
  /**
   * The integration parameters, as vtkAdaptiveVolumeIntegrator's (lengths in voxel units).
   * Uniforms: no shader rebuild, no Modified(). Checked when rendering: invalid values give
   * an error and an empty image.
   */
  void SetTolerance(double v) { this->Tolerance = v; }
  vtkGetMacro(Tolerance, double);
  void SetInitialStep(double v) { this->InitialStep = v; }
  vtkGetMacro(InitialStep, double);
  void SetMinStep(double v) { this->MinStep = v; }
  vtkGetMacro(MinStep, double);
  void SetMaxStep(double v) { this->MaxStep = v; }
  vtkGetMacro(MaxStep, double);
  void SetRiemannStep(double v) { this->RiemannStep = v; }
  vtkGetMacro(RiemannStep, double);
  void SetMaxStepsPerRay(int v) { this->MaxStepsPerRay = v; }
  vtkGetMacro(MaxStepsPerRay, int);
  ///@}

  ///@{
  /**
   * The world bounds (xmin, xmax, ymin, ymax, zmin, zmax) of the whole dataset when the input
   * is one brick of it, as on each rank of a distributed render whose bricks are composited in
   * depth order: the BUDGET control then spreads its error budget over each ray's length
   * through the whole box, so that the bricks' errors add up to at most Tolerance. Empty (a
   * min above its max, the default): the input is the whole.
   */
  vtkSetVector6Macro(WholeBounds, double);
  vtkGetVector6Macro(WholeBounds, double);
  ///@}

  ///@{
  /**
   * Interpolate samples in the shader, in float, from the eight texels (default on), or
   * with the texture unit's filtering. Recompiles the shader.
   */
  vtkSetMacro(ExactInterpolation, bool);
  vtkGetMacro(ExactInterpolation, bool);
  vtkBooleanMacro(ExactInterpolation, bool);
  ///@}

  ///@{
  /**
   * Output (evaluations, steps, truncated, 0) per pixel instead of colour (default off).
   * Recompiles the shader.
   */
  vtkSetMacro(EvaluationOutput, bool);
  vtkGetMacro(EvaluationOutput, bool);
  vtkBooleanMacro(EvaluationOutput, bool);
  ///@}

  /// The most transfer-function pieces the shader takes (its search is written out).
  static int GetMaxPieces();

  /// The smallest tolerance the shader keeps in float: a smaller Tolerance is raised to it,
  /// with a warning.
  static double GetMinTolerance();

  /**
   * Why the last render used the stock ray caster; empty when it used this integrator.
   */
  const char* GetFallbackReason() { return this->FallbackReason.c_str(); }

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkAdaptiveVolumeMapper();
  ~vtkAdaptiveVolumeMapper() override;

  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;

  // The settings: the constructor gives them the core's defaults.
  int IntegrationMethod = 0;
  int ErrorControl = 0;
  int RiemannPlacement = 0;
  double Tolerance = 0;
  double InitialStep = 0;
  double MinStep = 0;
  double MaxStep = 0;
  double RiemannStep = 0;
  int MaxStepsPerRay = 0;
  double WholeBounds[6] = { 1, -1, 1, -1, 1, -1 };
  bool ExactInterpolation = true;
  bool EvaluationOutput = false;
  std::string FallbackReason;

private:
  vtkAdaptiveVolumeMapper(const vtkAdaptiveVolumeMapper&) = delete;
  void operator=(const vtkAdaptiveVolumeMapper&) = delete;

  // The array of \p image this mapper draws, as the superclass selects it (ScalarMode,
  // ArrayName or ArrayId), and (if \p cells is given) whether it is cell data.
  vtkDataArray* SelectedScalars(vtkImageData* image, bool* cells = nullptr);
  // What of the scene decides whether this integrator draws it (avr::ShaderFallbackReason).
  avr::ShaderSceneTraits SceneTraits(vtkVolume* vol);
  // GPURender for the input the superclass holds (a single slice made a slab).
  void RenderInput(vtkRenderer* ren, vtkVolume* vol);
  // A single-slice image as two points one spacing apart (cached), or nullptr for others.
  vtkImageData* SlabOf(vtkImageData* image);
  // \p image with its 8- or 16-bit signed scalars shifted to the unsigned type of their width
  // (cached), which GL's texels hold whole (avr::ShaderTexelsShifted).
  vtkImageData* ShiftedOf(vtkImageData* image);
  // The superclass's own rendering, warning once per reason.
  void RenderStock(vtkRenderer* ren, vtkVolume* vol, const std::string& reason);
  // The GLSL for the current settings, into the volume's shader property.
  void InstallShader(vtkVolume* vol);
  void RemoveShader(vtkVolume* vol);
  // The min-max block texture and breakpoints, refreshed when the input or property changed.
  bool UpdateSceneTextures(vtkRenderer* ren, vtkVolume* vol);
  // This frame's uniforms, as custom uniforms of the volume's shader property (VTK uploads
  // them on every frame, the one that builds the program included).
  void SetUniforms(vtkVolume* vol);

  struct vtkInternals;
  vtkInternals* Internals;
};

#endif
