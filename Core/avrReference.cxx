// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The reference integrator: right to a stated bound, for judging the others.
//
// Along a ray the trilinear field is a cubic in t inside each cell, and the transfer functions
// are linear in s between their breakpoints. Splitting the ray at cell faces and at the roots of
// s(t) = breakpoint leaves pieces on which the integrand is analytic. Each piece is integrated
// with Gauss-Legendre panels, bisected until a panel and its two halves agree to the piece's
// share of the tolerance, and until the panel keeps the identity int tau T = 1 - exp(-int tau),
// which fails where a panel is optically thick and both it and its halves miss the thin
// layer in front that emits the light. Inside a panel T(x) comes from integrating the
// polynomial that interpolates tau at the panel's own nodes, so the inner integral costs no
// extra samples.
// With nearest reconstruction the pieces are constant and the integral is exact.
#include "avrIntegrator.h"

#include "avrConstants.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace avr
{
namespace
{
constexpr int PanelOrder = 16; // Gauss-Legendre nodes per panel: exact to degree 31
// Bisections of a piece before its panels are taken as they are: down to 2^-50 of a piece, a
// layer of optical depth 1 even where tau is 1e15 per cell.
constexpr int MaxPanelDepth = 50;
constexpr int BisectionSteps = 200;
// What a panel's sums in double resolve, per unit transmittance: a panel within it is
// accepted whatever the tolerance its depth leaves it (halved with each bisection, it falls
// below round-off past a depth of about 30).
constexpr double PanelRoundOff = 1e-15;
// Pieces shorter than this fraction of the ray are dropped (faces met at one point).
constexpr double PieceRoundOff = 1e-13;
// The cubic of a cell is fitted to samples at these interior fractions of its piece, so that
// every sample comes from the cell itself (a face belongs to two cells).
constexpr double FitFirst = 0.125;
constexpr double FitSpacing = 0.25;

struct PanelRule
{
  std::array<double, PanelOrder> X;                           // nodes on [0, 1]
  std::array<double, PanelOrder> W;                           // weights on [0, 1]
  std::array<std::array<double, PanelOrder>, PanelOrder> Cum; // int_0^X[k] of node j's basis
};

PanelRule MakePanelRule()
{
  PanelRule r;
  const int n = PanelOrder;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
  {
    // Newton's method on the Legendre polynomial P_n, from the Chebyshev-like first guess.
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it)
    {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k)
      {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16)
      {
        break;
      }
    }
    r.X[i] = 0.5 * (1.0 - x);
    r.W[i] = 1.0 / ((1.0 - x * x) * dp * dp);
  }
  auto basis = [&r](int j, double y) {
    double v = 1.0;
    for (int i = 0; i < PanelOrder; ++i)
    {
      if (i != j)
      {
        v *= (y - r.X[i]) / (r.X[j] - r.X[i]);
      }
    }
    return v;
  };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      // The basis polynomial has degree n - 1: the same rule on [0, X[k]] is exact.
      double sum = 0.0;
      for (int m = 0; m < n; ++m)
      {
        sum += r.W[m] * basis(j, r.X[k] * r.X[m]);
      }
      r.Cum[k][j] = r.X[k] * sum;
    }
  }
  return r;
}

const PanelRule& GetPanelRule()
{
  static const PanelRule rule = MakePanelRule();
  return rule;
}

// s(t) on one cell's piece [Ta, Tb] as a cubic in v = (u - FitFirst) / FitSpacing, u the
// fraction of the piece.
struct CellCubic
{
  double Ta, Tb;
  double C[4];
  double V(double t) const
  {
    return ((t - this->Ta) / (this->Tb - this->Ta) - FitFirst) / FitSpacing;
  }
  double T(double v) const
  {
    return this->Ta + (this->Tb - this->Ta) * (FitFirst + FitSpacing * v);
  }
  double S(double v) const
  {
    return ((this->C[3] * v + this->C[2]) * v + this->C[1]) * v + this->C[0];
  }
};

// Newton's forward differences at v = 0, 1, 2, 3 turned into monomial coefficients.
void FitCubic(const double y[4], double c[4])
{
  const double d1 = y[1] - y[0];
  const double d2 = y[2] - 2.0 * y[1] + y[0];
  const double d3 = y[3] - 3.0 * y[2] + 3.0 * y[1] - y[0];
  c[0] = y[0];
  c[1] = d1 - 0.5 * d2 + d3 / 3.0;
  c[2] = 0.5 * d2 - 0.5 * d3;
  c[3] = d3 / 6.0;
}

