// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Riemann integration, and the paper error control's adaptive Simpson scheme, of the volume
// rendering integral; the budget control is avrBudget.cxx.
//
// The paper control follows the slides' iterative scheme as published (halve h on failure,
// double it after two successes in a row, h in [h_min, h_max]; the inner integral of tau
// first, then the outer integral of C tau T over the inner step, with a per-step tolerance
// that follows the step size). The GPU mapper's GLSL is this algorithm, function by function
// and in the same order: Rendering/Shaders/avrRiemann.glsl and avrPaper.glsl. A fix here is
// owed there. Where the C++ loops over nodes, the GLSL writes the calls out (llvmpipe counts
// every loop iteration against a limit), and it keeps one float-only difference, its own
// round-off constant.
#include "avrIntegrator.h"

#include "avrConstants.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

namespace avr
{
namespace
{
// The step after an accepted one, as the slides: doubled after two successes in a row (the
// process starts as if one had just succeeded), at most h_max.
void growAfterSuccess(int& successes, double& h, double maxStep)
{
  if (successes == 1)
  {
    h = std::min(2.0 * h, maxStep);
  }
  else
  {
    successes = 1;
  }
}

// The step after a rejection of h: half of it, at least h_min (the slides: a step at h_min is
// a success).
double halvedStep(const Settings& settings, double h)
{
  return std::max(0.5 * h, settings.MinStep);
}

// The five equally spaced nodes of a Simpson step [a, a + h]: D uses all five, S nodes 0, 2, 4.
struct StepNodes
{
  Sample Node[5];
  int Known = 0; // bit i: node i is evaluated for the current step
};

double simpson(double f0, double f1, double f2, double h)
{
  return h / 6.0 * (f0 + 4.0 * f1 + f2);
}

glm::dvec3 simpson(const glm::dvec3& f0, const glm::dvec3& f1, const glm::dvec3& f2, double h)
{
  return h / 6.0 * (f0 + 4.0 * f1 + f2);
}

// D + E, E = |D - S| / 15: the slides' return value.
double richardson(double d, double s)
{
  return d + std::abs(d - s) / AVR_RICHARDSON;
}

glm::dvec3 richardson(const glm::dvec3& d, const glm::dvec3& s)
{
  return d + glm::abs(d - s) / AVR_RICHARDSON;
}

void evaluateNodes(
  const Scene& scene, const Ray& ray, double a, double h, StepNodes& n, int& evaluations)
{
  for (int i = 0; i < 5; ++i)
  {
    if (!(n.Known & (1 << i)))
    {
      n.Node[i] = scene.Evaluate(ray, a + 0.25 * h * i);
      ++evaluations;
    }
  }
  n.Known = AVR_ALL_NODES;
}

// After a rejection the left half's nodes 0, 2, 4 are the old nodes 0, 1, 2 (when h halved).
void halveNodes(StepNodes& n, bool exactHalf)
{
  if (exactHalf)
  {
    n.Node[4] = n.Node[2];
    n.Node[2] = n.Node[1];
    n.Known = AVR_SIMPSON_NODES;
  }
  else
  {
    n.Known = AVR_FIRST_NODE;
  }
}

// After an accepted step its end is the next step's start.
void advanceNodes(StepNodes& n)
{
  n.Node[0] = n.Node[4];
  n.Known = AVR_FIRST_NODE;
}

bool allTauZero(const StepNodes& n)
{
  for (const Sample& s : n.Node)
  {
    if (s.Tau != 0.0)
    {
      return false;
    }
  }
  return true;
}

// T at the five nodes of [a, a + h] from T(a) = Ta: the slides' non-adaptive Simpson rule of
// tau from a to each node, which needs tau at two more points.
void transmittanceAtNodes(const Scene& scene, const Ray& ray, double a, double h,
  const StepNodes& n, double Ta, double T[5], int& evaluations)
{
  const double t0 = n.Node[0].Tau, t1 = n.Node[1].Tau, t2 = n.Node[2].Tau, t3 = n.Node[3].Tau,
               t4 = n.Node[4].Tau;
  const double m1 = scene.Evaluate(ray, a + 0.125 * h).Tau;
  const double m3 = scene.Evaluate(ray, a + 0.375 * h).Tau;
  evaluations += 2;
  T[0] = Ta;
  T[1] = Ta * std::exp(-simpson(t0, m1, t1, 0.25 * h));
  T[2] = Ta * std::exp(-simpson(t0, t1, t2, 0.5 * h));
  T[3] = Ta * std::exp(-simpson(t0, m3, t3, 0.75 * h));
  T[4] = Ta * std::exp(-simpson(t0, t2, t4, h));
}

// The outer integral of C tau T over the inner step [a, a + H], with T(a) = Ta, in sub-steps
// of its own adaptive size hOut and tolerance slope * hOut, added to color; brightest gets the
// largest colour of their nodes. The inner step's nodes serve its first sub-step when that
// covers the whole inner step.
void outerIntegral(const Scene& scene, const Ray& ray, const Settings& settings, double slope,
  double roundOff, double a, double H, double Ta, const StepNodes& inner, double& hOut,
  int& outerSuccesses, glm::dvec3& color, glm::dvec3& brightest, RayResult& result)
{
  const double b = a + H;
  // A step at h_min passes; the margin is the one the step ends snap with.
  const double floor = settings.MinStep + roundOff;
  StepNodes n = inner;
  if (H > hOut + roundOff)
  {
    n.Known = AVR_FIRST_NODE; // the first sub-step is shorter: only its start is shared
  }
  double x = a;
  double Tx = Ta;
  while (b - x > roundOff)
  {
    if (result.Steps >= settings.MaxStepsPerRay)
    {
      result.Truncated = true;
      return;
    }
    ++result.Steps;
    const double g = (b - x <= hOut + roundOff) ? b - x : hOut;
    evaluateNodes(scene, ray, x, g, n, result.Evaluations);
    double T[5];
    transmittanceAtNodes(scene, ray, x, g, n, Tx, T, result.Evaluations);
    glm::dvec3 f[5];
    for (int i = 0; i < 5; ++i)
    {
      f[i] = n.Node[i].Color * (n.Node[i].Tau * T[i]);
    }
    const glm::dvec3 D = simpson(f[0], f[1], f[2], 0.5 * g) + simpson(f[2], f[3], f[4], 0.5 * g);
    const glm::dvec3 S = simpson(f[0], f[2], f[4], g);
    const glm::dvec3 e = glm::abs(D - S) / AVR_RICHARDSON;
    const double E = std::max(e.x, std::max(e.y, e.z));
    if (g > floor && E > slope * g)
    {
      ++result.Rejections;
      hOut = halvedStep(settings, g);
      halveNodes(n, hOut == 0.5 * g);
      outerSuccesses = 0;
      continue;
    }
    color += richardson(D, S);
    for (const Sample& node : n.Node)
    {
      brightest = glm::max(brightest, node.Color);
    }
    result.ErrorEstimate += E;
    Tx = T[4];
    x += g;
    advanceNodes(n);
    growAfterSuccess(outerSuccesses, hOut, settings.MaxStep);
  }
}

} // namespace

//------------------------------------------------------------------------------
const char* ValueName(Method method)
{
  switch (method)
  {
    case Method::Riemann:
      return "Riemann";
    case Method::Coupled:
      return "Coupled";
    case Method::Decoupled:
      return "Decoupled";
    case Method::Reference:
    default:
      return "Reference";
  }
}

//------------------------------------------------------------------------------
const char* ValueName(ErrorControl control)
{
  return control == ErrorControl::Budget ? "Budget" : "Paper";
}

//------------------------------------------------------------------------------
const char* ValueName(RiemannPlacement placement)
{
  return placement == RiemannPlacement::Midpoint ? "Midpoint" : "Stock";
}

//------------------------------------------------------------------------------
namespace
{
template<SettingKind Kind, class V>
void ToWorld(V& value, double voxel)
{
  if constexpr (Kind == SettingKind::Length)
  {
    value *= voxel;
  }
}
} // namespace

Settings InWorldLengths(Settings s, double voxel)
{
#define AVR_TO_WORLD(name, member, kind) ToWorld<SettingKind::kind>(s.member, voxel);
  AVR_SETTINGS(AVR_TO_WORLD)
  AVR_CPU_SETTINGS(AVR_TO_WORLD)
#undef AVR_TO_WORLD
  return s;
}

//------------------------------------------------------------------------------
std::string Validate(const Settings& s)
{
  std::ostringstream why;
  // Each setting by its kind: reals and lengths positive and finite, enumerations in range,
  // counts at least 1.
  auto check = [&why](const char* name, auto v) {
    using V = decltype(v);
    if constexpr (std::is_enum_v<V>)
    {
      if (static_cast<int>(v) < 0 || static_cast<int>(v) > LastValue(v))
      {
        why << name << " must be one of 0.." << LastValue(v) << " (got " << static_cast<int>(v)
            << "). ";
      }
    }
    else if constexpr (std::is_floating_point_v<V>)
    {
      if (!(v > 0.0) || !std::isfinite(v))
      {
        why << name << " must be positive and finite (got " << v << "). ";
      }
    }
    else if (v < 1)
    {
      why << name << " must be at least 1 (got " << v << "). ";
    }
  };
#define AVR_CHECK(name, member, kind) check(#name, s.member);
  AVR_SETTINGS(AVR_CHECK)
  AVR_CPU_SETTINGS(AVR_CHECK)
#undef AVR_CHECK
  if (s.Tolerance >= 1.0)
  {
    why << "Tolerance must be below 1, the whole range of a channel (got " << s.Tolerance << "). ";
  }
  if (s.ReferenceTolerance < MinReferenceTolerance)
  {
    why << "ReferenceTolerance must be at least " << MinReferenceTolerance
        << ", what double precision resolves (got " << s.ReferenceTolerance << "). ";
  }
  if (why.tellp() == 0)
  {
    if (s.MinStep > s.MaxStep)
    {
      why << "MinStep (" << s.MinStep << ") exceeds MaxStep (" << s.MaxStep << "). ";
    }
    else if (s.Control == ErrorControl::Budget && s.IntegrationMethod != Method::Riemann &&
      s.IntegrationMethod != Method::Reference && s.MinStep >= 2.0 * AVR_SAMPLE_CELLS)
    {
      // Steps are sampled at most AVR_SAMPLE_CELLS cells apart: with h_min there, every step
      // is at the floor, which passes whatever it costs.
      why << "MinStep (" << s.MinStep << ") must be below " << 2.0 * AVR_SAMPLE_CELLS
          << " voxels under the budget control, the longest step it takes along the finest "
             "axis: at or above it no step is refined. ";
    }
    else if (s.InitialStep < s.MinStep || s.InitialStep > s.MaxStep)
    {
      why << "InitialStep (" << s.InitialStep << ") lies outside [MinStep, MaxStep] = ["
          << s.MinStep << ", " << s.MaxStep << "]. ";
    }
  }
  std::string text = why.str();
  if (!text.empty())
  {
    text.pop_back();
    text = "Invalid settings: " + text;
  }
  return text;
}

//------------------------------------------------------------------------------
RayResult IntegrateRiemann(const Scene& scene, const Ray& ray, const Settings& settings)
{
  RayResult result;
  result.ErrorEstimate = std::numeric_limits<double>::quiet_NaN(); // Riemann has no estimate
  const double h = settings.RiemannStep;
  const double stopT = settings.Tolerance * AVR_TERMINATION_FRACTION;
  double T = 1.0;
  glm::dvec3 color(0.0);
  const bool stock = settings.Placement == RiemannPlacement::Stock;
  // Midpoint: step k spans [t0 + k h, min(t0 + (k + 1) h, t1)], sampled at its middle.
  // Stock: sample k >= 1 sits at t0 + k h and stands for a whole step h; VTK takes the first
  // even where it lies beyond the exit (the grid's clamped value there).
  const double L = ray.Length();
  const long count = stock
    ? std::max(1L, static_cast<long>(std::floor(L / h * (1.0 + StepRoundOff))))
    : static_cast<long>(std::ceil(L / h * (1.0 - StepRoundOff)));
  for (long k = 0; k < count && T >= stopT; ++k)
  {
    if (result.Steps >= settings.MaxStepsPerRay)
    {
      result.Truncated = true;
      break;
    }
    ++result.Steps;
    double t, w;
    if (stock)
    {
      t = ray.T0 + (k + 1) * h;
      w = h;
    }
    else
    {
      const double a = ray.T0 + k * h;
      w = std::min(h, ray.T1 - a);
      t = a + 0.5 * w;
    }
    const Sample s = scene.Evaluate(ray, t);
    ++result.Evaluations;
    const double transmit = std::exp(-s.Tau * w); // (1 - alpha)^(w / u), VTK's correction
    color += T * (1.0 - transmit) * s.Color;
    T *= transmit;
  }
  result.Rgba = glm::dvec4(color, 1.0 - T);
  return result;
}

//------------------------------------------------------------------------------
RayResult IntegratePaper(const Scene& scene, const Ray& ray, const Settings& settings)
{
  RayResult result;
  const double L = ray.Length();
  // The slides halve and double epsilon with h; tying it to h says the same and stays bounded
  // where h is clamped at h_max.
  const double slope = settings.Tolerance / settings.InitialStep;
  const bool coupled = settings.IntegrationMethod == Method::Coupled;
  const double stopT = settings.Tolerance * AVR_TERMINATION_FRACTION;
  const double roundOff = StepRoundOff * L;
  // A step at h_min passes; the margin is the one the step ends snap with.
  const double floor = settings.MinStep + roundOff;

  double t = ray.T0;
  double T = 1.0;
  glm::dvec3 color(0.0);
  double hInner = std::min(settings.InitialStep, L);
  double hOuter = hInner;
  glm::dvec3 brightest(0.0); // the largest colour of the outer steps' nodes
  int innerSuccesses = 1;    // as the slides: the first success already doubles
  int outerSuccesses = 1;
  StepNodes n;
  while (ray.T1 - t > roundOff && T >= stopT)
  {
    if (result.Steps >= settings.MaxStepsPerRay)
    {
      result.Truncated = true;
      break;
    }
    ++result.Steps;
    const double h = (ray.T1 - t <= hInner + roundOff) ? ray.T1 - t : hInner;

    // Inner integral: the first step from t whose error passes.
    evaluateNodes(scene, ray, t, h, n, result.Evaluations);
    const double D = simpson(n.Node[0].Tau, n.Node[1].Tau, n.Node[2].Tau, 0.5 * h) +
      simpson(n.Node[2].Tau, n.Node[3].Tau, n.Node[4].Tau, 0.5 * h);
    const double S = simpson(n.Node[0].Tau, n.Node[2].Tau, n.Node[4].Tau, h);
    const double E = std::abs(D - S) / AVR_RICHARDSON;
    if (h > floor && E > slope * h)
    {
      ++result.Rejections;
      hInner = halvedStep(settings, h);
      halveNodes(n, hInner == 0.5 * h);
      innerSuccesses = 0;
      continue;
    }
    const double innerIntegral = std::max(richardson(D, S), 0.0);
    result.ErrorEstimate += T * E;

    // Outer integral over the accepted inner step; nothing to add where tau vanishes.
    if (!allTauZero(n))
    {
      if (coupled)
      {
        hOuter = h;
        outerSuccesses = 1;
      }
      outerIntegral(scene, ray, settings, slope, roundOff, t, h, T, n, hOuter, outerSuccesses,
        color, brightest, result);
    }
    T *= std::exp(-innerIntegral);
    t += h;
    advanceNodes(n);
    growAfterSuccess(innerSuccesses, hInner, settings.MaxStep);
  }
  if (ray.T1 - t > roundOff)
  {
    result.ErrorEstimate += T; // the light left behind by early termination
  }
  // No more light than the ray absorbs in its brightest colour: where tau h >> 1 the outer
  // rule overshoots that by orders of magnitude (elsewhere this is the scheme as published).
  result.Rgba = glm::dvec4(glm::min(color, (1.0 - T) * brightest), 1.0 - T);
  return result;
}

//------------------------------------------------------------------------------
RayResult IntegrateRay(const Scene& scene, const Ray& ray, const Settings& settings)
{
  switch (settings.IntegrationMethod)
  {
    case Method::Riemann:
      return IntegrateRiemann(scene, ray, settings);
    case Method::Reference:
      return IntegrateReference(scene, ray, settings);
    case Method::Coupled:
    case Method::Decoupled:
    default:
      return settings.Control == ErrorControl::Budget ? IntegrateBudget(scene, ray, settings)
                                                      : IntegratePaper(scene, ray, settings);
  }
}

} // namespace avr
