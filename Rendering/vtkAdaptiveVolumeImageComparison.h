// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAdaptiveVolumeImageComparison
 * @brief   per-channel error of an RGBA image against a reference image
 *
 * Compares two images of the same size holding premultiplied RGBA as their point scalars (as
 * vtkAdaptiveVolumeIntegrator writes them, or a float readback of a render) over the covered
 * pixels: those whose ray met the volume, taken from the reference's "Evaluations" array when
 * it has one, else the pixels where either image has non-zero alpha. Reports, per channel
 * R, G, B, A, the fraction of covered pixels whose error exceeds the tolerance (the paper's
 * measure), the largest and the mean error, and the fraction of pixels within tolerance in
 * every channel at once, and the image's mean evaluations per covered ray.
 */
#ifndef vtkAdaptiveVolumeImageComparison_h
#define vtkAdaptiveVolumeImageComparison_h

#include "AdaptiveVolumeRenderingModule.h" // for export macro
#include "vtkObject.h"

class vtkImageData;

class ADAPTIVEVOLUMERENDERING_EXPORT vtkAdaptiveVolumeImageComparison : public vtkObject
{
public:
  static vtkAdaptiveVolumeImageComparison* New();
  vtkTypeMacro(vtkAdaptiveVolumeImageComparison, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Compares \p image with \p reference at \p tolerance. Returns false, with an error, if the
   * images are missing, differ in size, or hold no four-component scalars.
   */
  bool Compare(vtkImageData* image, vtkImageData* reference, double tolerance);

  ///@{
  /**
   * Results of the last Compare(); channel 0..3 is R, G, B, A.
   */
  vtkGetMacro(CoveredPixels, vtkIdType);
  double GetFractionAbove(int channel) const { return this->FractionAbove[channel & 3]; }
  double GetMaxError(int channel) const { return this->MaxError[channel & 3]; }
  double GetMeanError(int channel) const { return this->MeanError[channel & 3]; }
  vtkGetMacro(FractionWithin, double);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Mean of the image's "Evaluations" array over the covered pixels (0 without one): the cost
   * per ray that the error above was bought with.
   */
  vtkGetMacro(MeanEvaluations, double);
  ///@}

protected:
  vtkAdaptiveVolumeImageComparison() = default;
  ~vtkAdaptiveVolumeImageComparison() override = default;

  vtkIdType CoveredPixels = 0;
  double FractionAbove[4] = { 0.0, 0.0, 0.0, 0.0 };
  double MaxError[4] = { 0.0, 0.0, 0.0, 0.0 };
  double MeanError[4] = { 0.0, 0.0, 0.0, 0.0 };
  double FractionWithin = 0.0;
  double Tolerance = 0.0;
  double MeanEvaluations = 0.0;

private:
  vtkAdaptiveVolumeImageComparison(const vtkAdaptiveVolumeImageComparison&) = delete;
  void operator=(const vtkAdaptiveVolumeImageComparison&) = delete;
};

#endif
