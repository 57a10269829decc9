// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAdaptiveVolumeImageComparison.h"

#include "avrImage.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkAdaptiveVolumeImageComparison);

//------------------------------------------------------------------------------
bool vtkAdaptiveVolumeImageComparison::Compare(
  vtkImageData* image, vtkImageData* reference, double tolerance)
{
  this->CoveredPixels = 0;
  std::fill(this->FractionAbove, this->FractionAbove + 4, 0.0);
  std::fill(this->MaxError, this->MaxError + 4, 0.0);
  std::fill(this->MeanError, this->MeanError + 4, 0.0);
  this->FractionWithin = 0.0;
  this->MeanEvaluations = 0.0;
  this->Tolerance = tolerance;
  if (!image || !reference)
  {
    vtkErrorMacro(<< "Compare needs an image and a reference.");
    return false;
  }
  int a[3], b[3];
  image->GetDimensions(a);
  reference->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2])
  {
    vtkErrorMacro(<< "The images differ in size: " << a[0] << " x " << a[1] << " x " << a[2]
                  << " against " << b[0] << " x " << b[1] << " x " << b[2] << ".");
    return false;
  }
  vtkDataArray* x = image->GetPointData()->GetScalars();
  vtkDataArray* y = reference->GetPointData()->GetScalars();
  if (!x || !y || x->GetNumberOfComponents() != 4 || y->GetNumberOfComponents() != 4)
  {
    vtkErrorMacro(<< "Both images need four-component (RGBA) point scalars.");
    return false;
  }
  vtkDataArray* covered = reference->GetPointData()->GetArray("Evaluations");
  vtkDataArray* cost = image->GetPointData()->GetArray("Evaluations");
  const avr::ImageError e = avr::CompareImages(
    x->GetNumberOfTuples(), tolerance,
    [x, y](std::int64_t i, double p[4], double q[4]) {
      x->GetTuple(i, p);
      y->GetTuple(i, q);
    },
    [covered](std::int64_t i, const double p[4], const double q[4]) {
      return covered ? covered->GetTuple1(i) > 0.0 : avr::EitherHasAlpha(p, q);
    },
    [cost](std::int64_t i) { return cost ? cost->GetTuple1(i) : 0.0; });
  this->CoveredPixels = e.Covered;
  std::copy(e.FractionAbove, e.FractionAbove + 4, this->FractionAbove);
  std::copy(e.MaxError, e.MaxError + 4, this->MaxError);
  std::copy(e.MeanError, e.MeanError + 4, this->MeanError);
  this->FractionWithin = e.FractionWithin;
  this->MeanEvaluations = e.MeanEvaluations;
  return true;
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeImageComparison::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "CoveredPixels: " << this->CoveredPixels << "\n";
  os << indent << "FractionWithin: " << this->FractionWithin << "\n";
  os << indent << "MeanEvaluations: " << this->MeanEvaluations << "\n";
  const char* names = "RGBA";
  for (int c = 0; c < 4; ++c)
  {
    os << indent << names[c] << ": above " << this->FractionAbove[c] << ", max "
       << this->MaxError[c] << ", mean " << this->MeanError[c] << "\n";
  }
}