// Where s(v) = level on [v0, v1], given the monotone pieces' ends.
void AddCrossings(const CellCubic& cubic, const std::vector<double>& ends,
  const std::vector<double>& levels, std::vector<double>& roots)
{
  for (size_t e = 1; e < ends.size(); ++e)
  {
    const double va = ends[e - 1], vb = ends[e];
    const double sa = cubic.S(va), sb = cubic.S(vb);
    const double lo = std::min(sa, sb), hi = std::max(sa, sb);
    for (auto it = std::upper_bound(levels.begin(), levels.end(), lo);
         it != levels.end() && *it < hi; ++it)
    {
      double a = va, b = vb;
      const bool rising = sb > sa;
      for (int i = 0; i < BisectionSteps && b - a > 1e-15 * (1.0 + std::abs(a)); ++i)
      {
        const double m = 0.5 * (a + b);
        ((cubic.S(m) < *it) == rising ? a : b) = m;
      }
      roots.push_back(0.5 * (a + b));
    }
  }
}

// Monotone pieces of the cubic on [v0, v1]: split at the roots of s'(v).
std::vector<double> MonotoneEnds(const CellCubic& cubic, double v0, double v1)
{
  std::vector<double> ends{ v0 };
  const double a = 3.0 * cubic.C[3], b = 2.0 * cubic.C[2], c = cubic.C[1];
  double r[2];
  int count = 0;
  const double scale = std::abs(a) + std::abs(b) + std::abs(c);
  if (std::abs(a) > 1e-14 * scale)
  {
    const double disc = b * b - 4.0 * a * c;
    if (disc > 0.0)
    {
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      r[count++] = q / a;
      if (q != 0.0)
      {
        r[count++] = c / q;
      }
    }
  }
  else if (std::abs(b) > 1e-14 * scale)
  {
    r[count++] = -c / b;
  }
  std::sort(r, r + count);
  for (int i = 0; i < count; ++i)
  {
    if (r[i] > v0 && r[i] < v1)
    {
      ends.push_back(r[i]);
    }
  }
  ends.push_back(v1);
  return ends;
}

// A panel's integrals per unit transmittance at its start: Tau = int tau, Light = int C tau
// exp(-int_p^x tau) dx, and Absorbed = int tau exp(-int_p^x tau) dx, whose exact value is
// 1 - exp(-Tau).
struct Panel
{
  double Tau;
  glm::dvec3 Light;
  double Absorbed;
  glm::dvec3 FrontColor; // C at the panel's first node

  // How far the rule misses the identity of Absorbed.
  double Defect() const { return std::abs(this->Absorbed + std::expm1(-this->Tau)); }
};

Panel Combine(const Panel& left, const Panel& right)
{
  const double through = std::exp(-left.Tau);
  return Panel{ left.Tau + right.Tau, left.Light + through * right.Light,
    left.Absorbed + through * right.Absorbed, left.FrontColor };
}

Panel IntegratePanel(
  const TransferFunction& transfer, const CellCubic& cubic, double p, double q, int& evaluations)
{
  const PanelRule& rule = GetPanelRule();
  const double len = q - p;
  double tau[PanelOrder];
  glm::dvec3 color[PanelOrder];
  for (int k = 0; k < PanelOrder; ++k)
  {
    const double s = cubic.S(cubic.V(p + len * rule.X[k]));
    tau[k] = transfer.Tau(s);
    color[k] = transfer.Color(s);
  }
  evaluations += PanelOrder;
  Panel panel{ 0.0, glm::dvec3(0.0), 0.0, color[0] };
  for (int k = 0; k < PanelOrder; ++k)
  {
    double cum = 0.0;
    for (int j = 0; j < PanelOrder; ++j)
    {
      cum += rule.Cum[k][j] * tau[j];
    }
    const double absorbed = rule.W[k] * tau[k] * std::exp(-len * std::max(cum, 0.0));
    panel.Tau += rule.W[k] * tau[k];
    panel.Light += absorbed * color[k];
    panel.Absorbed += absorbed;
  }
  panel.Tau *= len;
  panel.Light *= len;
  panel.Absorbed *= len;
  return panel;
}

// A panel taken as it is, at the depth or step limit: where it still misses the identity of
// Absorbed it is optically thick beyond resolving, and its light is what its front colour
// emits.
Panel Settled(Panel panel, double Tp, double tolerance)
{
  if (panel.Defect() * Tp > tolerance)
  {
    panel.Absorbed = -std::expm1(-panel.Tau);
    panel.Light = panel.Absorbed * panel.FrontColor;
  }
  return panel;
}

