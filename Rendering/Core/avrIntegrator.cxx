// Riemann and adaptive Simpson integration of the volume rendering integral.
//
// The adaptive integrator follows the slides' iterative scheme (halve h on failure, double it
// after two successes in a row, h in [h_min, h_max]; the inner integral of tau first, then the
// outer integral of C tau T over the inner step). The error controls differ only in Control.
// The GPU mapper's GLSL is this algorithm, function by function and in the same order:
// Rendering/Shaders/avrRiemann.glsl and avrAdaptive.glsl. A fix here is owed there. Where the
// C++ loops over nodes, pairs or quarters, the GLSL writes the calls out (llvmpipe counts
// every loop iteration against a limit), and it keeps two float-only differences: its own
// round-off constant, and a block lookup of at most two blocks per axis.
#include "avrIntegrator.h"

#include "avrConstants.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace avr
{
namespace
{
// Relative length below which the end of an interval counts as reached (double round-off of
// sums of halved steps).
constexpr double StepRoundOff = 1e-9;

// How the error of a step is judged and corrected: the two error controls differ only here.
struct Control
{
  double InnerSlope;  // tolerance per unit length for the inner integral
  double OuterSlope;  // tolerance per unit length for the outer integral
  bool WeightInner;   // judge the inner error by its effect on the light: T(a) * E
  bool SignedReturn;  // add the signed Richardson term (D - S) / 15, not |D - S| / 15
  bool Guard;         // refuse steps whose samples may hide a transfer-function feature, cut
                      // steps at the breakpoints they cross, skip empty blocks
  bool SharedNodes;   // T at the outer nodes from the step's own tau samples
  double MinStep;     // h_min: halving clamps here first
  double Floor;       // the smallest step: accepted whatever its error
};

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

// The step after a rejection of h: half of it, clamped first at h_min, then at the floor. A
// step within round-off of h_min counts as at h_min, as step ends snap to cuts and exits.
double halvedStep(const Control& control, double h, double roundOff)
{
  const double clamp = h > control.MinStep + roundOff ? control.MinStep : control.Floor;
  return std::max(0.5 * h, clamp);
}

Control MakeControl(const Settings& settings, double rayLength)
{
  Control c;
  c.MinStep = settings.MinStep;
  if (settings.Control == ErrorControl::Paper)
  {
    // The slides halve and double epsilon with h; tying it to h says the same and stays
    // bounded where h is clamped at h_max.
    c.InnerSlope = c.OuterSlope = settings.Tolerance / settings.InitialStep;
    c.WeightInner = false;
    c.SignedReturn = false;
    c.Guard = false;
    c.SharedNodes = false;
    c.Floor = settings.MinStep; // the slides: a step below h_min is a success
  }
  else
  {
    // A per-ray budget: steps of total length L may spend what the termination leaves of
    // epsilon, in proportion to their length, with the safety factor on the estimates.
    const double slope =
      AVR_BUDGET_SAFETY * settings.Tolerance * (1.0 - AVR_TERMINATION_FRACTION) / rayLength;
    c.InnerSlope = AVR_INNER_SHARE * slope;
    c.OuterSlope = (1.0 - AVR_INNER_SHARE) * slope;
    c.WeightInner = true;
    c.SignedReturn = true;
    c.Guard = true;
    c.SharedNodes = true;
    // Where a step at h_min still fails, the promise of epsilon needs a smaller one.
    c.Floor = settings.MinStep / AVR_BELOW_MIN_STEP;
  }
  return c;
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

// Integral over the first third-spacing [x0, x0 + q] of the parabola through (x0, f0),
// (x0 + q, f1), (x0 + 2q, f2).
double parabolaFirstPanel(double f0, double f1, double f2, double q)
{
  return q * (5.0 * f0 + 8.0 * f1 - f2) / 12.0;
}

double richardson(double d, double s, bool signedReturn)
{
  const double e = (d - s) / AVR_RICHARDSON;
  return d + (signedReturn ? e : std::abs(e));
}

glm::dvec3 richardson(const glm::dvec3& d, const glm::dvec3& s, bool signedReturn)
{
  const glm::dvec3 e = (d - s) / AVR_RICHARDSON;
  return d + (signedReturn ? e : glm::abs(e));
}

void evaluateNodes(const Scene& scene, const Ray& ray, double a, double h, StepNodes& n, int& evaluations)
{
  for (int i = 0; i < 5; ++i)
  {
    if (!(n.Known & (1 << i)))
    {
      n.Node[i] = scene.Evaluate(ray, a + 0.25 * h * i);
      ++evaluations;
    }
  }
  n.Known = 31;
}

// After a rejection the left half's nodes 0, 2, 4 are the old nodes 0, 1, 2 (when h halved).
void halveNodes(StepNodes& n, bool exactHalf)
{
  if (exactHalf)
  {
    n.Node[4] = n.Node[2];
    n.Node[2] = n.Node[1];
    n.Known = 1 | 4 | 16;
  }
  else
  {
    n.Known = 1;
  }
}

// After an accepted step its end is the next step's start.
void advanceNodes(StepNodes& n)
{
  n.Node[0] = n.Node[4];
  n.Known = 1;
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

// The guard for the two samples u, v that are a quarter step apart: between them the slope
// bound lets s leave their values by at most reach / 2 (the block range bounds it
// absolutely). A breakpoint in that reach is unseen, and so is one the two samples straddle
// where s could turn back: by the time the guard runs, such a straddle is a crossing at a
// step end (see firstCrossing), trusted only where s is monotone between the samples.
bool pairRefuses(const TransferFunction& transfer, const BlockRange& block, double reach,
  double u, double v)
{
  double lo = block.MinScalar, hi = block.MaxScalar;
  double seenLo = std::min(u, v), seenHi = std::max(u, v);
  if (std::isnan(u) || std::isnan(v))
  {
    // The field is undefined at a sample: only the block range holds, nothing is seen.
    seenLo = std::numeric_limits<double>::infinity();
    seenHi = -seenLo;
  }
  else if (std::isfinite(reach))
  {
    lo = std::max(lo, 0.5 * (u + v - reach));
    hi = std::min(hi, 0.5 * (u + v + reach));
  }
  return transfer.HasUnseenBreakpoint(lo, hi, seenLo, seenHi) ||
    ((lo < seenLo || hi > seenHi) && transfer.HasBreakpointIn(seenLo, seenHi));
}

// The guard: could s(t) on [a, a + h] meet a transfer-function breakpoint that the samples do
// not show? Each pair of neighbouring samples is asked (pairRefuses), with the slope bound of
// the blocks the step crosses.
bool guardRefuses(const Scene& scene, const Ray& ray, double a, double h, const StepNodes& n)
{
  const glm::dvec3 g0 = ray.IndexAt(a);
  const glm::dvec3 g1 = ray.IndexAt(a + h);
  const BlockRange block = scene.Field->GetRange(glm::min(g0, g1), glm::max(g0, g1));
  const double reach = block.MaxSlope * 0.25 * h;
  for (int i = 0; i < 4; ++i)
  {
    if (pairRefuses(*scene.Transfer, block, reach, n.Node[i].Scalar, n.Node[i + 1].Scalar))
    {
      return true;
    }
  }
  return false;
}

// Where quarter i of the step [a, a + h], between samples u and v, shows s crossing a
// breakpoint first past a + snap (by linear interpolation between u and v); a + h if it
// shows none there or the crossing is within snap of the step's end.
double quarterCrossing(const TransferFunction& transfer, double a, double h, double snap, int i,
  double u, double v)
{
  if (std::isnan(u) || std::isnan(v) || u == v)
  {
    return a + h;
  }
  const double q = 0.25 * h;
  // The first breakpoint the ray meets past a + snap: past the level s has there, by the same
  // interpolation, where that is in this quarter; past u in the others.
  const double past = u + (v - u) * std::max(snap / q - i, 0.0);
  const bool rising = v > u;
  const double level = rising ? transfer.BreakpointAbove(past) : transfer.BreakpointBelow(past);
  const double t = a + q * (i + (level - u) / (v - u));
  // Rounding can put t back on a.
  return (rising ? level < v : level > v) && t > a + snap && t < a + h - snap ? t : a + h;
}

// The first place in (a, a + h) where the samples show s crossing a transfer-function
// breakpoint; a + h if there is none. Crossings within AVR_CROSSING_SNAP of the step, or within
// round-off, of an end are on that end: a jump of nearest reconstruction would otherwise be cut
// at ever closer estimates, down to steps that no longer advance t.
double firstCrossing(const Scene& scene, double a, double h, double roundOff, const StepNodes& n)
{
  const double snap = std::max(AVR_CROSSING_SNAP * h, roundOff);
  for (int i = 0; i < 4; ++i)
  {
    const double t =
      quarterCrossing(*scene.Transfer, a, h, snap, i, n.Node[i].Scalar, n.Node[i + 1].Scalar);
    if (t < a + h)
    {
      return t;
    }
  }
  return a + h;
}

// Empty-space skipping: if the block the ray is in at t has zero opacity over its whole scalar
// range, returns where the ray leaves that block; otherwise returns t.
double emptyBlockExit(const Scene& scene, const Ray& ray, double t)
{
  const Volume& field = *scene.Field;
  const glm::dvec3 g = ray.IndexAt(t);
  const glm::dvec3 d = ray.IndexDirection;
  const double size = AVR_BLOCK_CELLS;
  glm::ivec3 b;
  for (int k = 0; k < 3; ++k)
  {
    // On a block face, the block ahead is the one the ray enters.
    const double c = g[k] / size;
    b[k] = d[k] < 0.0 ? static_cast<int>(std::ceil(c)) - 1 : static_cast<int>(std::floor(c));
    b[k] = std::min(std::max(b[k], 0), field.GetBlockCount()[k] - 1);
  }
  const BlockRange& range = field.GetBlock(b);
  if (scene.Transfer->MaxOpacity(range.MinScalar, range.MaxScalar) > 0.0)
  {
    return t;
  }
  double exit = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    if (d[k] != 0.0)
    {
      const double face = (d[k] > 0.0 ? b[k] + 1 : b[k]) * size;
      exit = std::min(exit, t + (face - g[k]) / d[k]);
    }
  }
  return std::max(exit, t);
}

// T at the five nodes of [a, a + h] from T(a) = Ta.
void transmittanceAtNodes(const Scene& scene, const Ray& ray, const Control& control, double a,
  double h, const StepNodes& n, double Ta, double T[5], int& evaluations)
{
  const double t0 = n.Node[0].Tau, t1 = n.Node[1].Tau, t2 = n.Node[2].Tau, t3 = n.Node[3].Tau,
               t4 = n.Node[4].Tau;
  T[0] = Ta;
  if (control.SharedNodes)
  {
    // The parabolas through the step's own samples: no new evaluations.
    const double q = 0.25 * h;
    T[1] = Ta * std::exp(-std::max(parabolaFirstPanel(t0, t1, t2, q), 0.0));
    T[2] = Ta * std::exp(-simpson(t0, t1, t2, 0.5 * h));
    T[3] = T[2] * std::exp(-std::max(parabolaFirstPanel(t2, t3, t4, q), 0.0));
    T[4] = T[2] * std::exp(-simpson(t2, t3, t4, 0.5 * h));
  }
  else
  {
    // The slides: a non-adaptive Simpson rule of tau from a to each node, which needs tau at
    // two more points.
    const double m1 = scene.Evaluate(ray, a + 0.125 * h).Tau;
    const double m3 = scene.Evaluate(ray, a + 0.375 * h).Tau;
    evaluations += 2;
    T[1] = Ta * std::exp(-simpson(t0, m1, t1, 0.25 * h));
    T[2] = Ta * std::exp(-simpson(t0, t1, t2, 0.5 * h));
    T[3] = Ta * std::exp(-simpson(t0, m3, t3, 0.75 * h));
    T[4] = Ta * std::exp(-simpson(t0, t2, t4, h));
  }
}

// The outer integral of C tau T over the inner step [a, a + H], with T(a) = Ta, in sub-steps
// of its own adaptive size hOut. The inner step's nodes serve its first sub-step when that
// covers the whole inner step.
void outerIntegral(const Scene& scene, const Ray& ray, const Settings& settings,
  const Control& control, double roundOff, double a, double H, double Ta, const StepNodes& inner,
  double& hOut, int& outerSuccesses, glm::dvec3& color, RayResult& result)
{
  const double b = a + H;
  // A step at the floor passes; the margin is the one the step ends snap with.
  const double floor = control.Floor + roundOff;
  StepNodes n = inner;
  if (H > hOut + roundOff)
  {
    n.Known = 1; // the first sub-step is shorter than the inner step: only its start is shared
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
    transmittanceAtNodes(scene, ray, control, x, g, n, Tx, T, result.Evaluations);
    glm::dvec3 f[5];
    for (int i = 0; i < 5; ++i)
    {
      f[i] = n.Node[i].Color * (n.Node[i].Tau * T[i]);
    }
    const glm::dvec3 D = simpson(f[0], f[1], f[2], 0.5 * g) + simpson(f[2], f[3], f[4], 0.5 * g);
    const glm::dvec3 S = simpson(f[0], f[2], f[4], g);
    const glm::dvec3 e = glm::abs(D - S) / AVR_RICHARDSON;
    const double E = std::max(e.x, std::max(e.y, e.z));
    // The inner step passed the guard and its cuts: its sub-steps need neither.
    if (g > floor && E > control.OuterSlope * g)
    {
      ++result.Rejections;
      hOut = halvedStep(control, g, roundOff);
      halveNodes(n, hOut == 0.5 * g);
      outerSuccesses = 0;
      continue;
    }
    color += richardson(D, S, control.SignedReturn);
    result.ErrorEstimate += E;
    Tx = T[4];
    x += g;
    advanceNodes(n);
    growAfterSuccess(outerSuccesses, hOut, settings.MaxStep);
  }
}

} // namespace

//------------------------------------------------------------------------------
const char* MethodName(Method method)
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
const char* ErrorControlName(ErrorControl control)
{
  return control == ErrorControl::Budget ? "Budget" : "Paper";
}

//------------------------------------------------------------------------------
const char* PlacementName(RiemannPlacement placement)
{
  return placement == RiemannPlacement::Midpoint ? "Midpoint" : "Stock";
}

//------------------------------------------------------------------------------
Settings InWorldLengths(Settings s, double voxel)
{
  s.InitialStep *= voxel;
  s.MinStep *= voxel;
  s.MaxStep *= voxel;
  s.RiemannStep *= voxel;
  return s;
}

//------------------------------------------------------------------------------
std::string Validate(const Settings& s)
{
  std::ostringstream why;
  auto positive = [&why](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v))
    {
      why << name << " must be positive and finite (got " << v << "). ";
    }
  };
  positive("Tolerance", s.Tolerance);
  positive("InitialStep", s.InitialStep);
  positive("MinStep", s.MinStep);
  positive("MaxStep", s.MaxStep);
  positive("RiemannStep", s.RiemannStep);
  positive("ReferenceTolerance", s.ReferenceTolerance);
  if (why.tellp() == 0)
  {
    if (s.MinStep > s.MaxStep)
    {
      why << "MinStep (" << s.MinStep << ") exceeds MaxStep (" << s.MaxStep << "). ";
    }
    else if (s.InitialStep < s.MinStep || s.InitialStep > s.MaxStep)
    {
      why << "InitialStep (" << s.InitialStep << ") lies outside [MinStep, MaxStep] = ["
          << s.MinStep << ", " << s.MaxStep << "]. ";
    }
  }
  if (s.MaxStepsPerRay < 1)
  {
    why << "MaxStepsPerRay must be at least 1 (got " << s.MaxStepsPerRay << "). ";
  }
  std::string text = why.str();
  if (!text.empty())
  {
    text.pop_back();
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
  const long count = stock ? std::max(1L, static_cast<long>(std::floor(L / h * (1.0 + StepRoundOff))))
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
RayResult IntegrateAdaptive(const Scene& scene, const Ray& ray, const Settings& settings)
{
  RayResult result;
  const double L = ray.Length();
  const Control control = MakeControl(settings, L);
  const bool coupled = settings.IntegrationMethod == Method::Coupled;
  const double stopT = settings.Tolerance * AVR_TERMINATION_FRACTION;
  const double roundOff = StepRoundOff * L;
  // A step at the floor passes; the margin is the one the step ends snap with.
  const double floor = control.Floor + roundOff;

  double t = ray.T0;
  double T = 1.0;
  glm::dvec3 color(0.0);
  double hInner = std::min(settings.InitialStep, L);
  double hOuter = hInner;
  int innerSuccesses = 1; // as the slides: the first success already doubles
  int outerSuccesses = 1;
  double cutEnd = ray.T1; // where the current step must end: a breakpoint crossing ahead
  StepNodes n;
  while (ray.T1 - t > roundOff && T >= stopT)
  {
    if (result.Steps >= settings.MaxStepsPerRay)
    {
      result.Truncated = true;
      break;
    }
    ++result.Steps;
    if (control.Guard)
    {
      const double skipTo = emptyBlockExit(scene, ray, t);
      if (skipTo > t)
      {
        t = std::min(skipTo, ray.T1);
        n.Known = 0;
        cutEnd = ray.T1;
        continue;
      }
    }
    const double h = (cutEnd - t <= hInner + roundOff) ? cutEnd - t : hInner;

    // Inner integral: the first step from t whose error passes.
    evaluateNodes(scene, ray, t, h, n, result.Evaluations);
    if (control.Guard)
    {
      const double crossing = firstCrossing(scene, t, h, roundOff, n);
      if (crossing < t + h)
      {
        cutEnd = crossing; // try again up to the kink; the step size itself stays
        n.Known = 1;
        continue;
      }
    }
    const double D = simpson(n.Node[0].Tau, n.Node[1].Tau, n.Node[2].Tau, 0.5 * h) +
      simpson(n.Node[2].Tau, n.Node[3].Tau, n.Node[4].Tau, 0.5 * h);
    const double S = simpson(n.Node[0].Tau, n.Node[2].Tau, n.Node[4].Tau, h);
    const double E = std::abs(D - S) / AVR_RICHARDSON;
    const double weight = control.WeightInner ? T : 1.0;
    if (h > floor &&
      (weight * E > control.InnerSlope * h || (control.Guard && guardRefuses(scene, ray, t, h, n))))
    {
      ++result.Rejections;
      hInner = halvedStep(control, h, roundOff);
      halveNodes(n, hInner == 0.5 * h);
      innerSuccesses = 0;
      continue;
    }
    const double innerIntegral = std::max(richardson(D, S, control.SignedReturn), 0.0);
    result.ErrorEstimate += T * E;

    // Outer integral over the accepted inner step; nothing to add where tau vanishes.
    if (!allTauZero(n))
    {
      if (coupled)
      {
        hOuter = h;
        outerSuccesses = 1;
      }
      outerIntegral(
        scene, ray, settings, control, roundOff, t, h, T, n, hOuter, outerSuccesses, color, result);
    }
    T *= std::exp(-innerIntegral);
    t += h;
    advanceNodes(n);
    cutEnd = ray.T1;
    growAfterSuccess(innerSuccesses, hInner, settings.MaxStep);
  }
  if (ray.T1 - t > roundOff)
  {
    result.ErrorEstimate += T; // the light left behind by early termination
  }
  result.Rgba = glm::dvec4(color, 1.0 - T);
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
      return IntegrateAdaptive(scene, ray, settings);
  }
}

} // namespace avr
