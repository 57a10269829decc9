// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The ray integrators of the emission-absorption integral
//   I_rgb = int C(s(t)) tau(s(t)) T(t) dt,  T(t) = exp(-int_t0^t tau),  I_a = 1 - T(t1),
// evaluated over a Scene along a Ray. Each returns its answer, its own error estimate and its
// cost, as QUADPACK's routines do.
#ifndef avrIntegrator_h
#define avrIntegrator_h

#include "avrModel.h"

#include <string>
#include <type_traits>

namespace avr
{

enum class Method
{
  Riemann,   // fixed step, exponential form per step
  Coupled,   // adaptive Simpson; the outer step restarts at each inner step
  Decoupled, // adaptive Simpson; the outer step keeps its own size
  Reference  // cell-face and breakpoint splitting, Gauss-Legendre panels: certified
};

enum class ErrorControl
{
  Budget, // ours: pre-integrated steps under a per-ray budget (avrBudget.cxx)
  Paper   // the slides as published: adaptive Simpson, a per-step tolerance that follows h
};

enum class RiemannPlacement
{
  Midpoint, // samples at step midpoints, last step clipped to the exit
  Stock     // as VTK's GPU ray caster: first sample one step in, every step full length
};

/// Lengths are world lengths here; the VTK adapter converts from voxel units, in which
/// these defaults are also its defaults: the paper's h0 and h_min, and an h_max of 3 voxels
/// (the paper's 2 made the budget control's smooth stretches dearer than they need be; the
/// sample spacing is capped in cells anyway, AVR_SAMPLE_CELLS). The enumerations' values are
/// the VTK class's constants.
struct Settings
{
  Method IntegrationMethod = Method::Coupled;
  ErrorControl Control = ErrorControl::Budget;
  RiemannPlacement Placement = RiemannPlacement::Midpoint;
  double Tolerance = 0.005;
  double InitialStep = 0.5;
  double MinStep = 0.1;
  double MaxStep = 3.0;
  double RiemannStep = 0.5;
  double ReferenceTolerance = 1e-7;
  int MaxStepsPerRay = 1000000;
};

/// Every setting once: X(Name, Member, Kind), Name being the VTK classes' accessor and the
/// Python dictionaries' key, Member the field above, Kind what it holds (SettingKind). From it
/// follow the VTK classes' defaults, reading and printing (vtkAdaptiveVolumeSettings.h), the
/// conversion to world lengths and the validation here, and the Python package's dictionaries
/// and accessors (SettingTable). The VTK headers declare each accessor, as VTK's wrapping and
/// documentation need; the Python tests hold both classes to this list. ReferenceTolerance is
/// the CPU path's only.
#define AVR_SETTINGS(X)                                                                            \
  X(IntegrationMethod, IntegrationMethod, Enumeration)                                             \
  X(ErrorControl, Control, Enumeration)                                                            \
  X(RiemannPlacement, Placement, Enumeration)                                                      \
  X(Tolerance, Tolerance, Real)                                                                    \
  X(InitialStep, InitialStep, Length)                                                              \
  X(MinStep, MinStep, Length)                                                                      \
  X(MaxStep, MaxStep, Length)                                                                      \
  X(RiemannStep, RiemannStep, Length)                                                              \
  X(MaxStepsPerRay, MaxStepsPerRay, Count)
#define AVR_CPU_SETTINGS(X) X(ReferenceTolerance, ReferenceTolerance, Real)

enum class SettingKind
{
  Enumeration, // one of the VTK classes' int constants, 0 .. LastValue
  Real,
  Length, // in voxel units in the VTK classes and the Python dictionaries, a world length here
  Count
};
inline constexpr const char* SettingKindNames[] = { "enumeration", "real", "length", "count" };

/// The table as data, for code that walks it at run time.
struct SettingInfo
{
  const char* Name;
  SettingKind Kind;
  bool CpuOnly;
};
#define AVR_SETTING_INFO(name, member, kind) SettingInfo{ #name, SettingKind::kind, false },
#define AVR_CPU_SETTING_INFO(name, member, kind) SettingInfo{ #name, SettingKind::kind, true },
inline constexpr SettingInfo SettingTable[] = { AVR_SETTINGS(AVR_SETTING_INFO)
    AVR_CPU_SETTINGS(AVR_CPU_SETTING_INFO) };
#undef AVR_SETTING_INFO
#undef AVR_CPU_SETTING_INFO

/// A setting's value as the VTK classes' accessors and the Python dictionaries hold it: an
/// enumeration as its int, anything else as it is.
template<class V>
constexpr auto AccessorValue(V v)
{
  if constexpr (std::is_enum_v<V>)
  {
    return static_cast<int>(v);
  }
  else
  {
    return v;
  }
}

/// The last value of each enumeration (the first is 0), and the names the VTK classes print
/// and return.
constexpr int LastValue(Method)
{
  return static_cast<int>(Method::Reference);
}
constexpr int LastValue(ErrorControl)
{
  return static_cast<int>(ErrorControl::Paper);
}
constexpr int LastValue(RiemannPlacement)
{
  return static_cast<int>(RiemannPlacement::Stock);
}
const char* ValueName(Method method);
const char* ValueName(ErrorControl control);
const char* ValueName(RiemannPlacement placement);

/// Steps (h0, h_min, h_max) in voxel units, and the paper's two tunings of them for the PAPER
/// control, for reproduction: its CPU setting and its GPU one.
struct StepTuning
{
  double InitialStep;
  double MinStep;
  double MaxStep;
};
constexpr StepTuning PaperCpuTuning{ 0.5, 0.1, 2.0 };
constexpr StepTuning PaperGpuTuning{ 0.5, 0.4, 4.0 };

/// Settings given in voxel units (as the VTK classes take them) in world lengths: the step
/// lengths times \p voxel, the smallest spacing.
Settings InWorldLengths(Settings voxelUnits, double voxel);

/// The smallest ReferenceTolerance: the reference's panels agree to the round-off of a ray's
/// sums in double and no closer, so that below it their refinement could not stop.
constexpr double MinReferenceTolerance = 1e-12;

/// Empty when the settings (lengths in voxel units, as the VTK classes take them) are usable,
/// else the message that says what is wrong with them, as the VTK classes and the Python class
/// report it.
std::string Validate(const Settings& settings);

/// What the VTK classes and the Python class report when they have no image to draw.
inline constexpr const char* NoInputMessage =
  "No input image data: call SetInputData() or SetInputConnection().";

struct RayResult
{
  glm::dvec4 Rgba{ 0.0 };     // premultiplied colour, alpha = 1 - T(t1)
  double ErrorEstimate = 0.0; // the integrator's own bound on the error of any channel
  int Evaluations = 0;        // integrand evaluations (scalar sample + transfer functions)
  int Steps = 0;              // steps tried, accepted or not
  int Rejections = 0;         // steps refused by the error test or the guard
  bool Truncated = false;     // stopped at MaxStepsPerRay
};

/// Relative length below which the end of an interval counts as reached (double round-off of
/// sums of halved steps).
constexpr double StepRoundOff = 1e-9;

RayResult IntegrateRiemann(const Scene& scene, const Ray& ray, const Settings& settings);
/// Coupled or Decoupled under ErrorControl::Paper.
RayResult IntegratePaper(const Scene& scene, const Ray& ray, const Settings& settings);
/// Coupled or Decoupled under ErrorControl::Budget; needs the scene's Index.
RayResult IntegrateBudget(const Scene& scene, const Ray& ray, const Settings& settings);
RayResult IntegrateReference(const Scene& scene, const Ray& ray, const Settings& settings);

/// Dispatches on settings.IntegrationMethod.
RayResult IntegrateRay(const Scene& scene, const Ray& ray, const Settings& settings);

} // namespace avr

#endif
