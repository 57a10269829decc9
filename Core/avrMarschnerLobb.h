// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The Marschner-Lobb test signal, VTK-free so that the core's unit tests can sample it too.
#ifndef avrMarschnerLobb_h
#define avrMarschnerLobb_h

#include <cmath>

namespace avr
{
/// rho(x, y, z) over [-1, 1]^3, values in [0, 1] (Marschner and Lobb, 1994).
inline double MarschnerLobb(double x, double y, double z, double frequency, double alpha)
{
  const double pi = 3.14159265358979323846;
  const double r = std::sqrt(x * x + y * y);
  const double rhoR = std::cos(2.0 * pi * frequency * std::cos(pi * r / 2.0));
  return (1.0 - std::sin(pi * z / 2.0) + alpha * (1.0 + rhoR)) / (2.0 * (1.0 + alpha));
}
} // namespace avr

#endif
