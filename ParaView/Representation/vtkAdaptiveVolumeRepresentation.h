// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAdaptiveVolumeRepresentation
 * @brief   ParaView's image volume representation drawn with vtkAdaptiveVolumeMapper
 *
 * vtkImageVolumeRepresentation with its mapper replaced by vtkAdaptiveVolumeMapper: the
 * transfer functions, scalar opacity unit distance and interpolation are ParaView's own volume
 * properties (shared with the "Volume" representation); the integration settings are forwarded
 * to the mapper, which takes them as uniforms (no shader rebuild) or, for the method, error
 * control and placement, recompiles.
 *
 * Distributed rendering: each rank draws its own brick, and ParaView composites the bricks in
 * depth order. The mapper is given the bounds of the whole dataset (from the pipeline's whole
 * extent), so that the budget control spreads the tolerance over each ray's whole length and
 * the bricks' errors add up to at most Tolerance. The bricks of ParaView's ghost-free pieces
 * share their boundary points, so trilinear interpolation needs nothing across a seam.
 *
 * A view with FXAA on (ParaView's default on Debian) filters the image along every edge after
 * integration, by more than the tolerance: the representation warns once.
 *
 * @sa vtkAdaptiveVolumeMapper vtkImageVolumeRepresentation
 */
#ifndef vtkAdaptiveVolumeRepresentation_h
#define vtkAdaptiveVolumeRepresentation_h

#include "AdaptiveVolumeRepresentationModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"

class ADAPTIVEVOLUMEREPRESENTATION_EXPORT vtkAdaptiveVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkAdaptiveVolumeRepresentation* New();
  vtkTypeMacro(vtkAdaptiveVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Forwarded to vtkAdaptiveVolumeMapper (see its documentation; lengths in voxel units).
   */
  void SetIntegrationMethod(int method);
  int GetIntegrationMethod();
  void SetErrorControl(int control);
  int GetErrorControl();
  void SetRiemannPlacement(int placement);
  int GetRiemannPlacement();
  void SetTolerance(double tolerance);
  double GetTolerance();
  void SetInitialStep(double step);
  double GetInitialStep();
  void SetMinStep(double step);
  double GetMinStep();
  void SetMaxStep(double step);
  double GetMaxStep();
  void SetRiemannStep(double step);
  double GetRiemannStep();
  void SetMaxStepsPerRay(int steps);
  int GetMaxStepsPerRay();
  ///@}

  enum StepTunings
  {
    CUSTOM_STEPS = 0, // InitialStep, MinStep and MaxStep as set (the default)
    PAPER_CPU_STEPS,  // the paper's CPU tuning of (h0, h_min, h_max)
    PAPER_GPU_STEPS   // and its GPU one
  };
  ///@{
  /**
   * Which steps the mapper gets: those set above (CUSTOM_STEPS, the default) or one of the
   * paper's two tunings, which replace them while chosen.
   */
  void SetStepTuning(int tuning);
  vtkGetMacro(StepTuning, int);
  ///@}

  /**
   * The mapper's class name ("vtkAdaptiveVolumeMapper"), and why its last render fell back to
   * the stock ray caster (empty when it did not): for tests and the panel's information.
   */
  const char* GetMapperClassName();
  const char* GetFallbackReason();

  /**
   * The handle of the shader program the mapper last drew with (0 before): the same after a
   * uniform's change, for tests that no setting but the compiled ones rebuilds it.
   */
  vtkGetMacro(ShaderProgramHandle, int);

protected:
  vtkAdaptiveVolumeRepresentation();
  ~vtkAdaptiveVolumeRepresentation() override;

  void UpdateMapperParameters() override;

  int ShaderProgramHandle = 0;
  int StepTuning = CUSTOM_STEPS;
  bool WarnedFXAA = false;             // the view's anti-aliasing, said once
  double CustomSteps[3] = { 0, 0, 0 }; // InitialStep, MinStep, MaxStep as set

  // The steps of the tuning chosen, to the mapper.
  void ApplySteps();

private:
  vtkAdaptiveVolumeRepresentation(const vtkAdaptiveVolumeRepresentation&) = delete;
  void operator=(const vtkAdaptiveVolumeRepresentation&) = delete;
};

#endif
