// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAdaptiveVolumeModel.h"

#include "vtkAdaptiveVolumeSettings.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSetGet.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace
{
// Reads the nodes of a piecewise function; true if any node bends (avr::NodeBends).
bool ReadNodes(vtkPiecewiseFunction* f, std::vector<avr::TransferFunction::Node>& nodes)
{
  bool bends = false;
  for (int i = 0; i < f->GetSize(); ++i)
  {
    double v[4];
    f->GetNodeValue(i, v);
    nodes.push_back({ v[0], glm::dvec3(v[1], v[1], v[1]) });
    bends = bends || avr::NodeBends(v[2], v[3]);
  }
  return bends;
}

bool ReadNodes(vtkColorTransferFunction* f, std::vector<avr::TransferFunction::Node>& nodes)
{
  bool bends = false;
  for (int i = 0; i < f->GetSize(); ++i)
  {
    double v[6];
    f->GetNodeValue(i, v);
    nodes.push_back({ v[0], glm::dvec3(v[1], v[2], v[3]) });
    bends = bends || avr::NodeBends(v[4], v[5]);
  }
  return bends;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkAdaptiveVolumeModel::UpdateField(vtkImageData* input, vtkDataArray* scalars, bool nearest,
  const double wholeBounds[6], vtkObject* reporter)
{
  std::array<double, 6> whole{};
  std::copy(wholeBounds, wholeBounds + 6, whole.begin());
  const bool hasWhole = avrvtk::IsBox(wholeBounds);
  // The whole dataset's box changes no sample: the field is kept, its users refresh.
  auto applyWhole = [&]() {
    if (hasWhole)
    {
      this->Field.SetWholeBounds(
        glm::dvec3(whole[0], whole[2], whole[4]), glm::dvec3(whole[1], whole[3], whole[5]));
    }
    else
    {
      this->Field.ClearWholeBounds();
    }
    this->FieldWholeBounds = whole;
  };
  if (this->FieldValid && this->FieldSource == input && this->FieldArray == scalars &&
    this->FieldTime == input->GetMTime() && this->FieldNearest == nearest)
  {
    if (whole != this->FieldWholeBounds)
    {
      applyWhole();
      ++this->FieldVersion;
    }
    return true;
  }
  this->FieldValid = false;
  int dims[3];
  input->GetDimensions(dims);
  avr::InputTraits traits;
  traits.Empty = input->GetNumberOfPoints() == 0 || dims[0] < 1 || dims[1] < 1 || dims[2] < 1;
  traits.HasScalars = scalars != nullptr;
  traits.Components = scalars ? scalars->GetNumberOfComponents() : 1;
  traits.ScalarsName = scalars && scalars->GetName() ? scalars->GetName() : "";
  vtkMatrix3x3* direction = input->GetDirectionMatrix();
  traits.Oriented = direction && !direction->IsIdentity();
  const std::string problem = avr::InputProblem(traits);
  if (!problem.empty())
  {
    vtkErrorWithObjectMacro(reporter, << problem);
    return false;
  }
  // The model reads the scalars where they are, holding the array; one in another layout
  // (which would have no pointer to its values) or type is read into doubles once.
  avr::ScalarArray values;
  values.Count = static_cast<size_t>(scalars->GetNumberOfTuples());
  bool known = false;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(known = avr::ScalarTypeOf(std::is_floating_point_v<VTK_TT>,
                       std::is_signed_v<VTK_TT>, sizeof(VTK_TT), &values.Type));
  }
  if (known && scalars->HasStandardMemoryLayout())
  {
    values.Data = scalars->GetVoidPointer(0);
    values.Owner = std::shared_ptr<const void>(
      values.Data, [array = vtkSmartPointer<vtkDataArray>(scalars)](const void*) {});
  }
  else
  {
    auto copy =
      std::make_shared<std::vector<double>>(static_cast<size_t>(scalars->GetNumberOfTuples()));
    for (size_t i = 0; i < copy->size(); ++i)
    {
      (*copy)[i] = scalars->GetTuple1(static_cast<vtkIdType>(i));
    }
    values = avr::ScalarArray{ copy->data(), copy->size(), avr::ScalarType::Float64, copy };
  }
  int extent[6];
  input->GetExtent(extent);
  double origin[3], spacing[3];
  input->GetOrigin(origin);
  input->GetSpacing(spacing);
  // World position of point (i, j, k) of the extent is origin + ijk * spacing.
  const glm::dvec3 start(origin[0] + extent[0] * spacing[0], origin[1] + extent[2] * spacing[1],
    origin[2] + extent[4] * spacing[2]);
  std::string error;
  if (!this->Field.Set(glm::ivec3(dims[0], dims[1], dims[2]), start,
        glm::dvec3(spacing[0], spacing[1], spacing[2]), std::move(values), nearest, &error))
  {
    vtkErrorWithObjectMacro(reporter, << error);
    return false;
  }
  applyWhole();
  scalars->GetRange(this->ScalarRange, 0);
  this->FieldSource = input;
  this->FieldArray = scalars;
  this->FieldTime = input->GetMTime();
  this->FieldNearest = nearest;
  this->FieldValid = true;
  ++this->FieldVersion;
  this->UpdateIndex();
  return true;
}

//------------------------------------------------------------------------------
bool vtkAdaptiveVolumeModel::UpdateTransfer(vtkVolumeProperty* p, vtkObject* reporter)
{
  if (this->TransferValid && this->TransferSource == p && this->TransferTime == p->GetMTime())
  {
    return true;
  }
  this->TransferValid = false;
  std::vector<avr::TransferFunction::Node> opacity, color;
  bool bends = ReadNodes(p->GetScalarOpacity(0), opacity);
  bool clampColor = true;
  bool notRgb = false;
  if (p->GetColorChannels(0) == 1)
  {
    bends = ReadNodes(p->GetGrayTransferFunction(0), color) || bends;
    clampColor = p->GetGrayTransferFunction(0)->GetClamping() != 0;
  }
  else
  {
    vtkColorTransferFunction* rgb = p->GetRGBTransferFunction(0);
    bends = ReadNodes(rgb, color) || bends;
    clampColor = rgb->GetClamping() != 0;
    notRgb = rgb->GetColorSpace() != VTK_CTF_RGB;
  }
  const std::string lost = avr::TransferReadingWarning(bends, notRgb);
  if (!lost.empty())
  {
    vtkWarningWithObjectMacro(reporter, << lost);
  }
  std::string error;
  if (!this->Transfer.Set(std::move(opacity), p->GetScalarOpacity(0)->GetClamping() != 0,
        std::move(color), clampColor, p->GetScalarOpacityUnitDistance(0), &error))
  {
    vtkErrorWithObjectMacro(reporter, << error);
    return false;
  }
  if (!this->Transfer.GetWarning().empty())
  {
    vtkWarningWithObjectMacro(reporter, << this->Transfer.GetWarning());
  }
  this->TransferSource = p;
  this->TransferTime = p->GetMTime();
  this->TransferValid = true;
  ++this->TransferVersion;
  this->UpdateIndex();
  return true;
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumeModel::UpdateIndex()
{
  if (this->FieldValid && this->TransferValid)
  {
    this->Index.Build(this->Field, this->Transfer);
  }
}
