// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The integration settings that vtkAdaptiveVolumeIntegrator and vtkAdaptiveVolumeMapper share,
// read and written through their equally named accessors: one set of defaults (the core's),
// one conversion to the core's world lengths, one way to print them. Not wrapped: a private
// header of this module.
#ifndef vtkAdaptiveVolumeSettings_h
#define vtkAdaptiveVolumeSettings_h

#include "avrIntegrator.h"

#include "vtkIndent.h"

#include <ostream>
#include <type_traits>

namespace avrvtk
{
/// Whether (xmin, xmax, ymin, ymax, zmin, zmax) is a box: WholeBounds' "empty" is a min above
/// its max.
inline bool IsBox(const double b[6])
{
  return b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5];
}

// Below, Cpu says whether the class has the CPU path's settings too (AVR_CPU_SETTINGS).

/// The core's defaults (lengths in voxel units, which the core's defaults are).
template<bool Cpu, class T>
void SetDefaults(T* self)
{
  const avr::Settings defaults;
#define AVR_SET_DEFAULT(name, member, kind) self->Set##name(avr::AccessorValue(defaults.member));
  AVR_SETTINGS(AVR_SET_DEFAULT)
  if constexpr (Cpu)
  {
    AVR_CPU_SETTINGS(AVR_SET_DEFAULT)
  }
#undef AVR_SET_DEFAULT
}

/// The settings in world lengths: voxel units times \p voxel, the smallest spacing.
template<bool Cpu, class T>
avr::Settings ReadSettings(T* self, double voxel)
{
  avr::Settings s;
#define AVR_READ(name, member, kind) s.member = static_cast<decltype(s.member)>(self->Get##name());
  AVR_SETTINGS(AVR_READ)
  if constexpr (Cpu)
  {
    AVR_CPU_SETTINGS(AVR_READ)
  }
#undef AVR_READ
  return avr::InWorldLengths(s, voxel);
}

/// A setting's value as PrintSelf writes it: an enumeration by its name, a length with its
/// unit.
template<class V>
void PrintValue(std::ostream& os, V v, avr::SettingKind kind)
{
  if constexpr (std::is_enum_v<V>)
  {
    os << avr::ValueName(v);
  }
  else
  {
    os << v << (kind == avr::SettingKind::Length ? " voxels" : "");
  }
}

template<bool Cpu, class T>
void PrintSettings(T* self, std::ostream& os, vtkIndent indent)
{
  const avr::Settings s = ReadSettings<Cpu>(self, 1.0);
#define AVR_PRINT(name, member, kind)                                                              \
  os << indent << #name ": ";                                                                      \
  PrintValue(os, s.member, avr::SettingKind::kind);                                                \
  os << "\n";
  AVR_SETTINGS(AVR_PRINT)
  if constexpr (Cpu)
  {
    AVR_CPU_SETTINGS(AVR_PRINT)
  }
#undef AVR_PRINT
  const double* b = self->GetWholeBounds();
  os << indent << "WholeBounds: ";
  if (IsBox(b))
  {
    os << "(" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3] << ", " << b[4] << ", "
       << b[5] << ")\n";
  }
  else
  {
    os << "(the input's)\n";
  }
}
} // namespace avrvtk

#endif
