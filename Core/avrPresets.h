// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The named transfer-function presets over the normalised scalar range [0, 1], VTK-free so that
// vtkAdaptiveVolumePresets and the Python package (Python/pip) read the same table.
#ifndef avrPresets_h
#define avrPresets_h

#include <vector>

namespace avr
{
/// The scalar opacity unit distance every preset sets (world units).
constexpr double PresetUnitDistance = 1.0;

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

inline const std::vector<ColorNode> BlueToOrange = { { 0.0, 0.25, 0.45, 1.0 },
  { 1.0, 1.0, 0.55, 0.15 } };

/// The presets, in the order the VTK class numbers them.
inline const std::vector<Preset>& GetPresets()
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
    { "MRIHeadBand",
      "T1 MRI of a head: a thin band of opacity, half-width 2% of the range, on "
      "skin and fat",
      { { 0.0, 0.0 }, { 0.18, 0.0 }, { 0.2, 0.6 }, { 0.22, 0.0 }, { 1.0, 0.0 } },
      { { 0.0, 0.0, 0.0, 0.0 }, { 0.25, 0.85, 0.55, 0.45 }, { 0.6, 1.0, 0.85, 0.75 },
        { 1.0, 1.0, 1.0, 1.0 } } },
  };
  return presets;
}
} // namespace avr

#endif
