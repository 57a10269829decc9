// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAdaptiveVolumeIntegrator
 * @brief   CPU reference renderer of the emission-absorption volume rendering integral
 *
 * vtkAdaptiveVolumeIntegrator evaluates, in double precision, the integral
 * I_rgb = int C(s) tau(s) T dt, T = exp(-int tau), I_a = 1 - T(exit), along rays through a
 * vtkImageData whose single-component point scalars s are reconstructed trilinearly (or by
 * nearest neighbour, as the volume property asks). The volume property supplies the opacity
 * alpha(s) and colour C(s) transfer functions and the unit distance u; the extinction is
 * tau(s) = -ln(1 - alpha(s)) / u, so that VTK's opacity correction 1 - (1 - alpha)^(h/u) is
 * exactly this model's Riemann sum.
 *
 * Four methods, one interface:
 * - RIEMANN: fixed step (RiemannStep), midpoint samples and a clipped last step, or VTK's
 *   GPU ray caster's placement (SetRiemannPlacementToStock()).
 * - COUPLED / DECOUPLED: the iterative adaptive Simpson scheme of Campagnolo, Celes and
 *   de Figueiredo (2015), the outer step restarting at, or independent of, the inner step.
 *   The BUDGET error control (default) keeps the per-ray error below Tolerance; the PAPER
 *   control is the scheme as published, kept to reproduce its tables.
 * - REFERENCE: splits rays at cell faces and transfer-function breakpoints and integrates the
 *   analytic pieces to ReferenceTolerance; use it to measure the others' error.
 *
 * Lengths (InitialStep, MinStep, MaxStep, RiemannStep) are in voxel units: multiples of the
 * smallest spacing. Non-finite scalars are transparent: any cell touching one adds nothing.
 *
 * Per image: SetInputData (or a connection), SetVolumeProperty, SetCamera, SetOutputSize,
 * Update(). The output is a w x h image with a float RGBA array "RGBA" (premultiplied, black
 * background) and an int array "Evaluations". Pixel centres are those of a vtkRenderer of the
 * same size: rays start on the camera's near plane and run through the whole volume behind it.
 * Per ray: IntegrateRay().
 */
#ifndef vtkAdaptiveVolumeIntegrator_h
#define vtkAdaptiveVolumeIntegrator_h

#include "AdaptiveVolumeRenderingModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class vtkCamera;
class vtkVolumeProperty;