// Bisects [p, q] until coarse and fine agree to tolerance, and fine keeps the identity of
// Absorbed (in light reaching the eye, given the transmittance Tp at p).
Panel RefinePanel(const TransferFunction& transfer, const CellCubic& cubic, double p, double q,
  const Panel& coarse, double Tp, double tolerance, int depth, int maxSteps, RayResult& result)
{
  tolerance = std::max(tolerance, Tp * PanelRoundOff);
  if (result.Steps >= maxSteps)
  {
    result.Truncated = true;
    return Settled(coarse, Tp, tolerance);
  }
  ++result.Steps;
  const double m = 0.5 * (p + q);
  const Panel left = IntegratePanel(transfer, cubic, p, m, result.Evaluations);
  const Panel right = IntegratePanel(transfer, cubic, m, q, result.Evaluations);
  const Panel fine = Combine(left, right);
  const glm::dvec3 dl = glm::abs(fine.Light - coarse.Light);
  const double error = Tp *
    std::max(std::max(std::abs(fine.Tau - coarse.Tau), fine.Defect()),
      std::max(dl.x, std::max(dl.y, dl.z)));
  if (error <= tolerance || depth >= MaxPanelDepth)
  {
    result.ErrorEstimate += error;
    return Settled(fine, Tp, tolerance);
  }
  ++result.Rejections;
  const Panel l =
    RefinePanel(transfer, cubic, p, m, left, Tp, 0.5 * tolerance, depth + 1, maxSteps, result);
  const Panel r = RefinePanel(transfer, cubic, m, q, right, Tp * std::exp(-l.Tau), 0.5 * tolerance,
    depth + 1, maxSteps, result);
  return Combine(l, r);
}

// Parameters in (ray.T0, ray.T1) where the ray crosses a grid plane: cell faces for trilinear
// reconstruction, the planes halfway between points for nearest.
std::vector<double> CellFaces(const Volume& field, const Ray& ray)
{
  std::vector<double> faces{ ray.T0, ray.T1 };
  const double offset = field.GetNearest() ? 0.5 : 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double d = ray.IndexDirection[k];
    if (d == 0.0 || field.GetDimensions()[k] == 1)
    {
      continue;
    }
    const double g0 = ray.IndexAt(ray.T0)[k], g1 = ray.IndexAt(ray.T1)[k];
    const double lo = std::min(g0, g1), hi = std::max(g0, g1);
    for (double plane = std::floor(lo - offset) + 1.0 + offset; plane < hi; plane += 1.0)
    {
      faces.push_back((plane - ray.IndexOrigin[k]) / d);
    }
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

} // namespace

//------------------------------------------------------------------------------
RayResult IntegrateReference(const Scene& scene, const Ray& ray, const Settings& settings)
{
  RayResult result;
  const Volume& field = *scene.Field;
  const TransferFunction& transfer = *scene.Transfer;
  const double L = ray.Length();
  const double stopT = settings.ReferenceTolerance * AVR_TERMINATION_FRACTION;
  const double tolerancePerLength =
    settings.ReferenceTolerance * (1.0 - AVR_TERMINATION_FRACTION) / L;
  const std::vector<double> faces = CellFaces(field, ray);
  double T = 1.0;
  glm::dvec3 color(0.0);
  size_t i = 1;
  for (; i < faces.size() && T >= stopT; ++i)
  {
    const double ta = faces[i - 1], tb = faces[i];
    if (tb - ta <= PieceRoundOff * L)
    {
      continue;
    }
    if (field.GetNearest())
    {
      // A constant piece: int C tau T = C T (1 - exp(-tau len)) exactly.
      const Sample s = scene.Evaluate(ray, 0.5 * (ta + tb));
      ++result.Evaluations;
      ++result.Steps;
      const double transmit = std::exp(-s.Tau * (tb - ta));
      color += T * (1.0 - transmit) * s.Color;
      T *= transmit;
      continue;
    }
    CellCubic cubic{ ta, tb, { 0.0, 0.0, 0.0, 0.0 } };
    double y[4];
    bool defined = true;
    for (int k = 0; k < 4; ++k)
    {
      y[k] = field.Sample(ray.IndexAt(cubic.T(k)));
      defined = defined && !std::isnan(y[k]);
    }
    result.Evaluations += 4;
    if (!defined)
    {
      continue; // a cell touching non-finite data is transparent
    }
    FitCubic(y, cubic.C);
    const double v0 = cubic.V(ta), v1 = cubic.V(tb);
    std::vector<double> cuts = MonotoneEnds(cubic, v0, v1);
    std::vector<double> roots;
    AddCrossings(cubic, cuts, transfer.GetBreakpoints(), roots);
    cuts = { v0, v1 };
    cuts.insert(cuts.end(), roots.begin(), roots.end());
    std::sort(cuts.begin(), cuts.end());
    for (size_t c = 1; c < cuts.size(); ++c)
    {
      const double p = cubic.T(cuts[c - 1]), q = cubic.T(cuts[c]);
      if (q - p <= PieceRoundOff * L)
      {
        continue;
      }
      const Panel coarse = IntegratePanel(transfer, cubic, p, q, result.Evaluations);
      const Panel piece = RefinePanel(transfer, cubic, p, q, coarse, T,
        tolerancePerLength * (q - p), 0, settings.MaxStepsPerRay, result);
      color += T * piece.Light;
      T *= std::exp(-piece.Tau);
    }
  }
  if (i < faces.size())
  {
    result.ErrorEstimate += T; // the light left behind by early termination
  }
  result.Rgba = glm::dvec4(color, 1.0 - T);
  return result;
}

} // namespace avr
