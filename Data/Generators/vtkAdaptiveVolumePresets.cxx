#include "vtkAdaptiveVolumePresets.h"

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
struct OpacityNode
{
  double X, Alpha;
};
struct ColorNode
{
  double X, R, G, B;
};
struct Preset
{
  const char* Name;
  const char* Description;
  std::vector<OpacityNode> Opacity;
  std::vector<ColorNode> Color;
};

const std::vector<ColorNode> BlueToOrange = { { 0.0, 0.25, 0.45, 1.0 }, { 1.0, 1.0, 0.55, 0.15 } };

const std::vector<Preset>& GetPresets()
{
  static const std::vector<Preset> presets = {
    { "MarschnerLobbSmooth", "linear opacity ramp, linear colour: a smooth integrand",
      { { 0.0, 0.0 }, { 1.0, 0.4 } }, BlueToOrange },
    { "MarschnerLobbSpike",
      "opacity spike of half-width 1% of the range at 0.5: thinner than the smallest step",
      { { 0.0, 0.0 }, { 0.49, 0.0 }, { 0.5, 0.8 }, { 0.51, 0.0 }, { 1.0, 0.0 } }, BlueToOrange },
    { "OpaqueBand", "alpha = 1 on [0.6, 0.7]: rays end inside the band",
      { { 0.0, 0.0 }, { 0.55, 0.0 }, { 0.6, 1.0 }, { 0.7, 1.0 }, { 0.75, 0.0 }, { 1.0, 0.0 } },
      BlueToOrange },
    { "MostlyEmpty", "opacity only above 0.88: most of the volume is empty space",
      { { 0.0, 0.0 }, { 0.88, 0.0 }, { 0.95, 0.6 }, { 1.0, 0.6 } }, BlueToOrange },
    { "MRIHead", "T1 MRI of a head (8-bit): faint skin, brighter brain tissue",
      { { 0.0, 0.0 }, { 0.12, 0.0 }, { 0.25, 0.02 }, { 0.45, 0.03 }, { 0.6, 0.15 }, { 1.0, 0.3 } },
      { { 0.0, 0.0, 0.0, 0.0 }, { 0.25, 0.85, 0.55, 0.45 }, { 0.6, 1.0, 0.85, 0.75 },
        { 1.0, 1.0, 1.0, 1.0 } } },
  };
  return presets;
}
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
    vtkErrorWithObjectMacro(property, << "vtkAdaptiveVolumePresets::Apply needs rangeMax > rangeMin (got ["
                                      << rangeMin << ", " << rangeMax << "]).");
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
    property->SetScalarOpacityUnitDistance(1.0);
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
