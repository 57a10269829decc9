// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAdaptiveVolumePresets.h"

#include "avrPresets.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkAdaptiveVolumePresets);

namespace
{
using avr::ColorNode;
using avr::GetPresets;
using avr::OpacityNode;
using avr::Preset;
} // namespace

//------------------------------------------------------------------------------
int vtkAdaptiveVolumePresets::GetNumberOfPresets()
{
  return static_cast<int>(GetPresets().size());
}

//------------------------------------------------------------------------------
const char* vtkAdaptiveVolumePresets::GetPresetName(int index)
{
  return index >= 0 && index < GetNumberOfPresets() ? GetPresets()[index].Name : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkAdaptiveVolumePresets::GetPresetDescription(int index)
{
  return index >= 0 && index < GetNumberOfPresets() ? GetPresets()[index].Description : nullptr;
}

//------------------------------------------------------------------------------
bool vtkAdaptiveVolumePresets::Apply(
  const char* name, vtkVolumeProperty* property, double rangeMin, double rangeMax)
{
  if (!property)
  {
    vtkGenericWarningMacro(<< "vtkAdaptiveVolumePresets::Apply needs a volume property.");
    return false;
  }
  if (!(rangeMax > rangeMin))
  {
    vtkErrorWithObjectMacro(
      property, << "vtkAdaptiveVolumePresets::Apply needs rangeMax > rangeMin (got [" << rangeMin
                << ", " << rangeMax << "]).");
    return false;
  }
  for (const Preset& p : GetPresets())
  {
    if (!name || std::strcmp(name, p.Name) != 0)
    {
      continue;
    }
    const double scale = rangeMax - rangeMin;
    vtkNew<vtkPiecewiseFunction> opacity;
    for (const OpacityNode& n : p.Opacity)
    {
      opacity->AddPoint(rangeMin + scale * n.X, n.Alpha);
    }
    vtkNew<vtkColorTransferFunction> color;
    color->SetColorSpaceToRGB();
    for (const ColorNode& n : p.Color)
    {
      color->AddRGBPoint(rangeMin + scale * n.X, n.R, n.G, n.B);
    }
    property->SetScalarOpacity(opacity);
    property->SetColor(color);
    property->SetScalarOpacityUnitDistance(avr::PresetUnitDistance);
    return true;
  }
  vtkErrorWithObjectMacro(property, << "Unknown preset \"" << (name ? name : "(null)") << "\".");
  return false;
}

//------------------------------------------------------------------------------
void vtkAdaptiveVolumePresets::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (const Preset& p : GetPresets())
  {
    os << indent << p.Name << ": " << p.Description << "\n";
  }
}
