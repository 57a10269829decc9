// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Run once at configure time (CMakeLists.txt): prints the core's defaults of the shared
// settings (AVR_SETTINGS, in the VTK classes' units) as CMake, so that the server-manager XML
// gives the panel the mapper's defaults without writing them again.
#include "avrIntegrator.h"

#include <charconv>
#include <cstdio>

namespace
{
void Print(const char* name, double value)
{
  char text[32];
  // The shortest text that reads back as the same double.
  const auto end = std::to_chars(text, text + sizeof(text), value).ptr;
  std::printf("set(avr_default_%s %.*s)\n", name, static_cast<int>(end - text), text);
}

void Print(const char* name, int value)
{
  std::printf("set(avr_default_%s %d)\n", name, value);
}
} // namespace

int main()
{
  const avr::Settings defaults;
#define AVR_PRINT(name, member, kind) Print(#name, avr::AccessorValue(defaults.member));
  AVR_SETTINGS(AVR_PRINT)
#undef AVR_PRINT
  return 0;
}
