// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMarschnerLobbSource.h"

#include "avrMarschnerLobb.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>

vtkStandardNewMacro(vtkMarschnerLobbSource);

//------------------------------------------------------------------------------
vtkMarschnerLobbSource::vtkMarschnerLobbSource()
  : OutputScalarType(VTK_FLOAT)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkMarschnerLobbSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, this->Size - 1, 0, this->Size - 1, 0, this->Size - 1 };
  double spacing[3] = { 1.0, 1.0, 1.0 };
  double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, this->OutputScalarType, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMarschnerLobbSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int type = this->OutputScalarType;
  if (type != VTK_FLOAT && type != VTK_DOUBLE && type != VTK_UNSIGNED_CHAR && type != VTK_SHORT)
  {
    vtkErrorMacro(<< "OutputScalarType must be VTK_FLOAT, VTK_DOUBLE, VTK_UNSIGNED_CHAR or "
                     "VTK_SHORT (got "
                  << type << ").");
    return 0;
  }
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const int n = this->Size;
  output->SetExtent(0, n - 1, 0, n - 1, 0, n - 1);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  output->AllocateScalars(type, 1);
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  scalars->SetName("MarschnerLobb");
  // Integer types store rho scaled to their range, rounded.
  const double scale = type == VTK_UNSIGNED_CHAR ? 255.0 : (type == VTK_SHORT ? 32767.0 : 1.0);
  const bool rounded = scale != 1.0;
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
  {
    const double z = -1.0 + 2.0 * k / (n - 1);
    for (int j = 0; j < n; ++j)
    {
      const double y = -1.0 + 2.0 * j / (n - 1);
      for (int i = 0; i < n; ++i, ++id)
      {
        const double x = -1.0 + 2.0 * i / (n - 1);
        const double rho = avr::MarschnerLobb(x, y, z, this->Frequency, this->Alpha);
        scalars->SetTuple1(id, rounded ? std::round(rho * scale) : rho * scale);
      }
    }
    this->UpdateProgress(static_cast<double>(k + 1) / n);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMarschnerLobbSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Frequency: " << this->Frequency << "\n";
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "OutputScalarType: " << vtkImageScalarTypeNameMacro(this->OutputScalarType)
     << "\n";
}