class ADAPTIVEVOLUMERENDERING_EXPORT vtkAdaptiveVolumeIntegrator : public vtkImageAlgorithm
{
public:
  static vtkAdaptiveVolumeIntegrator* New();
  vtkTypeMacro(vtkAdaptiveVolumeIntegrator, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum IntegrationMethods
  {
    RIEMANN = 0,
    COUPLED = 1,
    DECOUPLED = 2,
    REFERENCE = 3
  };
  enum ErrorControls
  {
    BUDGET = 0,
    PAPER = 1
  };
  enum RiemannPlacements
  {
    MIDPOINT = 0,
    STOCK = 1
  };

  ///@{
  /**
   * The integration method (default COUPLED).
   */
  vtkSetClampMacro(IntegrationMethod, int, RIEMANN, REFERENCE);
  vtkGetMacro(IntegrationMethod, int);
  void SetIntegrationMethodToRiemann() { this->SetIntegrationMethod(RIEMANN); }
  void SetIntegrationMethodToCoupled() { this->SetIntegrationMethod(COUPLED); }
  void SetIntegrationMethodToDecoupled() { this->SetIntegrationMethod(DECOUPLED); }
  void SetIntegrationMethodToReference() { this->SetIntegrationMethod(REFERENCE); }
  const char* GetIntegrationMethodAsString();
  ///@}

  ///@{
  /**
   * Error control of the adaptive methods (default BUDGET).
   */
  vtkSetClampMacro(ErrorControl, int, BUDGET, PAPER);
  vtkGetMacro(ErrorControl, int);
  void SetErrorControlToBudget() { this->SetErrorControl(BUDGET); }
  void SetErrorControlToPaper() { this->SetErrorControl(PAPER); }
  const char* GetErrorControlAsString();
  ///@}

  ///@{
  /**
   * Where the Riemann sum samples (default MIDPOINT).
   */
  vtkSetClampMacro(RiemannPlacement, int, MIDPOINT, STOCK);
  vtkGetMacro(RiemannPlacement, int);
  void SetRiemannPlacementToMidpoint() { this->SetRiemannPlacement(MIDPOINT); }
  void SetRiemannPlacementToStock() { this->SetRiemannPlacement(STOCK); }
  ///@}

  ///@{
  /**
   * Tolerance epsilon per ray and channel (default 0.005). Also the early-termination level
   * of every method but REFERENCE.
   */
  vtkSetMacro(Tolerance, double);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Adaptive step sizes in voxel units: h0 (default 0.5), h_min (0.1), h_max (2.0). Checked
   * when the integrator runs: h_min <= h0 <= h_max.
   */
  vtkSetMacro(InitialStep, double);
  vtkGetMacro(InitialStep, double);
  vtkSetMacro(MinStep, double);
  vtkGetMacro(MinStep, double);
  vtkSetMacro(MaxStep, double);
  vtkGetMacro(MaxStep, double);
  ///@}

  ///@{
  /**
   * The Riemann step in voxel units (default 0.5).
   */
  vtkSetMacro(RiemannStep, double);
  vtkGetMacro(RiemannStep, double);
  ///@}

  ///@{
  /**
   * Error bound of the REFERENCE method per ray and channel (default 1e-7).
   */
  vtkSetMacro(ReferenceTolerance, double);
  vtkGetMacro(ReferenceTolerance, double);
  ///@}

  ///@{
  /**
   * Steps a ray may try before it is cut short (default 1000000): no input loops forever.
   */
  vtkSetMacro(MaxStepsPerRay, int);
  vtkGetMacro(MaxStepsPerRay, int);
  ///@}

  ///@{
  /**
   * The settings' names, in the order PrintSelf writes them (the core's one list of them):
   * the first GetNumberOfSharedSettings() are vtkAdaptiveVolumeMapper's too, the others this
   * class's only. nullptr for an index out of range.
   */
  static int GetNumberOfSettings();
  static int GetNumberOfSharedSettings();
  static const char* GetSettingName(int index);
  ///@}

  /// The paper's two step tunings for the PAPER control, for reproduction: InitialStep,
  /// MinStep and MaxStep in voxel units of its CPU setting (PAPER_CPU_STEPS) or its GPU one.
  enum PaperStepTunings
  {
    PAPER_CPU_STEPS = 0,
    PAPER_GPU_STEPS = 1
  };
  static void GetPaperSteps(int tuning, double steps[3]);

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
   * Transfer functions, unit distance and interpolation. Required.
   */
  void SetVolumeProperty(vtkVolumeProperty* property);
  vtkGetObjectMacro(VolumeProperty, vtkVolumeProperty);
  ///@}

  ///@{
  /**
   * The view of the image output. Required for Update(), not for IntegrateRay().
   */
  void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /**
   * Output image size in pixels (default 256 x 256).
   */
  vtkSetVector2Macro(OutputSize, int);
  vtkGetVector2Macro(OutputSize, int);
  ///@}

  /**
   * Integrates one ray origin + t * direction, t >= 0 (world coordinates) over its whole
   * intersection with the volume. Fills rgba (premultiplied) and returns the number of
   * integrand evaluations; a ray that misses gives zeros and returns 0. Returns -1 (rgba zero)
   * after reporting an error.
   */
  int IntegrateRay(const double origin[3], const double direction[3], double rgba[4]);

  ///@{
  /**
   * What the last Update() or IntegrateRay() did: the integrand evaluations in all, and how
   * many rays were cut short by MaxStepsPerRay.
   */
  vtkGetMacro(LastEvaluations, vtkTypeInt64);
  vtkGetMacro(LastTruncatedRays, vtkTypeInt64);
  ///@}

  /**
   * Includes the property's and the camera's modification times.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkAdaptiveVolumeIntegrator();
  ~vtkAdaptiveVolumeIntegrator() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  // The defaults are the numerical core's (avr::Settings), set by the constructor.
  // The settings: the constructor gives them the core's defaults.
  int IntegrationMethod = 0;
  int ErrorControl = 0;
  int RiemannPlacement = 0;
  double Tolerance = 0;
  double InitialStep = 0;
  double MinStep = 0;
  double MaxStep = 0;
  double RiemannStep = 0;
  double ReferenceTolerance = 0;
  int MaxStepsPerRay = 0;
  double WholeBounds[6] = { 1, -1, 1, -1, 1, -1 };
  int OutputSize[2] = { 256, 256 };
  vtkVolumeProperty* VolumeProperty = nullptr;
  vtkCamera* Camera = nullptr;
  vtkTypeInt64 LastEvaluations = 0;
  vtkTypeInt64 LastTruncatedRays = 0;

private:
  vtkAdaptiveVolumeIntegrator(const vtkAdaptiveVolumeIntegrator&) = delete;
  void operator=(const vtkAdaptiveVolumeIntegrator&) = delete;

  struct vtkInternals;
  vtkInternals* Internals;

  // Brings the cached field and transfer functions up to date with the input and property;
  // reports and returns false on bad input or settings.
  bool PrepareScene(vtkImageData* input);
};

#endif
