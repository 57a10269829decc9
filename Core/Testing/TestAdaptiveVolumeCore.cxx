// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the VTK-free numerical core: closed forms, convergence orders, the reference's
// own accuracy, and the hard cases along single rays.
//
//   TestAdaptiveVolumeCore closed-forms | convergence | reference | hard-cases | hostile |
//                          pixel-rays | piece-bins | guard-bounds
#include "avrConstants.h"
#include "avrIntegrator.h"
#include "avrMarschnerLobb.h"
#include "avrShaderInputs.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace avr;

namespace
{
int Failures = 0;

void Check(bool ok, const char* what, double value, double bound)
{
  std::printf("%s %-62s %.3e (bound %.3e)\n", ok ? "  ok  " : "FAILED", what, value, bound);
  Failures += ok ? 0 : 1;
}

double MaxChannelError(const glm::dvec4& a, const glm::dvec4& b)
{
  const glm::dvec4 d = glm::abs(a - b);
  return std::max(std::max(d.x, d.y), std::max(d.z, d.w));
}

// A grid filled from a function of the point's world position.
Volume MakeVolume(const glm::ivec3& dims, const glm::dvec3& origin, const glm::dvec3& spacing,
  const std::function<double(const glm::dvec3&)>& f, bool nearest = false)
{
  std::vector<double> values;
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i)
        values.push_back(f(origin + glm::dvec3(i, j, k) * spacing));
  Volume v;
  std::string error;
  if (!v.Set(dims, origin, spacing, values, nearest, &error))
  {
    std::printf("FAILED volume: %s\n", error.c_str());
    ++Failures;
  }
  return v;
}

TransferFunction MakeTransfer(const std::vector<std::pair<double, double>>& opacity,
  const std::vector<std::pair<double, glm::dvec3>>& color, double unit = 1.0)
{
  std::vector<TransferFunction::Node> o, c;
  for (const auto& n : opacity)
    o.push_back({ n.first, glm::dvec3(n.second) });
  for (const auto& n : color)
    c.push_back({ n.first, n.second });
  TransferFunction t;
  std::string error;
  if (!t.Set(o, true, c, true, unit, &error))
  {
    std::printf("FAILED transfer function: %s\n", error.c_str());
    ++Failures;
  }
  return t;
}

Settings With(Method m, ErrorControl c = ErrorControl::Budget, double tolerance = 0.005)
{
  Settings s;
  s.IntegrationMethod = m;
  s.Control = c;
  s.Tolerance = tolerance;
  return s;
}

RayResult Integrate(const Volume& v, const TransferFunction& t, const glm::dvec3& o,
  const glm::dvec3& d, const Settings& s)
{
  Ray ray;
  if (!MakeRay(v, o, d, ray))
  {
    return RayResult{};
  }
  SceneIndex index;
  index.Build(v, t);
  return IntegrateRay(Scene{ &v, &t, &index }, ray, s);
}

