// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMarschnerLobbSource
 * @brief   the Marschner-Lobb test signal sampled on a regular grid
 *
 * rho(x, y, z) = (1 - sin(pi z / 2) + alpha (1 + cos(2 pi fM cos(pi r / 2)))) / (2 (1 + alpha)),
 * r = sqrt(x^2 + y^2), over [-1, 1]^3, with values in [0, 1] (Marschner and Lobb, 1994). Most
 * of its energy lies near the Nyquist rate of a 40^3 grid, so it shows what a reconstruction
 * and an integrator lose. The grid has Size points per axis, spacing 1 and origin 0; integer
 * output types map [0, 1] onto [0, the type's maximum].
 */
#ifndef vtkMarschnerLobbSource_h
#define vtkMarschnerLobbSource_h

#include "AdaptiveVolumeDataModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class ADAPTIVEVOLUMEDATA_EXPORT vtkMarschnerLobbSource : public vtkImageAlgorithm
{
public:
  static vtkMarschnerLobbSource* New();
  vtkTypeMacro(vtkMarschnerLobbSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Points per axis (default 64).
   */
  vtkSetClampMacro(Size, int, 2, 4096);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /**
   * The signal's frequency fM (default 6) and modulation alpha (default 0.25).
   */
  vtkSetMacro(Frequency, double);
  vtkGetMacro(Frequency, double);
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /**
   * Scalar type of the output: VTK_FLOAT (default), VTK_DOUBLE, VTK_UNSIGNED_CHAR or VTK_SHORT.
   */
  vtkSetMacro(OutputScalarType, int);
  vtkGetMacro(OutputScalarType, int);
  ///@}

protected:
  vtkMarschnerLobbSource();
  ~vtkMarschnerLobbSource() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Size = 64;
  double Frequency = 6.0;
  double Alpha = 0.25;
  int OutputScalarType;

private:
  vtkMarschnerLobbSource(const vtkMarschnerLobbSource&) = delete;
  void operator=(const vtkMarschnerLobbSource&) = delete;
};

#endif