// Least-squares slope of log(error) against log(h).
double Slope(const std::vector<double>& h, const std::vector<double>& e)
{
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(h.size());
  for (size_t i = 0; i < h.size(); ++i)
  {
    const double x = std::log(h[i]), y = std::log(e[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

std::string Label(const char* what, Method m, double eps)
{
  char text[120];
  std::snprintf(text, sizeof(text), "%s: %s budget, eps %g", what,
    m == Method::Coupled ? "coupled" : "decoupled", eps);
  return text;
}

const glm::dvec3 Blue(0.2, 0.4, 1.0);
const glm::dvec3 Orange(1.0, 0.6, 0.2);

// An alpha = 1 band opaque from far below [0, 1], ending in a ramp at 0.5 .. 0.575, its colour
// one piece over the range: a run across its edge lies far into a long piece.
TransferFunction FarBandEdge()
{
  return MakeTransfer({ { -10.0, 0.0 }, { -9.5, 1.0 }, { 0.5, 1.0 }, { 0.575, 0.0 } },
    { { -10.0, Blue }, { 1.0, Orange } }, 0.3);
}

//------------------------------------------------------------------------------
// Closed forms: each method within its stated error (the reference 1e-7, the budget control
// epsilon; the Riemann sum is exact on constant pieces).
void ClosedForms()
{
  const glm::ivec3 dims(64, 48, 40);
  const std::vector<std::pair<double, glm::dvec3>> orange = { { 0.0, Orange }, { 1.0, Orange } };

  // A constant field: I = C (1 - exp(-tau L)).
  {
    const double s0 = 0.6, alpha = 0.05;
    const Volume v =
      MakeVolume(dims, glm::dvec3(0.0), glm::dvec3(1.0), [&](const glm::dvec3&) { return s0; });
    const TransferFunction t = MakeTransfer({ { 0.0, alpha }, { 1.0, alpha } }, orange);
    const glm::dvec3 o(-5.0, 10.0, 7.0), d(1.0, 0.25, 0.1);
    Ray ray;
    MakeRay(v, o, d, ray);
    const double tau = -std::log(1.0 - alpha);
    const double T = std::exp(-tau * ray.Length());
    const glm::dvec4 exact(Orange * (1.0 - T), 1.0 - T);
    const double eR = MaxChannelError(Integrate(v, t, o, d, With(Method::Riemann)).Rgba, exact);
    Check(eR < 1e-12, "constant field: Riemann h=0.5 is exact", eR, 1e-12);
    for (double eps : { 0.005, 1e-4 })
    {
      for (Method m : { Method::Coupled, Method::Decoupled })
      {
        const double e =
          MaxChannelError(Integrate(v, t, o, d, With(m, ErrorControl::Budget, eps)).Rgba, exact);
        Check(e <= eps, Label("constant field", m, eps).c_str(), e, eps);
      }
    }
    const double e = MaxChannelError(Integrate(v, t, o, d, With(Method::Reference)).Rgba, exact);
    Check(e <= 1e-7, "constant field: reference", e, 1e-7);
  }

  // A brick of a larger dataset spreads the budget over the ray's length through the whole box
  // from the ray's origin (Volume::SetWholeBounds); Set makes the volume whole again.
  {
    Volume brick = MakeVolume(glm::ivec3(9, 9, 5), glm::dvec3(0.0, 0.0, 4.0), glm::dvec3(1.0),
      [](const glm::dvec3&) { return 0.5; });
    brick.SetWholeBounds(glm::dvec3(0.0), glm::dvec3(8.0));
    for (const double z : { -2.0, 2.0 })
    {
      Ray ray;
      MakeRay(brick, glm::dvec3(4.0, 4.0, z), glm::dvec3(0.0, 0.0, 1.0), ray);
      const double whole = 8.0 - std::max(z, 0.0);
      Check(std::abs(ray.Length() - 4.0) < 1e-12, "brick: the ray's own length", ray.Length(), 4.0);
      Check(std::abs(ray.BudgetLength - whole) < 1e-12,
        "brick: the budget's length, the whole box's", ray.BudgetLength, whole);
    }
  }

  // A linear ramp s = x / 63 with constant colour: int tau = L / (s1 - s0) [G(s1) - G(s0)],
  // G(s) = ((1 - a s) ln(1 - a s) + a s) / a for alpha(s) = a s, u = 1.
  {
    const double a = 0.05;
    const Volume v = MakeVolume(
      dims, glm::dvec3(0.0), glm::dvec3(1.0), [](const glm::dvec3& p) { return p.x / 63.0; });
    const TransferFunction t = MakeTransfer({ { 0.0, 0.0 }, { 1.0, a } }, orange);
    const glm::dvec3 o(-3.0, 2.0, 1.0), d(1.0, 0.3, 0.2);
    Ray ray;
    MakeRay(v, o, d, ray);
    const double s0 = (o.x + ray.T0 * ray.Direction.x) / 63.0,
                 s1 = (o.x + ray.T1 * ray.Direction.x) / 63.0;
    auto G = [a](double s) { return ((1.0 - a * s) * std::log(1.0 - a * s) + a * s) / a; };
    const double T = std::exp(-ray.Length() / (s1 - s0) * (G(s1) - G(s0)));
    const glm::dvec4 exact(Orange * (1.0 - T), 1.0 - T);
    for (double eps : { 0.005, 1e-4 })
    {
      for (Method m : { Method::Coupled, Method::Decoupled })
      {
        const double e =
          MaxChannelError(Integrate(v, t, o, d, With(m, ErrorControl::Budget, eps)).Rgba, exact);
        Check(e <= eps, Label("linear ramp", m, eps).c_str(), e, eps);
      }
    }
    // The midpoint rule's error is L h^2 max|f''| / 24; here well under 1e-3 at h = 0.5.
    const double eR = MaxChannelError(Integrate(v, t, o, d, With(Method::Riemann)).Rgba, exact);
    Check(eR <= 1e-3, "linear ramp: Riemann h=0.5", eR, 1e-3);
    const double e = MaxChannelError(Integrate(v, t, o, d, With(Method::Reference)).Rgba, exact);
    Check(e <= 1e-7, "linear ramp: reference", e, 1e-7);
    // The opacity sets in at the field's least value, below which s cannot stray: no onset
    // knot for the guard to look past (the GLSL compiles that search out); set in at 0.5, one.
    const TransferFunction later = MakeTransfer({ { 0.0, 0.0 }, { 0.5, 0.0 }, { 1.0, a } }, orange);
    SceneIndex atLeast, within;
    atLeast.Build(v, t);
    within.Build(v, later);
    const int knots = within.OnsetKnotsThrough(static_cast<int>(later.GetPieces().size()) - 1);
    Check(!atLeast.HasOnsetKnots() && knots == 1,
      "linear ramp: onset knots only within the field's range (set in at 0.5)", knots, 1);
  }

  // The segment means against a midpoint sum of 10^6 points where a run crosses knots from far
  // into a long piece (an alpha = 1 band ending in a ramp, opaque from -9.5 on): there the
  // integrals' difference loses digits, and the trapezoid takes that piece's rest alone. Over
  // the whole run it was 6% off (an alpha = 1 band's edge missed epsilon by 8.6 times); the
  // difference over the whole run, 1.3e-3 off on the runs 1e-12 long that start 1e-13 short of
  // the knot (random scenes where s stood nearly still at a knot missed epsilon by 5.2 times).
  {
    const TransferFunction t = FarBandEdge();
    double worst = 0.0;
    for (const auto& run :
      { std::pair<double, double>{ 0.49, 0.5057 }, { 0.5057, 0.49 }, { 0.4995, 0.52 },
        { 0.45, 0.5004 }, { 0.5 - 1e-13, 0.5 + 1e-12 }, { 0.5 + 1e-12, 0.5 - 1e-13 } })
    {
      double tau;
      glm::dvec3 emission;
      t.SegmentMeans(t.At(run.first), t.At(run.second), tau, emission);
      const int count = 1000000;
      double sum = 0.0;
      glm::dvec3 sumEmission(0.0);
      for (int i = 0; i < count; ++i)
      {
        const double x = run.first + (run.second - run.first) * (i + 0.5) / count;
        sum += t.Tau(x);
        sumEmission += t.Tau(x) * t.Color(x);
      }
      const glm::dvec3 e = glm::abs(emission - sumEmission / double(count));
      worst = std::max(worst,
        std::max(std::abs(tau - sum / count), std::max(e.x, std::max(e.y, e.z))) / (sum / count));
    }
    Check(
      worst <= 1e-6, "segment means across knots, far into a piece: relative error", worst, 1e-6);
  }

  // Two slabs (nearest reconstruction): s = 0.2 for x < 31.5, 0.8 beyond;
  // I = C1 (1 - T1) + T1 C2 (1 - T2).
  {
    const Volume v = MakeVolume(
      dims, glm::dvec3(0.0), glm::dvec3(1.0),
      [](const glm::dvec3& p) { return p.x < 31.5 ? 0.2 : 0.8; }, true);
    const TransferFunction t =
      MakeTransfer({ { 0.0, 0.02 }, { 1.0, 0.1 } }, { { 0.0, Blue }, { 1.0, Orange } });
    const glm::dvec3 o(-2.0, 20.0, 20.0), d(1.0, 0.0, 0.0);
    const double tau1 = -std::log(1.0 - (0.02 + 0.08 * 0.2)),
                 tau2 = -std::log(1.0 - (0.02 + 0.08 * 0.8));
    const glm::dvec3 c1 = glm::mix(Blue, Orange, 0.2), c2 = glm::mix(Blue, Orange, 0.8);
    const double T1 = std::exp(-tau1 * 31.5), T2 = std::exp(-tau2 * 31.5);
    const glm::dvec4 exact(c1 * (1.0 - T1) + T1 * c2 * (1.0 - T2), 1.0 - T1 * T2);
    const double eR = MaxChannelError(Integrate(v, t, o, d, With(Method::Riemann)).Rgba, exact);
    Check(eR <= 1e-12, "two slabs: Riemann h=0.5 (the jump is on a step end)", eR, 1e-12);
    for (Method m : { Method::Coupled, Method::Decoupled })
    {
      const double e = MaxChannelError(Integrate(v, t, o, d, With(m)).Rgba, exact);
      Check(e <= 0.005, Label("two slabs", m, 0.005).c_str(), e, 0.005);
    }
    const double e = MaxChannelError(Integrate(v, t, o, d, With(Method::Reference)).Rgba, exact);
    Check(e <= 1e-7, "two slabs: reference", e, 1e-7);
  }
}

//------------------------------------------------------------------------------
// Convergence on a smooth integrand: a linear field (trilinear interpolation is exact, so no
// kinks at cell faces) through a smooth transfer function.
void Convergence()
{
  // Errors must stay far above round-off at the finest step: a strongly varying integrand.
  const Volume v = MakeVolume(glm::ivec3(48), glm::dvec3(0.0), glm::dvec3(1.0),
    [](const glm::dvec3& p) { return 0.02 + (0.5 * p.x + 0.3 * p.y + 0.2 * p.z) / 48.0; });
  const TransferFunction t =
    MakeTransfer({ { 0.0, 0.0 }, { 1.0, 0.7 } }, { { 0.0, Blue }, { 1.0, Orange } }, 4.0);
  const glm::dvec3 o(-4.0, 3.0, 2.0), d(1.0, 0.35, 0.25);
  Settings ref = With(Method::Reference);
  ref.ReferenceTolerance = 1e-12;
  const glm::dvec4 truth = Integrate(v, t, o, d, ref).Rgba;

  const std::vector<double> steps = { 4.0, 2.0, 1.0, 0.5 };
  struct Case
  {
    const char* Name;
    double Low, High;
    std::function<Settings(double)> Make;
  };
  const std::vector<Case> cases = {
    { "midpoint Riemann: error ~ h^2", 1.8, 2.2,
      [](double h) {
        Settings s = With(Method::Riemann, ErrorControl::Budget, 1e-12);
        s.RiemannStep = h;
        return s;
      } },
    { "stock-placement Riemann: error ~ h^1", 0.8, 1.2,
      [](double h) {
        Settings s = With(Method::Riemann, ErrorControl::Budget, 1e-12);
        s.RiemannStep = h;
        s.Placement = RiemannPlacement::Stock;
        return s;
      } },
    // The paper control accepts every step at h_min: with h0 = h_min = h_max it is the
    // composite Simpson rule (the budget control would refine below h_min).
    { "fixed-step Simpson (paper, h0 = h_min = h_max): error ~ h^4", 3.7, 4.5,
      [](double h) {
        Settings s = With(Method::Coupled, ErrorControl::Paper, 1e-12);
        s.InitialStep = s.MinStep = s.MaxStep = h;
        return s;
      } },
  };
  for (const Case& c : cases)
  {
    std::vector<double> errors;
    for (double h : steps)
    {
      errors.push_back(MaxChannelError(Integrate(v, t, o, d, c.Make(h)).Rgba, truth));
      std::printf("        %-52s h=%-6g error %.3e\n", c.Name, h, errors.back());
    }
    const double slope = Slope(steps, errors);
    Check(
      slope >= c.Low && slope <= c.High, (std::string(c.Name) + ": slope").c_str(), slope, c.High);
  }
}

//------------------------------------------------------------------------------
// The reference against itself at a much finer tolerance, on Marschner-Lobb with a spike: its
// error stays below the tolerance it was given, and its own estimate says so.
void Reference()
{
  const int n = 32;
  const Volume v =
    MakeVolume(glm::ivec3(n), glm::dvec3(0.0), glm::dvec3(1.0), [n](const glm::dvec3& p) {
      return MarschnerLobb(-1.0 + 2.0 * p.x / (n - 1), -1.0 + 2.0 * p.y / (n - 1),
        -1.0 + 2.0 * p.z / (n - 1), 6.0, 0.25);
    });
  const TransferFunction t =
    MakeTransfer({ { 0.0, 0.0 }, { 0.49, 0.0 }, { 0.5, 0.8 }, { 0.51, 0.0 }, { 1.0, 0.05 } },
      { { 0.0, Blue }, { 1.0, Orange } });
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double tolerance : { 1e-4, 1e-6, 1e-8 })
  {
    double worst = 0.0, worstEstimate = 0.0;
    for (int r = 0; r < 40; ++r)
    {
      const glm::dvec3 o =
        glm::dvec3(15.5) + 40.0 * glm::normalize(glm::dvec3(u(random), u(random), u(random)));
      const glm::dvec3 d =
        glm::dvec3(15.5 + 8 * u(random), 15.5 + 8 * u(random), 15.5 + 8 * u(random)) - o;
      Settings s = With(Method::Reference);
      s.ReferenceTolerance = 1e-12;
      const glm::dvec4 truth = Integrate(v, t, o, d, s).Rgba;
      s.ReferenceTolerance = tolerance;
      const RayResult r1 = Integrate(v, t, o, d, s);
      worst = std::max(worst, MaxChannelError(r1.Rgba, truth));
      worstEstimate = std::max(worstEstimate, r1.ErrorEstimate);
    }
    char what[80];
    std::snprintf(what, sizeof(what), "reference at tolerance %g: error", tolerance);
    Check(worst <= tolerance, what, worst, tolerance);
    std::snprintf(what, sizeof(what), "reference at tolerance %g: its own estimate", tolerance);
    Check(worstEstimate <= tolerance, what, worstEstimate, tolerance);
  }
}

//------------------------------------------------------------------------------
// Hard cases along single rays, against the reference: the budget control keeps epsilon.
void HardCases()
{
  const int n = 40;
  auto ml = [n](const glm::dvec3& p, const glm::dvec3& origin, const glm::dvec3& spacing) {
    const glm::dvec3 g = (p - origin) / spacing;
    return MarschnerLobb(-1.0 + 2.0 * g.x / (n - 1), -1.0 + 2.0 * g.y / (n - 1),
      -1.0 + 2.0 * g.z / (n - 1), 6.0, 0.25);
  };
  const std::vector<std::pair<double, glm::dvec3>> color = { { 0.0, Blue }, { 1.0, Orange } };
  struct Case
  {
    std::string Name;
    Volume Field;
    TransferFunction Transfer;
    std::vector<std::pair<glm::dvec3, glm::dvec3>> Rays; // origin, direction
  };
  std::vector<Case> cases;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto randomRays = [&](const Volume& v, int count) {
    std::vector<std::pair<glm::dvec3, glm::dvec3>> rays;
    const glm::dvec3 c = 0.5 * (v.GetBoundsMin() + v.GetBoundsMax());
    const double r = glm::length(v.GetBoundsMax() - v.GetBoundsMin());
    for (int i = 0; i < count; ++i)
    {
      const glm::dvec3 o = c + r * glm::normalize(glm::dvec3(u(random), u(random), u(random)));
      rays.push_back({ o, c + 0.3 * r * glm::dvec3(u(random), u(random), u(random)) - o });
    }
    return rays;
  };
  // Rays down the x axis, at random y and z over the grid's middle half.
  auto alongX = [&](int count) {
    std::vector<std::pair<glm::dvec3, glm::dvec3>> rays;
    for (int i = 0; i < count; ++i)
      rays.push_back({ glm::dvec3(-3.0, 19.5 + 15 * u(random), 19.5 + 15 * u(random)),
        glm::dvec3(1.0, 0.0, 0.0) });
    return rays;
  };

  const glm::dvec3 zero(0.0), one(1.0);
  {
    Volume v =
      MakeVolume(glm::ivec3(n), zero, one, [&](const glm::dvec3& p) { return ml(p, zero, one); });
    // Half-width 0.002 of the range: far narrower than h_min along any ray.
    TransferFunction t = MakeTransfer(
      { { 0.0, 0.0 }, { 0.498, 0.0 }, { 0.5, 0.9 }, { 0.502, 0.0 }, { 1.0, 0.0 } }, color);
    cases.push_back({ "spike narrower than h_min", v, t, randomRays(v, 150) });
  }
  {
    Volume v =
      MakeVolume(glm::ivec3(n), zero, one, [&](const glm::dvec3& p) { return ml(p, zero, one); });
    TransferFunction t = MakeTransfer(
      { { 0.0, 0.0 }, { 0.55, 0.0 }, { 0.6, 1.0 }, { 0.7, 1.0 }, { 0.75, 0.0 } }, color);
    cases.push_back({ "alpha = 1 band", v, t, randomRays(v, 150) });
  }
  {
    Volume v = MakeVolume(glm::ivec3(16), zero, one,
      [](const glm::dvec3& p) { return p == glm::dvec3(7, 8, 9) ? 1.0 : 0.0; });
    TransferFunction t = MakeTransfer({ { 0.0, 0.0 }, { 1.0, 0.9 } }, color);
    std::vector<std::pair<glm::dvec3, glm::dvec3>> rays;
    for (double dy : { -0.6, -0.3, 0.0, 0.2, 0.45, 0.9 })
      for (double dz : { -0.5, 0.0, 0.35 })
        rays.push_back({ glm::dvec3(-3.0, 8.0 + dy, 9.0 + dz), glm::dvec3(1.0, 0.05, -0.03) });
    cases.push_back({ "zero except one voxel", v, t, rays });
  }
  {
    Volume v =
      MakeVolume(glm::ivec3(n), zero, one, [&](const glm::dvec3& p) { return ml(p, zero, one); });
    TransferFunction t = MakeTransfer({ { 0.0, 0.0 }, { 1.0, 0.3 } }, color);
    const double e = n - 1;
    cases.push_back({ "grazing rays: along faces, edges, through corners", v, t,
      { { { -5.0, 0.0, 10.0 }, { 1.0, 0.0, 0.0 } },         // in the face y = 0
        { { -5.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0 } },          // along the edge y = z = 0
        { { -5.0, e, e }, { 1.0, 0.0, 0.0 } },              // along the far edge
        { { -1.0, -1.0, -1.0 }, { 1.0, 1.0, 1.0 } },        // the main diagonal, corner to corner
        { { -1.0, 1.0, e + 1.0 }, { 1.0, -1.0, -1.0 } },    // touches the corner (0, 0, e) only
        { { -5.0, 1e-9, 20.0 }, { 1.0, 0.0, 1e-12 } } } }); // just inside a face
  }
  {
    const glm::dvec3 origin(-3.0, 2.0, 5.0), spacing(0.5, 1.0, 2.0);
    Volume v = MakeVolume(
      glm::ivec3(n), origin, spacing, [&](const glm::dvec3& p) { return ml(p, origin, spacing); });
    TransferFunction t =
      MakeTransfer({ { 0.0, 0.0 }, { 0.3, 0.0 }, { 0.6, 0.2 }, { 1.0, 0.05 } }, color, 0.7);
    cases.push_back({ "anisotropic spacing, non-zero origin", v, t, randomRays(v, 150) });
  }
  {
    Volume v =
      MakeVolume(glm::ivec3(n), zero, one, [&](const glm::dvec3& p) { return ml(p, zero, one); });
    TransferFunction t = MakeTransfer({ { 0.0, 0.0 }, { 1.0, 0.2 } }, color);
    std::vector<std::pair<glm::dvec3, glm::dvec3>> rays;
    for (int i = 0; i < 20; ++i)
      rays.push_back(
        { glm::dvec3(19.5 + 10 * u(random), 19.5 + 10 * u(random), 19.5 + 10 * u(random)),
          glm::dvec3(u(random), u(random), u(random)) });
    cases.push_back({ "rays starting inside the volume", v, t, rays });
  }

  {
    // s peaks between samples past a colour knot none of them reaches: black up to 0.78,
    // brightening above it, in a faint constant opacity, so that the samples show no light.
    Volume v = MakeVolume(glm::ivec3(n), zero, one, [](const glm::dvec3& p) {
      return 0.3 + 0.5 * std::exp(-0.5 * (p.x - 19.3) * (p.x - 19.3) / (1.5 * 1.5));
    });
    TransferFunction t = MakeTransfer({ { 0.0, 0.02 }, { 1.0, 0.02 } },
      { { 0.0, glm::dvec3(0.0) }, { 0.78, glm::dvec3(0.0) }, { 0.88, one } });
    std::vector<std::pair<glm::dvec3, glm::dvec3>> rays;
    for (int i = 0; i < 40; ++i)
      rays.push_back({ glm::dvec3(-3.0 + u(random), 19.5 + 5 * u(random), 19.5 + 5 * u(random)),
        glm::dvec3(1.0, 0.3 * u(random), 0.3 * u(random)) });
    cases.push_back({ "a colour only the field's peaks reach, between samples", v, t, rays });
  }

  {
    // Along an axis through a linear field s runs along the chord, and samples that straddle
    // an opacity step are charged only how attenuation weights the colour across it: here a
    // colour edge just past the step, in an opacity that takes 0.3 of the light per cell.
    Volume v =
      MakeVolume(glm::ivec3(n), zero, one, [n](const glm::dvec3& p) { return p.x / (n - 1); });
    TransferFunction t =
      MakeTransfer({ { 0.0, 0.0 }, { 0.5, 0.0 }, { 0.5001, 0.95 }, { 1.0, 0.95 } },
        { { 0.0, Blue }, { 0.5, Blue }, { 0.52, Orange }, { 1.0, Orange } });
    cases.push_back({ "a colour edge past an opacity step, along an axis", v, t, alongX(20) });
  }
  {
    // The same, through an alpha = 1 band's far edge, opaque from far below the field's range.
    Volume v = MakeVolume(
      glm::ivec3(n), zero, one, [n](const glm::dvec3& p) { return 1.0 - p.x / (n - 1); });
    cases.push_back(
      { "an alpha = 1 band's far edge, along an axis", v, FarBandEdge(), alongX(20) });
  }

  for (const Case& c : cases)
  {
    for (double eps : { 0.005, 1e-4 })
    {
      for (Method m : { Method::Coupled, Method::Decoupled })
      {
        double worst = 0.0;
        long evaluations = 0;
        for (const auto& r : c.Rays)
        {
          const glm::dvec4 truth =
            Integrate(c.Field, c.Transfer, r.first, r.second, With(Method::Reference)).Rgba;
          const RayResult result =
            Integrate(c.Field, c.Transfer, r.first, r.second, With(m, ErrorControl::Budget, eps));
          worst = std::max(worst, MaxChannelError(result.Rgba, truth));
          evaluations += result.Evaluations;
        }
        char what[160];
        std::snprintf(what, sizeof(what), "%s: %s eps %g (%.0f evals/ray)", c.Name.c_str(),
          m == Method::Coupled ? "coupled" : "decoupled", eps, double(evaluations) / c.Rays.size());
        Check(worst <= eps, what, worst, eps);
      }
    }
  }

  // A spike across a linear field, obliquely: the pairs of samples that straddle its sharp
  // knots end their steps at the knots' chord crossings (the secant step), not by halvings,
  // and those near them are charged nothing where s cannot reach them (the chord's bound):
  // measured, 142 evaluations when such steps were halved to the floor, 81 now.
  {
    const Volume ramp = MakeVolume(glm::ivec3(n), zero, one,
      [n](const glm::dvec3& p) { return (p.x + 0.5 * p.y + 0.25 * p.z) / (1.75 * (n - 1)); });
    const TransferFunction t = MakeTransfer(
      { { 0.0, 0.0 }, { 0.498, 0.0 }, { 0.5, 0.9 }, { 0.502, 0.0 }, { 1.0, 0.0 } }, color);
    const Settings s = With(Method::Coupled, ErrorControl::Budget, 0.001);
    const glm::dvec3 o(-5.0, 3.0, 7.0), d = glm::normalize(glm::dvec3(1.0, 0.8, 0.3));
    const RayResult r = Integrate(ramp, t, o, d, s);
    const double e =
      MaxChannelError(r.Rgba, Integrate(ramp, t, o, d, With(Method::Reference)).Rgba);
    const int most = 100;
    Check(r.Evaluations <= most, "a spike across a linear field: evaluations", r.Evaluations, most);
    Check(e <= s.Tolerance, "a spike across a linear field: error", e, s.Tolerance);
  }

  // A tiny tolerance must finish inside the step bound, and be right.
  {
    const Case& c = cases[0];
    Settings s = With(Method::Coupled, ErrorControl::Budget, 1e-6);
    double worst = 0.0;
    int truncated = 0, most = 0;
    for (size_t i = 0; i < 20; ++i)
    {
      const auto& r = c.Rays[i];
      const glm::dvec4 truth =
        Integrate(c.Field, c.Transfer, r.first, r.second, With(Method::Reference)).Rgba;
      const RayResult result = Integrate(c.Field, c.Transfer, r.first, r.second, s);
      worst = std::max(worst, MaxChannelError(result.Rgba, truth));
      truncated += result.Truncated ? 1 : 0;
      most = std::max(most, result.Steps);
    }
    Check(truncated == 0, "eps 1e-6: no ray reaches the step bound (most steps)", most,
      s.MaxStepsPerRay);
    Check(worst <= 1e-6 + 1e-7, "eps 1e-6: error against the reference (+ its 1e-7)", worst,
      1e-6 + 1e-7);
    // The bound itself stops a ray that would need more.
    s.MaxStepsPerRay = 50;
    const RayResult cut = Integrate(c.Field, c.Transfer, c.Rays[0].first, c.Rays[0].second, s);
    Check(cut.Truncated && cut.Steps == 50, "MaxStepsPerRay = 50 cuts the ray at 50 steps",
      cut.Steps, 50);
  }
}

//------------------------------------------------------------------------------
// Hostile input: the premultiplied invariant over optical thickness from 1e-6 to 1e6 per voxel
// against the closed form, transfer functions outside [0, 1] or not finite, settings that
// could not finish.
void Hostile()
{
  const glm::ivec3 dims(8, 8, 8);
  const glm::dvec3 o(-3.0, -2.0, -4.0), d(1.0, 0.7, 0.9);
  const glm::dvec3 color(0.9, 0.5, 0.1);
  const Volume flat =
    MakeVolume(dims, glm::dvec3(0.0), glm::dvec3(1.0), [](const glm::dvec3&) { return 0.5; });
  struct Variant
  {
    const char* Name;
    Method M;
    ErrorControl C;
    double Bound;
  };
  const Settings defaults;
  // Riemann is exact on constant pieces: its error is the light that early termination leaves.
  const Variant variants[] = { { "Riemann", Method::Riemann, ErrorControl::Budget,
                                 AVR_TERMINATION_FRACTION * defaults.Tolerance },
    { "coupled budget", Method::Coupled, ErrorControl::Budget, defaults.Tolerance },
    { "decoupled budget", Method::Decoupled, ErrorControl::Budget, defaults.Tolerance },
    { "coupled paper", Method::Coupled, ErrorControl::Paper, defaults.Tolerance },
    { "decoupled paper", Method::Decoupled, ErrorControl::Paper, defaults.Tolerance },
    { "reference", Method::Reference, ErrorControl::Budget, defaults.ReferenceTolerance } };
  for (const Variant& v : variants)
  {
    double worst = 0.0;
    int broken = 0; // rays that break 0 <= rgb <= alpha <= 1 or are not finite
    for (int k = -6; k <= 6; ++k)
    {
      const double alpha = 0.5, depthPerVoxel = std::pow(10.0, k);
      const TransferFunction t = MakeTransfer({ { 0.0, alpha }, { 1.0, alpha } },
        { { 0.0, color }, { 1.0, color } }, -std::log1p(-alpha) / depthPerVoxel);
      Ray ray;
      MakeRay(flat, o, d, ray);
      const double absorbed = -std::expm1(-depthPerVoxel * ray.Length());
      const glm::dvec4 truth(color * absorbed, absorbed);
      const RayResult r = Integrate(flat, t, o, d, With(v.M, v.C));
      const glm::dvec4 c = r.Rgba;
      const bool finite =
        std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
      broken += finite && glm::all(glm::greaterThanEqual(glm::dvec3(c), glm::dvec3(0.0))) &&
          glm::all(glm::lessThanEqual(glm::dvec3(c), glm::dvec3(c.w))) && c.w <= 1.0
        ? 0
        : 1;
      worst = std::max(worst, finite ? MaxChannelError(c, truth) : 1.0);
    }
    char what[120];
    std::snprintf(what, sizeof(what), "tau h 1e-6 .. 1e6, %s: rays off 0 <= rgb <= a <= 1", v.Name);
    Check(broken == 0, what, broken, 0);
    std::snprintf(
      what, sizeof(what), "tau h 1e-6 .. 1e6, %s: error against the closed form", v.Name);
    Check(worst <= v.Bound, what, worst, v.Bound);
  }

  // Colour nodes outside [0, 1]: each channel clamped between the nodes, as the same function
  // with its bends written out as nodes (red 2 - 3 s, blue -1 + 4 s on the ramp s = x / 7).
  {
    const Volume ramp = MakeVolume(
      dims, glm::dvec3(0.0), glm::dvec3(1.0), [](const glm::dvec3& p) { return p.x / 7.0; });
    const std::vector<std::pair<double, double>> opacity = { { 0.0, 0.0 }, { 1.0, 0.5 } };
    const TransferFunction wild =
      MakeTransfer(opacity, { { 0.0, { 2.0, 0.5, -1.0 } }, { 1.0, { -1.0, 0.5, 3.0 } } });
    std::vector<std::pair<double, glm::dvec3>> written;
    for (double x : { 0.0, 0.25, 1.0 / 3.0, 0.5, 2.0 / 3.0, 1.0 })
    {
      written.push_back(
        { x, glm::clamp(glm::dvec3(2.0 - 3.0 * x, 0.5, -1.0 + 4.0 * x), 0.0, 1.0) });
    }
    const TransferFunction tame = MakeTransfer(opacity, written);
    Check(
      !wild.GetWarning().empty(), "colours outside [0, 1]: a warning says they are clamped", 1, 1);
    Check(tame.GetWarning().empty(), "colours inside [0, 1]: no warning", 0, 0);
    double worst = 0.0;
    for (const Variant& v : variants)
    {
      for (double y : { 1.0, 3.5, 6.0 })
      {
        const glm::dvec3 from(-2.0, y, -3.0), dir(1.0, 0.1, 1.0);
        const glm::dvec4 a = Integrate(ramp, wild, from, dir, With(v.M, v.C)).Rgba;
        const glm::dvec4 b = Integrate(ramp, tame, from, dir, With(v.M, v.C)).Rgba;
        worst = std::max(worst,
          MaxChannelError(a, b) +
            (glm::any(glm::greaterThan(glm::dvec3(a), glm::dvec3(a.w))) ? 1.0 : 0.0));
      }
    }
    Check(
      worst <= 1e-9, "colours outside [0, 1]: as the clamped function written out", worst, 1e-9);
  }

  // Non-finite nodes are refused, naming the node.
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    TransferFunction t;
    std::string error;
    const bool opacityRefused = !t.Set({ { 0.0, glm::dvec3(0.0) }, { nan, glm::dvec3(0.3) } }, true,
      { { 0.0, color } }, true, 1.0, &error);
    Check(opacityRefused && error.find("opacity function's node 1") != std::string::npos,
      "a NaN opacity position is refused, naming node 1", opacityRefused, 1);
    error.clear();
    const bool colorRefused = !t.Set({ { 0.0, glm::dvec3(0.3) } }, true,
      { { 0.0, color }, { 1.0, glm::dvec3(0.0, std::numeric_limits<double>::infinity(), 0.0) } },
      true, 1.0, &error);
    Check(colorRefused && error.find("colour transfer function's node 1") != std::string::npos,
      "an infinite colour is refused, naming node 1", colorRefused, 1);
  }

  // Settings that could not finish or mean nothing are refused, by name.
  {
    Settings s;
    s.Tolerance = 1.0;
    Check(Validate(s).find("Tolerance must be below 1") != std::string::npos,
      "Tolerance 1 is refused", 1, 1);
    s = Settings();
    s.ReferenceTolerance = 0.1 * MinReferenceTolerance;
    Check(Validate(s).find("ReferenceTolerance must be at least") != std::string::npos,
      "ReferenceTolerance below what double resolves is refused", s.ReferenceTolerance,
      MinReferenceTolerance);
    s = Settings();
    s.InitialStep = s.MinStep = s.MaxStep = 2.0 * AVR_SAMPLE_CELLS;
    Check(Validate(s).find("MinStep") != std::string::npos,
      "budget control: a MinStep at which no step is refined is refused", s.MinStep,
      2.0 * AVR_SAMPLE_CELLS);
    s.Control = ErrorControl::Paper;
    Check(Validate(s).empty(), "paper control: the same fixed step is taken", s.MinStep, s.MinStep);
    s = Settings();
    s.IntegrationMethod = static_cast<Method>(42);
    Check(Validate(s).find("IntegrationMethod must be one of") != std::string::npos,
      "IntegrationMethod 42 is refused", 42, 3);
  }

  // The reference stops at MaxStepsPerRay, and says so.
  {
    const TransferFunction t =
      MakeTransfer({ { 0.0, 0.5 }, { 1.0, 0.5 } }, { { 0.0, color }, { 1.0, color } }, 1e-12);
    Settings s = With(Method::Reference);
    s.MaxStepsPerRay = 20;
    const RayResult r = Integrate(flat, t, o, d, s);
    Check(r.Truncated && r.Steps == s.MaxStepsPerRay,
      "the reference stops at MaxStepsPerRay = 20 (steps)", r.Steps, 20);
  }
}

//------------------------------------------------------------------------------
// The shader's pixel rays (ShaderPixelRays, affine in device coordinates) are the CPU path's
// (IntegrateRow: through the near and far points the inverse projection gives each pixel), for
// perspective and parallel cameras, outside the box and inside it, and a volume placed by a
// matrix: every point on the CPU's ray, every direction along it, to double's round-off.
void PixelRays()
{
  const double bound = 1e-12; // double's round-off, with room
  ShaderTables t;
  t.Dimensions = glm::ivec3(64, 40, 1);
  t.Origin = glm::dvec3(-3.0, 7.0, 2.0);
  t.Spacing = glm::dvec3(0.5, 1.5, 2.0);
  const glm::dmat4 dataToWorld = glm::scale(
    glm::translate(glm::dmat4(1.0), glm::dvec3(10.0, -4.0, 1.0)), glm::dvec3(1.0, 2.0, 1.0));
  const glm::dvec3 up(0.1, 1.0, 0.2);
  const glm::dvec3 focal =
    glm::dvec3(dataToWorld * glm::dvec4(t.Origin + glm::dvec3(16.0, 30.0, 0.0), 1.0));
  struct Camera
  {
    const char* Name;
    glm::dvec3 Position;
    bool Perspective;
  };
  for (const Camera& c :
    { Camera{ "perspective, outside", focal + glm::dvec3(20.0, 30.0, 90.0), true },
      Camera{ "perspective, inside", focal + glm::dvec3(1.0, 2.0, 0.5), true },
      Camera{ "parallel, outside", focal + glm::dvec3(-40.0, 10.0, 70.0), false } })
  {
    const double near = 0.2, far = 300.0;
    const glm::dmat4 view = glm::lookAt(c.Position, focal, up);
    const glm::dmat4 projection =
      (c.Perspective ? glm::perspective(glm::radians(30.0), 1.3, near, far)
                     : glm::ortho(-20.0, 20.0, -15.0, 15.0, near, far)) *
      view;
    const ShaderView v = ViewInData(c.Position, focal, near, far, projection, dataToWorld);
    const ShaderPixelRays rays = MakeShaderPixelRays(t, v);
    const glm::dmat4 ndcToData = glm::inverse(projection * dataToWorld);
    auto unproject = [&](double x, double y, double z) {
      const glm::dvec4 q = ndcToData * glm::dvec4(x, y, z, 1.0);
      return glm::dvec3(q) / q.w;
    };
    double offRay = 0.0, offDirection = 0.0;
    for (double x : { -1.0, -0.3, 0.55, 1.0 })
    {
      for (double y : { -1.0, 0.2, 1.0 })
      {
        const glm::dvec3 a = unproject(x, y, -1.0), b = unproject(x, y, 1.0);
        const glm::dvec3 along = glm::normalize(b - a);
        const glm::dvec3 p =
          t.Origin + t.Spacing * (rays.Point + x * rays.PointX + y * rays.PointY);
        offRay = std::max(offRay, glm::length(glm::cross(p - a, along)) / glm::length(b - a));
        const glm::dvec3 d =
          glm::normalize(rays.Direction + x * rays.DirectionX + y * rays.DirectionY);
        offDirection = std::max(offDirection, 1.0 - glm::dot(d, along));
      }
    }
    const std::string name(c.Name);
    Check(offRay < bound, (name + ": points off the CPU's rays (of their length)").c_str(), offRay,
      bound);
    Check(offDirection < bound, (name + ": directions off them (1 - cosine)").c_str(), offDirection,
      bound);
  }
}

//------------------------------------------------------------------------------
// The shader's piece search (avrPieceOf: the first piece of the scalar's bin, then
// PieceSearchSteps halvings, the first against the start the bin holds, the others against the
// texture's starts, in float) finds the piece PieceOf finds, for scalars all over the table's
// range, at every start and a unit in the last place either side of it and of every bin edge;
// evenly spaced nodes take one halving at most, and nodes a float's unit apart the search
// they need.
void PieceBins()
{
  const double range[2] = { 100.0, 300.0 };
  const Volume v = MakeVolume(
    glm::ivec3(4), glm::dvec3(0.0), glm::dvec3(1.0), [](const glm::dvec3& p) { return p.x; });
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  struct Case
  {
    const char* Name;
    std::vector<double> Xs; // the opacity's nodes, table coordinates
    int MostSteps;
  };
  std::vector<Case> cases;
  auto even = [](int n) {
    std::vector<double> x;
    for (int i = 0; i < n; ++i)
      x.push_back(double(i) / (n - 1));
    return x;
  };
  cases.push_back({ "3 nodes", even(3), 1 });
  cases.push_back({ "1,024 evenly spaced nodes", even(1024), 1 });
  std::vector<double> beyond = even(64);
  beyond.insert(beyond.begin(), { -0.5, -0.2 });
  beyond.insert(beyond.end(), { 1.3, 2.0 });
  cases.push_back({ "64 nodes and four beyond the data range", beyond, 1 });
  std::vector<double> clustered = { 0.0, 0.4, 1.0 };
  for (int i = 1; i < 32; ++i)
    clustered.push_back(0.4 + i * 1e-7); // some three units in the last place of float apart
  std::sort(clustered.begin(), clustered.end());
  // No bin parts them: the search reaches over their 33 pieces, 2^6 - 1 at most.
  cases.push_back({ "31 nodes within 3e-6 of 0.4", clustered, 6 });
  std::vector<double> scattered;
  for (int i = 0; i < 500; ++i)
    scattered.push_back(uniform(random) * uniform(random));
  std::sort(scattered.begin(), scattered.end());
  cases.push_back({ "500 random nodes, crowded towards 0", scattered, 3 }); // measured: 3
  for (const Case& c : cases)
  {
    std::vector<std::pair<double, double>> opacity;
    for (size_t i = 0; i < c.Xs.size(); ++i)
      opacity.push_back({ range[0] + c.Xs[i] * (range[1] - range[0]), 0.3 * (i % 2) });
    const TransferFunction t = MakeTransfer(opacity, { { range[0], glm::dvec3(1.0) } });
    SceneIndex index;
    index.Build(v, t);
    const ShaderTables tables = MakeShaderTables(Scene{ &v, &t, &index }, range, 1.0, false);
    const int texel = 4 * ShaderPieceTexels;
    auto start = [&](int piece) { return tables.Transfer[size_t(piece) * texel]; };
    const float* bins = &tables.Transfer[size_t(tables.PieceRows) * texel];
    auto shaderPiece = [&](float s) {
      const float bin = std::min(std::max(s * tables.PieceBinMap[0] + tables.PieceBinMap[1], 0.0f),
        float(tables.PieceBins) - 1.0f);
      const int half = (1 << tables.PieceSearchSteps) / 2;
      int piece = int(bins[2 * int(bin)]);
      piece += half > 0 && bins[2 * int(bin) + 1] <= s ? half : 0;
      for (int step = half / 2; step > 0; step /= 2)
        piece = start(piece + step) <= s ? piece + step : piece;
      return piece;
    };
    std::vector<float> scalars;
    for (int i = 0; i < 20000; ++i)
      scalars.push_back(float(-0.6 + 2.8 * uniform(random)));
    for (int p = 1; p < tables.PieceCount; ++p)
      for (float x :
        { start(p), std::nextafter(start(p), -1e30f), std::nextafter(start(p), 1e30f) })
        scalars.push_back(x);
    for (int b = 1; b < tables.PieceBins; ++b)
    {
      const float edge = (float(b) - tables.PieceBinMap[1]) / tables.PieceBinMap[0];
      for (float x : { edge, std::nextafter(edge, -1.0f), std::nextafter(edge, 2.0f) })
        scalars.push_back(x);
    }
    int wrong = 0;
    for (float x : scalars)
    {
      // PieceOf in table coordinates, against the float starts the shader compares.
      int truth = 0;
      while (truth + 1 < tables.PieceCount && start(truth + 1) <= x)
        ++truth;
      wrong += shaderPiece(x) == truth ? 0 : 1;
    }
    const std::string name(c.Name);
    Check(wrong == 0, (name + ": scalars whose piece the bins miss").c_str(), wrong, 0);
    Check(tables.PieceSearchSteps <= c.MostSteps, (name + ": halvings after the bin").c_str(),
      tables.PieceSearchSteps, c.MostSteps);
  }
}

//------------------------------------------------------------------------------
// The bounds the guard reads. Volume::LineDeviation bounds how far s strays from the chord
// between two points, at its peak and on average: both are reached exactly by the closed forms
// they are built from (the kink of the trilinear x^2 at a face mid-segment, a tent whose mean
// is half its peak; the parabola of x y along a diagonal, whose mean is two thirds), zero
// along an axis within a cell, infinite across a node that is not finite, and never below the
// largest and the mean gap, measured at 1,000 points, on 4,000 random segments (short and long,
// any direction) through random fields on anisotropic grids. SceneIndex::LastSharpKnot names
// the knot the secant aims at.
void GuardBounds()
{
  const double roundOff = 1e-9;
  // The largest and the mean |s - chord| from `from` along the index direction w for d, at
  // 1,000 points (the mean by the midpoint rule, within 1e-6 of the exact for these forms).
  const double meanRoundOff = 1e-6;
  auto gaps = [](const Volume& v, const glm::dvec3& from, const glm::dvec3& w, double d) {
    const double s0 = v.Sample(from), s1 = v.Sample(from + w * d);
    auto at = [&](
                double f) { return std::abs(v.Sample(from + w * (f * d)) - (s0 + f * (s1 - s0))); };
    double worst = 0.0, sum = 0.0;
    for (int i = 0; i < 1000; ++i)
    {
      worst = std::max(worst, at(i / 1000.0));
      sum += at((i + 0.5) / 1000.0);
    }
    return glm::dvec2(worst, sum / 1000.0);
  };
  auto bounds = [](const Volume& v, const glm::dvec3& from, const glm::dvec3& w, double d) {
    const ChordDeviation b =
      Volume::LineDeviation(v.GetBlock({ 0, 0, 0 }), w, from, from + w * d, d);
    return glm::dvec2(b.Peak(), b.Mean());
  };
  auto bound = [&bounds](const Volume& v, const glm::dvec3& from, const glm::dvec3& w, double d) {
    return bounds(v, from, w, d).x;
  };
  {
    const Volume kink = MakeVolume(glm::ivec3(5, 2, 2), glm::dvec3(0.0), glm::dvec3(1.0),
      [](const glm::dvec3& p) { return p.x * p.x; });
    const glm::dvec3 from(0.5, 0.5, 0.5), w(1.0, 0.0, 0.0);
    const glm::dvec2 g = gaps(kink, from, w, 1.0), b = bounds(kink, from, w, 1.0);
    Check(std::abs(b.x - g.x) < roundOff, "x^2's kink mid-segment: the bound is the gap (0.5)", b.x,
      g.x);
    Check(std::abs(b.y - g.y) < meanRoundOff, "and its mean the mean gap (0.25)", b.y, g.y);
  }
  {
    const Volume saddle = MakeVolume(glm::ivec3(3, 3, 2), glm::dvec3(0.0), glm::dvec3(1.0),
      [](const glm::dvec3& p) { return p.x * p.y; });
    const glm::dvec3 from(0.0, 0.0, 0.5), w(std::sqrt(0.5), std::sqrt(0.5), 0.0);
    const glm::dvec2 g = gaps(saddle, from, w, std::sqrt(2.0)),
                     b = bounds(saddle, from, w, std::sqrt(2.0));
    Check(std::abs(b.x - g.x) < roundOff, "x y along the diagonal: the bound is the gap (0.25)",
      b.x, g.x);
    Check(std::abs(b.y - g.y) < meanRoundOff, "and its mean the mean gap (1/6)", b.y, g.y);
  }
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto field = [&](bool smooth, const glm::ivec3& dims, const glm::dvec3& spacing, bool hole) {
    std::vector<double> values;
    for (int i = 0; i < dims.x * dims.y * dims.z; ++i)
      values.push_back(100.0 * uniform(random));
    if (smooth)
      for (int k = 0, i = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
          for (int l = 0; l < dims.x; ++l, ++i)
            values[i] = 50.0 +
              40.0 * std::sin(0.9 * l * spacing.x + 0.5 * j * spacing.y) *
                std::cos(0.7 * k * spacing.z);
    if (hole)
      values[values.size() / 2] = std::numeric_limits<double>::quiet_NaN();
    Volume v;
    std::string error;
    v.Set(dims, glm::dvec3(0.0), spacing, values, false, &error);
    return v;
  };
  {
    const Volume v = field(false, glm::ivec3(5), glm::dvec3(1.0), false);
    const double b = bound(v, glm::dvec3(1.2, 2.5, 0.7), glm::dvec3(0.0, 0.0, 1.0), 0.25);
    Check(b == 0.0, "random field, along an axis within a cell: no deviation", b, 0.0);
    const Volume holed = field(false, glm::ivec3(5), glm::dvec3(1.0), true);
    const double h = bound(holed, glm::dvec3(1.2, 2.5, 0.7), glm::dvec3(0.6, 0.0, 0.8), 2.0);
    Check(std::isinf(h), "a node that is not finite in the block: no bound", h, 0.0);
  }
  double worst = 0.0, worstMean = 0.0, tightest = 0.0;
  int segments = 0;
  for (int n = 0; n < 40; ++n)
  {
    const glm::ivec3 dims(
      2 + int(4 * uniform(random)), 2 + int(4 * uniform(random)), 2 + int(4 * uniform(random)));
    const glm::dvec3 spacing(
      0.5 + 1.5 * uniform(random), 0.5 + 1.5 * uniform(random), 0.5 + 1.5 * uniform(random));
    const Volume v = field(n % 2 == 0, dims, spacing, false);
    const glm::dvec3 last = glm::dvec3(dims - 1);
    while (segments < 100 * (n + 1))
    {
      const glm::dvec3 from = last * glm::dvec3(uniform(random), uniform(random), uniform(random));
      glm::dvec3 u(uniform(random) - 0.5, uniform(random) - 0.5, uniform(random) - 0.5);
      u /= glm::length(u);
      const glm::dvec3 w = u / spacing; // index units per unit of world length
      const double d = (segments % 2 == 0 ? 0.05 : 2.0) * uniform(random);
      const glm::dvec3 to = from + w * d;
      if (glm::any(glm::lessThan(to, glm::dvec3(0.0))) || glm::any(glm::greaterThan(to, last)))
        continue;
      ++segments;
      const glm::dvec2 g = gaps(v, from, w, d), b = bounds(v, from, w, d);
      worst = std::max(worst, g.x - b.x);
      worstMean = std::max(worstMean, g.y - b.y);
      tightest = std::max(tightest, b.x > 0.0 ? g.x / b.x : 0.0);
    }
  }
  Check(worst <= roundOff, "4,000 random segments: largest gap above the bound", worst, roundOff);
  Check(
    worstMean <= roundOff, "and the largest mean gap above the mean's bound", worstMean, roundOff);
  Check(
    tightest >= 0.5, "and the bound is no more than twice the largest gap on some", tightest, 0.5);

  // The knots of a spike: sharp at its foot, peak and end; LastSharpKnot names the last of
  // them at or below each piece's start.
  const Volume ramp = MakeVolume(
    glm::ivec3(8, 2, 2), glm::dvec3(0.0), glm::dvec3(1.0), [](const glm::dvec3& p) { return p.x; });
  const TransferFunction spike = MakeTransfer(
    { { 0.0, 0.0 }, { 3.0, 0.0 }, { 3.05, 0.9 }, { 3.1, 0.0 }, { 5.0, 0.0 }, { 6.0, 0.1 } },
    { { 0.0, glm::dvec3(1.0) } });
  SceneIndex index;
  index.Build(ramp, spike);
  int wrong = 0;
  const std::vector<TransferFunction::Piece>& pieces = spike.GetPieces();
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    double expected = -std::numeric_limits<double>::infinity();
    for (double knot : { 3.0, 3.05, 3.1 })
      expected = pieces[p].X >= knot && p > 0 ? knot : expected;
    wrong += index.LastSharpKnot(int(p)) == expected ? 0 : 1;
  }
  Check(wrong == 0 && index.SharpKnotsThrough(int(pieces.size()) - 1) == 3,
    "a spike's three sharp knots, the last at or below each piece", wrong, 0);
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string which = argc > 1 ? argv[1] : "";
  if (which == "closed-forms")
    ClosedForms();
  else if (which == "convergence")
    Convergence();
  else if (which == "reference")
    Reference();
  else if (which == "hard-cases")
    HardCases();
  else if (which == "hostile")
    Hostile();
  else if (which == "pixel-rays")
    PixelRays();
  else if (which == "piece-bins")
    PieceBins();
  else if (which == "guard-bounds")
    GuardBounds();
  else
  {
    std::fprintf(stderr,
      "usage: %s closed-forms|convergence|reference|hard-cases|hostile|pixel-rays|piece-bins|"
      "guard-bounds\n",
      argv[0]);
    return 2;
  }
  std::printf("%d failed\n", Failures);
  return Failures == 0 ? 0 : 1;
}
