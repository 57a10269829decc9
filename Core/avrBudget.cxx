// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The budget error control: adaptive integration of the volume rendering integral that keeps
// the error of every ray below its tolerance at the cost of what the scene holds.
//
// A step [a, a + h] is evaluated at its ends and its middle. Between two neighbouring samples
// s is taken to run linearly, and the transfer functions are integrated over that scalar run
// exactly (pre-integration: TransferFunction::SegmentMeans), so that a thin feature of the
// transfer functions that s crosses between samples is neither missed nor refined. The step's
// two segments against its one segment estimate the error (the rule is second order, as
// trilinear data along a ray is at the scale of a cell), and so do the two segments on either
// side of its start, where that is larger: a kink of s near a sample is seen by one of the
// two. The ray has a budget: what the estimates may spend grows with the length travelled and
// with the opacity gathered, and since the estimates are signed, errors of opposite signs
// cancel as they do along a ray.
// Where s may reach a sharp knot that no sample shows, within the bounds the blocks give on
// how far it may leave the chord between samples and on its slope, the step is charged what
// may hide there; where two samples straddle a sharp knot, what their segment may be off by
// (as attenuation weights its colour, and as s leaves the chord), or, across too many pieces
// to look through, the step is shortened to where the chord crosses the knot; where s may
// stray past an onset or a colour knot unseen, the step is charged what it may light there.
// A step with an optically thick segment is halved. Empty blocks are skipped; nearest
// reconstruction is integrated cell by cell, exactly.
//
// The GPU mapper's GLSL is this algorithm, function by function and in the same order:
// Rendering/Shaders/avrBudget.glsl. A fix here is owed there.
#include "avrIntegrator.h"

#include "avrConstants.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace avr
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();
// The bounds of blocks not read: none.
const BlockRange Unbounded{ -Infinity, Infinity, Infinity, glm::dvec3(Infinity), Infinity };

// What a segment of the ray absorbs and emits per unit transmittance at its start, from the
// means of tau and C tau over its scalar run.
struct Segment
{
  double Tau;          // mean tau
  glm::dvec3 Emission; // mean C tau
  double Depth;        // optical depth
  double Absorbed;     // 1 - exp(-Depth)
  glm::dvec3 Emitted;  // premultiplied colour
};

// The share of a colour gradient along a segment of optical depth x that attenuation within
// it moves from the mean: exact for constant tau and linear C, -x^2 / 12 for thin segments,
// -1/2 (the front colour) for opaque ones.
double gradientWeight(double x, double absorbed)
{
  if (x < 1e-2)
  {
    return x * x * (-1.0 / 12 + x * (1.0 / 24 - x / 80));
  }
  return absorbed / x - (1.0 - absorbed) - 0.5 * absorbed;
}

// The segment from sample p to sample q, length apart, along which s runs linearly.
Segment segment(const TransferFunction& transfer, const TransferFunction::Point& p,
  const TransferFunction::Point& q, double length)
{
  Segment g{ 0.0, glm::dvec3(0.0), 0.0, 0.0, glm::dvec3(0.0) };
  transfer.SegmentMeans(p, q, g.Tau, g.Emission);
  g.Depth = g.Tau * length;
  if (g.Tau > 0.0)
  {
    g.Absorbed = -std::expm1(-g.Depth);
    // The tau-weighted mean colour, moved towards the front by attenuation.
    g.Emitted = glm::clamp(
      g.Absorbed * (g.Emission / g.Tau) + gradientWeight(g.Depth, g.Absorbed) * (q.Color - p.Color),
      glm::dvec3(0.0), glm::dvec3(g.Absorbed));
  }
  return g;
}

// Two neighbouring segments, of lengths d1 and d2, as one.
Segment combined(const Segment& first, const Segment& second, double d1, double d2)
{
  Segment g;
  g.Tau = (d1 * first.Tau + d2 * second.Tau) / (d1 + d2);
  g.Emission = (d1 * first.Emission + d2 * second.Emission) / (d1 + d2);
  g.Depth = first.Depth + second.Depth;
  g.Absorbed = 1.0 - (1.0 - first.Absorbed) * (1.0 - second.Absorbed);
  g.Emitted = first.Emitted + (1.0 - first.Absorbed) * second.Emitted;
  return g;
}

// The signed error of two neighbouring segments, p to q and q to r (lengths d1 and d2, \p two
// their combined()), from the one segment p to r against them (per unit transmittance at p).
struct Estimate
{
  double Depth;
  glm::dvec3 Emitted;

  double Magnitude() const
  {
    const glm::dvec3 e = glm::abs(this->Emitted);
    return std::abs(this->Depth) + std::max(e.x, std::max(e.y, e.z));
  }
};

Estimate estimate(const TransferFunction& transfer, const Segment& first, const Segment& second,
  const Segment& two, const TransferFunction::Point& p, const TransferFunction::Point& q,
  const TransferFunction::Point& r, double d1, double d2)
{
  // Where s runs one way the one segment's means are the two's weighted by their runs, and
  // the difference of depths is a product of differences: computed so, it keeps its digits in
  // float as in double (the GLSL's decisions then follow the C++'s). Its absorption follows
  // from the two segments' to first order in that difference.
  const double run1 = q.Scalar - p.Scalar, run2 = r.Scalar - q.Scalar;
  double tau, gap; // the one segment's mean tau, and its depth less the two segments'
  glm::dvec3 emission;
  if (std::abs(run1 + run2) > AVR_ONE_WAY * std::max(std::abs(run1), std::abs(run2)))
  {
    tau = (run1 * first.Tau + run2 * second.Tau) / (run1 + run2);
    emission = (run1 * first.Emission + run2 * second.Emission) / (run1 + run2);
    // (d1 + d2) tau - d1 tau1 - d2 tau2, written so that equal halves take one product.
    gap = (d1 * (run1 - run2) + (d2 - d1) * run1) * (first.Tau - second.Tau) / (run1 + run2);
  }
  else
  {
    transfer.SegmentMeans(p, r, tau, emission);
    gap = tau * (d1 + d2) - two.Depth;
  }
  const double depth = two.Depth + gap;
  const double absorbed = std::min(std::max(1.0 - (1.0 - two.Absorbed) * (1.0 - gap), 0.0), 1.0);
  // Premultiplied: no channel above the absorption (a mean of tau that cancelled to nearly
  // nothing would otherwise divide the emission's round-off into a colour).
  const glm::dvec3 emitted = tau > 0.0 ? glm::clamp(absorbed * (emission / tau) +
                                             gradientWeight(depth, absorbed) * (r.Color - p.Color),
                                           glm::dvec3(0.0), glm::dvec3(absorbed))
                                       : glm::dvec3(0.0);
  return Estimate{ -gap / AVR_SEGMENT_RICHARDSON,
    (two.Emitted - emitted) / AVR_SEGMENT_RICHARDSON };
}

// A step: its two segments, them combined, the larger of their optical depths, and its
// signed error (per unit transmittance at its start).
struct Step
{
  Segment First;
  Segment Second;
  Segment Value;
  double Thickest;
  Estimate Error;
};

Step evaluateStep(const TransferFunction& transfer, const TransferFunction::Point& a,
  const TransferFunction::Point& m, const TransferFunction::Point& b, double h)
{
  Step step;
  step.First = segment(transfer, a, m, 0.5 * h);
  step.Second = segment(transfer, m, b, 0.5 * h);
  step.Value = combined(step.First, step.Second, 0.5 * h, 0.5 * h);
  step.Thickest = std::max(step.First.Depth, step.Second.Depth);
  step.Error = estimate(transfer, step.First, step.Second, step.Value, a, m, b, 0.5 * h, 0.5 * h);
  return step;
}

// What the ray has spent of its budget: the signed sums of its steps' estimates, which
// cancel along a ray as its errors do, and a share of their magnitudes, since estimates are
// not exact; what may hide from the samples is spent whole.
struct Spending
{
  double Magnitudes = 0.0;
  double Depth = 0.0;
  glm::dvec3 Emitted{ 0.0 };
  double Hidden = 0.0;

  double Total() const
  {
    const glm::dvec3 e = glm::abs(this->Emitted);
    return AVR_MAGNITUDE_SHARE * this->Magnitudes + this->Hidden + std::abs(this->Depth) +
      std::max(e.x, std::max(e.y, e.z));
  }

  // The spending with a step of transmittance T at its start added.
  Spending With(const Step& step, double T, double hidden) const
  {
    Spending s = *this;
    s.Magnitudes += T * step.Error.Magnitude();
    s.Depth += T * step.Error.Depth;
    s.Emitted += T * step.Error.Emitted;
    s.Hidden += T * hidden;
    return s;
  }
};

// What the ray may have spent at t, where its transmittance is T: the budget, earned in part
// with the length travelled (a share of the whole dataset's ray length, so that bricks
// composited in depth order add up to one budget: each brick's spending is scaled by the
// transmittance in front of it) and in part with the opacity gathered.
double earned(double budget, const Ray& ray, double t, double T)
{
  return budget *
    (AVR_LENGTH_SHARE * (t - ray.T0) / ray.BudgetLength + (1.0 - AVR_LENGTH_SHARE) * (1.0 - T));
}

// The blocks the index box [lo, hi] overlaps, as the GLSL reads them: at most two per axis (a
// wider box bounds nothing), the union of their bounds, and whether one holds a sharp knot.
struct StepBlocks
{
  BlockRange Range;
  bool Sharp;
};

StepBlocks stepBlocks(const Scene& scene, const glm::dvec3& lo, const glm::dvec3& hi)
{
  const glm::ivec3 last = scene.Field->GetBlockCount() - 1;
  auto blockOf = [](const glm::dvec3& g) {
    const glm::dvec3 c = g / double(AVR_BLOCK_CELLS);
    return glm::ivec3(FloorOf(c.x), FloorOf(c.y), FloorOf(c.z));
  };
  glm::ivec3 b0 = blockOf(lo);
  glm::ivec3 b1 = blockOf(hi);
  if (glm::any(glm::greaterThan(b1 - b0, glm::ivec3(1))))
  {
    return StepBlocks{ Unbounded, true };
  }
  b0 = glm::clamp(b0, glm::ivec3(0), last);
  b1 = glm::clamp(b1, glm::ivec3(0), last);
  StepBlocks blocks{ BlockRange{ Infinity, -Infinity, 0.0, glm::dvec3(0.0), 0.0 }, false };
  for (int z = b0.z; z <= b1.z; ++z)
  {
    for (int y = b0.y; y <= b1.y; ++y)
    {
      for (int x = b0.x; x <= b1.x; ++x)
      {
        const BlockRange& b = scene.Field->GetBlock({ x, y, z });
        blocks.Range.MinScalar = std::min(blocks.Range.MinScalar, b.MinScalar);
        blocks.Range.MaxScalar = std::max(blocks.Range.MaxScalar, b.MaxScalar);
        blocks.Range.MaxSlope = std::max(blocks.Range.MaxSlope, b.MaxSlope);
        blocks.Range.MaxKink = glm::max(blocks.Range.MaxKink, b.MaxKink);
        blocks.Range.MaxCross = std::max(blocks.Range.MaxCross, b.MaxCross);
        blocks.Sharp = blocks.Sharp || scene.Index->GetBlockKind({ x, y, z }) == AVR_BLOCK_SHARP;
      }
    }
  }
  return blocks;
}

// True if a sharp (onset, colour) knot lies between the scalars lo and hi, of the pieces
// loPiece and hiPiece.
bool sharpKnotIn(const Scene& scene, double lo, double hi, int loPiece, int hiPiece)
{
  return lo < hi &&
    scene.Index->SharpKnotsThrough(hiPiece) != scene.Index->SharpKnotsThrough(loPiece);
}

bool onsetKnotIn(const Scene& scene, double lo, double hi, int loPiece, int hiPiece)
{
  return lo < hi &&
    scene.Index->OnsetKnotsThrough(hiPiece) != scene.Index->OnsetKnotsThrough(loPiece);
}

bool colorKnotIn(const Scene& scene, double lo, double hi, int loPiece, int hiPiece)
{
  return lo < hi &&
    scene.Index->ColorKnotsThrough(hiPiece) != scene.Index->ColorKnotsThrough(loPiece);
}

// How far the colour at the scalar s, of the piece \p piece, lies from the line through the
// colours of the samples low and high (their piece's line where their scalars are one): the
// largest channel. Over the samples' run the segment integrates the colour exactly; past it
// the estimate extrapolates that line.
double colorBend(const TransferFunction& transfer, const TransferFunction::Point& low,
  const TransferFunction::Point& high, double s, int piece)
{
  const double run = high.Scalar - low.Scalar;
  const glm::dvec3 slope =
    run > 0.0 ? (high.Color - low.Color) / run : transfer.GetPieces()[high.Piece].ColorSlope;
  const glm::dvec3 bend =
    glm::abs(transfer.ColorOnPiece(piece, s) - high.Color - slope * (s - high.Scalar));
  return std::max(bend.x, std::max(bend.y, bend.z));
}

// Whether the knot at the start of \p piece is sharp (none past the last piece).
bool sharpKnotAt(const Scene& scene, int piece)
{
  return piece > 0 && piece < static_cast<int>(scene.Transfer->GetPieces().size()) &&
    scene.Index->SharpKnotsThrough(piece) != scene.Index->SharpKnotsThrough(piece - 1);
}

// Whether \p piece is sharp: both of its ends are sharp knots.
bool sharpPiece(const Scene& scene, int piece)
{
  return sharpKnotAt(scene, piece) && sharpKnotAt(scene, piece + 1);
}

// The steepest slopes of tau and of the colour over the scalars [lo, hi] (of the pieces loPiece
// and hiPiece), the colour's range there, and the span of the sharp pieces within it (those
// between sharp knots, both of whose ends are sharp): from lo where its piece may be sharp,
// else from the first sharp knot above it; likewise to hi (an empty span, First > Last, where
// no sharp knot lies there). Measured: ended at the last sharp knot below hi even where hi's
// piece is sharp, the span left half a spike's run across its peak out of the straddle's
// charge; charged, the spike, the alpha = 1 band and MostlyEmpty take 4-7% more evaluations.
struct RunSlopes
{
  double Tau;
  double Color;
  double ColorRange;
  double First;
  double Last;
};

RunSlopes runSlopesOf(const Scene& scene, double lo, double hi, int loPiece, int hiPiece)
{
  const std::vector<TransferFunction::Piece>& pieces = scene.Transfer->GetPieces();
  const glm::dvec3 colorLo = scene.Transfer->ColorOnPiece(loPiece, lo);
  const glm::dvec3 colorHi = scene.Transfer->ColorOnPiece(hiPiece, hi);
  glm::dvec3 least = glm::min(colorLo, colorHi), most = glm::max(colorLo, colorHi);
  double steepest = pieces[loPiece].TauSlope;
  glm::dvec3 steepestColor = glm::abs(pieces[loPiece].ColorSlope);
  double first = sharpPiece(scene, loPiece) ? lo : Infinity;
  double last = sharpPiece(scene, hiPiece) ? hi : -Infinity;
  for (int piece = loPiece + 1; piece <= hiPiece; ++piece)
  {
    const TransferFunction::Piece& p = pieces[piece];
    steepest = std::max(steepest, p.TauSlope);
    steepestColor = glm::max(steepestColor, glm::abs(p.ColorSlope));
    least = glm::min(least, p.Color);
    most = glm::max(most, p.Color);
    if (sharpKnotAt(scene, piece))
    {
      first = std::min(first, p.X);
      last = std::max(last, p.X);
    }
  }
  const glm::dvec3 range = most - least;
  return RunSlopes{ steepest, std::max(steepestColor.x, std::max(steepestColor.y, steepestColor.z)),
    std::max(range.x, std::max(range.y, range.z)), first, last };
}

// What a segment may be off by, per unit transmittance and length (a tau), where s leaves its
// chord by \p deviation on the run's sharp pieces, over the share \p share of its length: tau
// and the colour differ from theirs on the chord by at most their steepest slopes times how
// far s lies from it, on average over that share no farther than the deviation's peak or its
// mean over the whole chord, whichever is less; tau by no more than the most tau there
// (\p reached), the colour by no more than its range; tau's share by no more than
// \p tauChange either (a bound found otherwise, or infinity).
double offChordTau(const RunSlopes& run, const ChordDeviation& deviation, double share,
  double reached, double tauChange)
{
  const double distance = std::min(share * deviation.Peak(), deviation.Mean());
  return std::min(std::min(share * reached, run.Tau * distance), tauChange) +
    reached * std::min(share * run.ColorRange, run.Color * distance);
}

// What a segment, d long and of optical depth \p depth, from the sample low to the sample high
// (by scalar) across a sharp knot may be off by, per unit transmittance and per unit length (a
// tau), where s strays no farther than \p deviation from the chord, within a run of s whose
// slopes are \p run's:
// - Along the chord its means are exact; only the weighting of its colour by attenuation is
//   not, as light comes from the front where tau is front-loaded. Its emission is a mean of
//   the colour over the run weighted by tau exp(-optical depth so far), the segment's a mean
//   weighted by tau alone, moved by the gradient term. The weights differ by at most
//   f(depth) = integral over [0, depth] of |exp(-x) - absorbed / depth| <= depth^2 / 4 (and 2),
//   so the weighting is off by half the colour's range times that, and by the gradient term
//   (measured: uncharged, 13 of 3,000 random scenes seen along an axis, where the chord's
//   bound is nought within cells, missed epsilon, by up to 4.9 times).
// - Off the chord, over the share of the run that its sharp pieces span (offChordTau);
//   elsewhere s keeps to pieces that are not sharp, as between samples that straddle nothing
//   (measured: without the colour's share, a colour edge crossed by a step where s strayed
//   far from the chord missed epsilon = 0.001 by 1.09 times).
double straddleTau(double d, double depth, const ChordDeviation& deviation, double reached,
  const RunSlopes& run, const TransferFunction::Point& low, const TransferFunction::Point& high)
{
  const glm::dvec3 change = glm::abs(high.Color - low.Color);
  const double weighting = 0.5 * run.ColorRange * std::min(0.25 * depth * depth, 2.0) +
    std::abs(gradientWeight(depth, -std::expm1(-depth))) *
      std::max(change.x, std::max(change.y, change.z));
  const double stretch =
    std::min(1.0, (run.Last - run.First + 2.0 * deviation.Peak()) / (high.Scalar - low.Scalar));
  return weighting / d + offChordTau(run, deviation, stretch, reached, Infinity);
}

// What s may do between the neighbouring samples u and v, a distance d apart at the index points gu
// and gv, beyond what they show, and the tau it may reach there above theirs. Near sharp knots
// (only in blocks marked so) the blocks bound how far s may stray: no farther from the chord than
// Volume::LineDeviation, and |s(t) - u| + |s(t) - v| <= MaxSlope d between them. Where they
// straddle a sharp knot, what their segment may be off by is charged too (straddleTau), or, where
// their run holds too many pieces to look through, the answer is infinity (the step is shortened).
// Near onset knots, gentle by definition, s is taken to stray beyond the samples as far as the
// step's samples vary (\p variation), within the slope bound (measured: within the chord's bound
// instead, the heads' smooth preset took 20% fewer evaluations, but a random scene's kink of s that
// the estimates miss, which those charges had kept steps short across, then missed epsilon = 0.001
// by 1.4 times), and the tau it may reach there counts whether it lies beyond the knot or past a
// knot the samples straddle. Beyond a sharp knot tau may fall as well as rise: the samples' tau is
// what may then go missing. Past a colour knot, within AVR_COLOR_REACH of that reach, the colour
// may leave the line the samples show while tau does not change: what it emits off that line, at
// the most tau there, is counted too.
double beyond(const TransferFunction& transfer, double hidden, double from, double to,
  int fromPiece, int toPiece, double seen)
{
  return from < to ? std::max(hidden, transfer.MaxTau(from, to, fromPiece, toPiece) - seen)
                   : hidden;
}

double hiddenTau(const Scene& scene, const StepBlocks& blocks, const glm::dvec3& direction,
  double d, double depth, double variation, const TransferFunction::Point& u, const glm::dvec3& gu,
  const TransferFunction::Point& v, const glm::dvec3& gv)
{
  if (u.Piece < 0 || v.Piece < 0)
  {
    // Undefined data at one sample (transparent there): where the defined cells end between
    // them is unknown, and what the other sample's tau lights there too.
    return std::max(u.Tau, v.Tau);
  }
  if (!scene.Index->HasSharpKnots() && !scene.Index->HasOnsetKnots() &&
    !scene.Index->HasColorKnots())
  {
    return 0.0; // no knot for s to stray past (the GLSL compiles the rest out: AVR_KNOTS)
  }
  const TransferFunction::Point& low = u.Scalar < v.Scalar ? u : v;
  const TransferFunction::Point& high = u.Scalar < v.Scalar ? v : u;
  const bool straddles =
    blocks.Sharp && sharpKnotIn(scene, low.Scalar, high.Scalar, low.Piece, high.Piece);
  const BlockRange& block = blocks.Range;
  const double reach = block.MaxSlope * d;
  const double reachLo = std::max(block.MinScalar, 0.5 * (u.Scalar + v.Scalar - reach));
  const double reachHi = std::min(block.MaxScalar, 0.5 * (u.Scalar + v.Scalar + reach));
  if (!straddles && reachLo >= low.Scalar && reachHi <= high.Scalar)
  {
    return 0.0; // s cannot leave what the samples show
  }
  const double seen = std::max(u.Tau, v.Tau);
  double hidden = 0.0;
  // The pieces of the scalars s may reach, found once for the tests below (the samples'
  // pieces are the hints).
  const TransferFunction& transfer = *scene.Transfer;
  const double below = std::max(reachLo, low.Scalar - variation);
  const double above = std::min(reachHi, high.Scalar + variation);
  const int belowPiece = transfer.PieceOf(below, low.Piece);
  const int abovePiece = transfer.PieceOf(above, high.Piece);
  // How far below and above the samples' scalars s is taken to reach unseen: a range each
  // side, whose largest tau is looked up once.
  double from = low.Scalar;
  int fromPiece = low.Piece;
  double to = high.Scalar;
  int toPiece = high.Piece;
  double offChord = 0.0; // what the pair's segment may be off by, per unit length
  if (blocks.Sharp)
  {
    // Where s may stray near sharp knots: within the chord's bound too.
    const ChordDeviation deviation = Volume::LineDeviation(block, direction, gu, gv, d);
    const double lo = std::max(reachLo, low.Scalar - deviation.Peak());
    const double hi = std::min(reachHi, high.Scalar + deviation.Peak());
    const int loPiece = transfer.PieceOf(lo, low.Piece);
    const int hiPiece = transfer.PieceOf(hi, high.Piece);
    const bool under = sharpKnotIn(scene, lo, low.Scalar, loPiece, low.Piece);
    const bool over = sharpKnotIn(scene, high.Scalar, hi, high.Piece, hiPiece);
    // Where the samples straddle a sharp knot, what their segment may be off by; elsewhere,
    // where s bends at a cell face between them, the estimates, which compare the chords
    // through the step's samples, need not see it: on sharp pieces what it may change is
    // charged; its bend within cells they see, as a smooth s's (measured: a spike seen along an
    // axis, tau steep on the run, s bent at a face in the second pair: its segment 0.0023 too
    // thick, the estimates 7e-5; the ray missed epsilon = 0.001 by 1.36 times; two of 8,000
    // random scenes never run before missed by 1.3 and 1.08 times; charged, the spike and
    // ch2Band take 9% more evaluations, MostlyEmpty 15%, the alpha = 1 band 20%). A run of more
    // than one piece holds a sharp one only where it holds a sharp knot. Where the run holds
    // more than AVR_STRADDLE_PIECES pieces past the first, too many to look through, a
    // straddling pair's step is shortened, and a bent pair's charge is the most tau there,
    // which bounds both shares. (Testing first whether a bent pair is charged at all decides
    // the same and saves nothing on the CPU; in the GLSL it cost 1-5%.)
    if (straddles || deviation.Kinks > 0.0)
    {
      const double reached = transfer.MaxTau(lo, hi, loPiece, hiPiece);
      if (hiPiece - loPiece > AVR_STRADDLE_PIECES)
      {
        if (straddles)
        {
          return Infinity;
        }
        offChord = under || over ? 2.0 * reached : 0.0;
      }
      else
      {
        const RunSlopes run = runSlopesOf(scene, lo, hi, loPiece, hiPiece);
        if (straddles)
        {
          offChord = straddleTau(d, depth, deviation, reached, run, low, high);
        }
        else if (run.First <= run.Last)
        {
          // On one piece tau is monotone in s: s off the chord by at most K changes the
          // integral of tau over the pair by at most 2 K |tau(hi) - tau(lo)| over the run of
          // the samples' s, per unit length (less than the steepest slope's bound where tau is
          // convex in s, as up to an alpha = 1 band).
          const double tauChange = loPiece == hiPiece && high.Scalar > low.Scalar
            ? 2.0 * deviation.Kinks *
              std::abs(transfer.TauOnPiece(hiPiece, hi) - transfer.TauOnPiece(loPiece, lo)) /
              (high.Scalar - low.Scalar)
            : Infinity;
          offChord =
            offChordTau(run, ChordDeviation{ 0.0, deviation.Kinks }, 1.0, reached, tauChange);
        }
      }
    }
    if (under)
    {
      from = lo;
      fromPiece = loPiece;
    }
    if (over)
    {
      to = hi;
      toPiece = hiPiece;
    }
    // Across such a knot tau may also fall, to nothing: what the samples' tau would absorb
    // of the light from behind may get through (measured: an alpha = 1 band whose far edge
    // s reached between samples inside it, 0.006 over epsilon = 0.005).
    if (under || over)
    {
      hidden = seen;
    }
  }
  // The onset's reach (below, above) lies within the slope bound's (reachLo, reachHi): it
  // widens a range only where no sharp knot did (the GLSL compiles this out where no onset
  // knot lies in the data's range: AVR_ONSET_KNOTS).
  if (onsetKnotIn(scene, below, above, belowPiece, abovePiece))
  {
    if (below < from)
    {
      from = below;
      fromPiece = belowPiece;
    }
    if (above > to)
    {
      to = above;
      toPiece = abovePiece;
    }
  }
  // Measured: s crossing a colour function's first node between samples that all lay below
  // it, in a saturated opacity, missed epsilon = 0.001 by 4.5 times. Without colour knots
  // there is nothing to look for (the GLSL compiles this out: AVR_COLOR_KNOTS).
  if (scene.Index->HasColorKnots())
  {
    const double colorBelow = std::max(reachLo, low.Scalar - AVR_COLOR_REACH * variation);
    const double colorAbove = std::min(reachHi, high.Scalar + AVR_COLOR_REACH * variation);
    const int colorBelowPiece = transfer.PieceOf(colorBelow, low.Piece);
    const int colorAbovePiece = transfer.PieceOf(colorAbove, high.Piece);
    if (colorKnotIn(scene, colorBelow, colorAbove, colorBelowPiece, colorAbovePiece))
    {
      const double bend = std::max(colorBend(transfer, low, high, colorBelow, colorBelowPiece),
        colorBend(transfer, low, high, colorAbove, colorAbovePiece));
      hidden = std::max(
        hidden, transfer.MaxTau(colorBelow, colorAbove, colorBelowPiece, colorAbovePiece) * bend);
    }
  }
  hidden = beyond(transfer, hidden, from, low.Scalar, fromPiece, low.Piece, seen);
  return offChord + beyond(transfer, hidden, high.Scalar, to, high.Piece, toPiece, seen);
}

// The light the samples of the step [t, t + h] may hide, per unit transmittance: what s may
// reach unseen between each pair of neighbouring samples, over the pair's length.
double hiddenLight(const Scene& scene, const Ray& ray, double t, double h, const Step& step,
  const TransferFunction::Point& a, const TransferFunction::Point& m,
  const TransferFunction::Point& b)
{
  // How far s strays beyond samples, estimated from how they differ: their first and second
  // differences (measured: the second alone let 0.2% of the rays through anisotropic
  // Marschner-Lobb miss faint peaks by up to 0.003 at epsilon = 1e-4).
  const double variation = std::max(std::abs(a.Scalar - 2.0 * m.Scalar + b.Scalar),
    std::max(std::abs(m.Scalar - a.Scalar), std::abs(b.Scalar - m.Scalar)));
  const bool undefined = a.Piece < 0 || m.Piece < 0 || b.Piece < 0;
  // The samples with the least and the largest scalar.
  const TransferFunction::Point& low =
    a.Scalar < m.Scalar ? (a.Scalar < b.Scalar ? a : b) : (m.Scalar < b.Scalar ? m : b);
  const TransferFunction::Point& high =
    a.Scalar > m.Scalar ? (a.Scalar > b.Scalar ? a : b) : (m.Scalar > b.Scalar ? m : b);
  // The blocks' bounds, and the samples' index points for them, are read only where a block
  // of the step may hold a sharp knot.
  glm::dvec3 g0(0.0), gm(0.0), g1(0.0);
  StepBlocks blocks{ Unbounded, false };
  if (scene.Index->HasSharpKnots())
  {
    g0 = ray.IndexAt(t);
    gm = ray.IndexAt(t + 0.5 * h);
    g1 = ray.IndexAt(t + h);
    blocks = stepBlocks(scene, glm::min(g0, g1), glm::max(g0, g1));
  }
  // The colour's reach lies within the onset's.
  const double below = low.Scalar - variation;
  const double above = high.Scalar + variation;
  const int belowPiece = scene.Transfer->PieceOf(below, low.Piece);
  const int abovePiece = scene.Transfer->PieceOf(above, high.Piece);
  // Near sharp knots s keeps within the chord's bound of the samples' run, which holds each
  // pair's (their lengths are the step's halves, the cell faces they cross the step's at most):
  // where no sharp knot lies there either, nor does it lie within a sharp piece, no pair
  // straddles one, may reach one unseen or bend on a sharp piece. (It decides nothing the
  // pairs' tests would not: the GLSL leaves it out, as on llvmpipe its code cost the sharp
  // scenes' frames 2-4% more than it saved; on the CPU it saves 1-9%.)
  bool sharpReach = blocks.Sharp;
  if (sharpReach && !undefined)
  {
    const double deviation =
      Volume::LineDeviation(blocks.Range, ray.IndexDirection, g0, g1, 0.5 * h).Peak();
    const double lo =
      std::min(low.Scalar, std::max(blocks.Range.MinScalar, low.Scalar - deviation));
    const double hi =
      std::max(high.Scalar, std::min(blocks.Range.MaxScalar, high.Scalar + deviation));
    const int loPiece = scene.Transfer->PieceOf(lo, low.Piece);
    const int hiPiece = scene.Transfer->PieceOf(hi, high.Piece);
    sharpReach = sharpKnotIn(scene, lo, hi, loPiece, hiPiece) ||
      (loPiece == hiPiece && sharpPiece(scene, loPiece));
  }
  if (!undefined && !sharpReach && !onsetKnotIn(scene, below, above, belowPiece, abovePiece) &&
    !colorKnotIn(scene, below, above, belowPiece, abovePiece))
  {
    return 0.0;
  }
  const double d = 0.5 * h;
  return d *
    std::max(
      hiddenTau(scene, blocks, ray.IndexDirection, d, step.First.Depth, variation, a, g0, m, gm),
      hiddenTau(scene, blocks, ray.IndexDirection, d, step.Second.Depth, variation, m, gm, b, g1));
}

// The step from t to half the floor short of where the chord between the first pair of the
// step's samples that straddles a sharp knot (an infinite hiddenTau) crosses it, where that
// is less than half the step: the knot is then approached in one step, not by halvings, and
// the floor step after it straddles the knot midway. Half the step where the pair straddles
// more than one knot.
double crossingStep(const Scene& scene, double hs, double floorStep,
  const TransferFunction::Point& a, const TransferFunction::Point& m,
  const TransferFunction::Point& b)
{
  auto straddles = [&scene](const TransferFunction::Point& u, const TransferFunction::Point& v) {
    return u.Piece >= 0 && v.Piece >= 0 &&
      scene.Index->SharpKnotsThrough(u.Piece) != scene.Index->SharpKnotsThrough(v.Piece);
  };
  const bool first = straddles(a, m);
  const TransferFunction::Point& u = first ? a : m;
  const TransferFunction::Point& v = first ? m : b;
  const int lowPiece = std::min(u.Piece, v.Piece), highPiece = std::max(u.Piece, v.Piece);
  if ((!first && !straddles(m, b)) ||
    scene.Index->SharpKnotsThrough(highPiece) - scene.Index->SharpKnotsThrough(lowPiece) != 1)
  {
    return 0.5 * hs;
  }
  const double crossing = (first ? 0.0 : 0.5 * hs) +
    0.5 * hs * (scene.Index->LastSharpKnot(highPiece) - u.Scalar) / (v.Scalar - u.Scalar);
  const double to = std::max(crossing - 0.5 * floorStep, floorStep);
  return to < 0.5 * hs ? to : 0.5 * hs;
}

// Empty-space skipping: if the block the ray is in at t has zero opacity over its whole scalar
// range, returns where the ray leaves that block; otherwise returns t.
double emptyBlockExit(const Scene& scene, const Ray& ray, double t)
{
  const glm::dvec3 g = ray.IndexAt(t);
  const glm::dvec3 d = ray.IndexDirection;
  const double size = AVR_BLOCK_CELLS;
  glm::ivec3 b;
  for (int k = 0; k < 3; ++k)
  {
    // On a block face, the block ahead is the one the ray enters.
    const double c = g[k] / size;
    b[k] = static_cast<int>(d[k] < 0.0 ? -FloorOf(-c) - 1.0 : FloorOf(c));
    b[k] = std::min(std::max(b[k], 0), scene.Field->GetBlockCount()[k] - 1);
  }
  if (scene.Index->GetBlockKind(b) != AVR_BLOCK_EMPTY)
  {
    return t;
  }
  double exit = Infinity;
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

// Where the ray, at t, next crosses the boundary between two points' cells of nearest
// reconstruction (the planes halfway between points), or leaves the volume.
double nextCellBoundary(const Volume& field, const Ray& ray, double t)
{
  const glm::dvec3 g = ray.IndexAt(t);
  double next = ray.T1;
  for (int k = 0; k < 3; ++k)
  {
    const double d = ray.IndexDirection[k];
    if (d == 0.0 || field.GetDimensions()[k] == 1)
    {
      continue;
    }
    const double plane = d > 0.0 ? FloorOf(g[k] + 0.5) + 0.5 : -FloorOf(0.5 - g[k]) - 0.5;
    next = std::min(next, t + (plane - g[k]) / d);
  }
  return next;
}

// Nearest reconstruction: s is constant on each cell a ray crosses, and so is the integrand:
// each piece is integrated exactly, in one evaluation.
RayResult integrateCells(const Scene& scene, const Ray& ray, const Settings& settings)
{
  RayResult result;
  const double stopT = settings.Tolerance * AVR_TERMINATION_FRACTION;
  const double roundOff = StepRoundOff * ray.Length();
  double t = ray.T0, T = 1.0;
  glm::dvec3 color(0.0);
  while (ray.T1 - t > roundOff && T >= stopT)
  {
    if (result.Steps >= settings.MaxStepsPerRay)
    {
      result.Truncated = true;
      break;
    }
    ++result.Steps;
    const double skipTo = emptyBlockExit(scene, ray, t);
    if (skipTo > t)
    {
      t = std::min(skipTo, ray.T1);
      continue;
    }
    // A boundary within round-off ahead is the one t stands on.
    const double end = std::max(nextCellBoundary(*scene.Field, ray, t), t + roundOff);
    const double length = std::min(end, ray.T1) - t;
    const Sample s = scene.Evaluate(ray, t + 0.5 * length);
    ++result.Evaluations;
    const double absorbed = -std::expm1(-s.Tau * length);
    color += T * absorbed * s.Color;
    T *= 1.0 - absorbed;
    t += length;
  }
  if (ray.T1 - t > roundOff)
  {
    result.ErrorEstimate = T; // the light left behind by early termination
  }
  result.Rgba = glm::dvec4(color, 1.0 - T);
  return result;
}
} // namespace

//------------------------------------------------------------------------------
RayResult IntegrateBudget(const Scene& scene, const Ray& ray, const Settings& settings)
{
  if (scene.Field->GetNearest())
  {
    return integrateCells(scene, ray, settings);
  }
  RayResult result;
  const TransferFunction& transfer = *scene.Transfer;
  const double L = ray.Length();
  const double stopT = settings.Tolerance * AVR_TERMINATION_FRACTION;
  const double roundOff = StepRoundOff * L;
  const double budget = AVR_BUDGET_SAFETY * settings.Tolerance * (1.0 - AVR_TERMINATION_FRACTION);
  // A step at the floor passes. The floor follows the tolerance as the rule's error does, the
  // square of the step.
  const double floorStep = settings.MinStep / AVR_BELOW_MIN_STEP *
    std::min(1.0, std::sqrt(settings.Tolerance / AVR_FLOOR_TOLERANCE));
  // The last sample's piece is the next one's hint: most samples lie in their neighbour's.
  int lastPiece = -1;
  auto sample = [&](double x) {
    ++result.Evaluations;
    const TransferFunction::Point p = transfer.At(scene.Field->Sample(ray.IndexAt(x)), lastPiece);
    lastPiece = p.Piece;
    return p;
  };

  // Samples at most AVR_SAMPLE_CELLS cells apart along the axis the ray crosses fastest: the
  // reconstruction's features are a cell wide, and what falls between samples farther apart
  // no estimate sees.
  const glm::dvec3 cells = glm::abs(ray.IndexDirection);
  const double maxStep = std::min(
    settings.MaxStep, 2.0 * AVR_SAMPLE_CELLS / std::max(cells.x, std::max(cells.y, cells.z)));
  double t = ray.T0, T = 1.0;
  glm::dvec3 color(0.0);
  double h = std::min(std::min(settings.InitialStep, maxStep), L);
  Spending spent;
  double overrun = 0.0; // what steps at the floor cost beyond the budget
  TransferFunction::Point a, m, b;
  bool haveA = false, haveB = false;
  // The last step's middle sample and its second segment, up to a: the window across a.
  TransferFunction::Point lastMiddle;
  Segment lastSecond{};
  double lastHalf = 0.0;
  bool haveLast = false;
  bool clear = true;    // the last step absorbed nothing: the block ahead may be empty
  bool refused = false; // the last step tried was refused
  while (ray.T1 - t > roundOff && T >= stopT)
  {
    if (result.Steps >= settings.MaxStepsPerRay)
    {
      result.Truncated = true;
      break;
    }
    ++result.Steps;
    // Empty blocks are skipped in a loop of their own, each skip counted as a step, so that a
    // skip costs its few instructions and not a whole step's (in the GLSL, which runs a step's
    // every branch).
    bool stop = false;
    double skipTo = clear ? emptyBlockExit(scene, ray, t) : t;
    while (skipTo > t)
    {
      t = std::min(skipTo, ray.T1);
      haveA = haveB = haveLast = false;
      if (!(ray.T1 - t > roundOff))
      {
        stop = true;
        break;
      }
      if (result.Steps >= settings.MaxStepsPerRay)
      {
        result.Truncated = true;
        stop = true;
        break;
      }
      ++result.Steps;
      skipTo = emptyBlockExit(scene, ray, t);
    }
    if (stop)
    {
      break;
    }
    const bool last = ray.T1 - t <= h + roundOff;
    const double hs = last ? ray.T1 - t : h;
    // The step's ends that are not known (a at the start and after a skip, b but after a
    // halving): one evaluation written out, run twice only where both are missing.
    while (!haveA || !haveB)
    {
      const TransferFunction::Point p = sample(haveA ? t + hs : t);
      if (haveA)
      {
        b = p;
        haveB = true;
      }
      else
      {
        a = p;
        haveA = true;
      }
    }
    m = sample(t + 0.5 * hs);
    Step step = evaluateStep(transfer, a, m, b, hs);
    // A kink of s (a cell face) near a sample is a bend that the two segments on either side
    // of it see and the step's two halves may not: the window from the last step's middle to
    // this one's, across a, is estimated too (from segments already integrated), and the
    // larger of the two estimates charged. Measured on 12,000 random scenes: without it, two
    // rays where tau changes fast at a kink missed epsilon = 0.001 by 1.45 times; with it, and
    // AVR_BUDGET_SAFETY raised from 0.5 to 1 for its price, none did, and the benchmark's
    // scenes took 1.6% fewer evaluations in all.
    if (haveLast)
    {
      const Estimate window = estimate(transfer, lastSecond, step.First,
        combined(lastSecond, step.First, lastHalf, 0.5 * hs), lastMiddle, a, m, lastHalf, 0.5 * hs);
      if (window.Magnitude() > step.Error.Magnitude())
      {
        step.Error = window;
      }
    }
    const double hidden = hiddenLight(scene, ray, t, hs, step, a, m, b);
    const double endT = T * (1.0 - step.Value.Absorbed);
    const double allowed = earned(budget, ray, t + hs, endT);
    // A step at the floor passes, the ray's last, snapped to its end, within round-off of it.
    const double passAt = floorStep * (1.0 + AVR_STEP_SLACK) + (last ? roundOff : 0.0);
    if (hs > passAt &&
      (step.Thickest > AVR_MAX_SEGMENT_DEPTH || std::isinf(hidden) ||
        spent.With(step, T, hidden).Total() > allowed))
    {
      ++result.Rejections;
      // Halved (the middle sample is the new end), or ended short of a straddled knot.
      const double clampAt =
        hs > settings.MinStep * (1.0 + AVR_STEP_SLACK) ? settings.MinStep : floorStep;
      const double to = std::isinf(hidden) ? crossingStep(scene, hs, floorStep, a, m, b) : 0.5 * hs;
      h = to < 0.5 * hs ? to : std::max(0.5 * hs, clampAt);
      b = m;
      haveB = h == 0.5 * hs;
      refused = true;
      continue;
    }
    const double unspent = allowed - spent.Total();
    const double before = spent.Total();
    const Spending after = spent.With(step, T, std::isinf(hidden) ? 0.0 : hidden);
    // A step at the floor passes whatever it costs: beyond the budget its cost is reported,
    // not charged, lest one hard spot starve the rest of the ray.
    if (after.Total() <= allowed)
    {
      spent = after;
    }
    else
    {
      overrun += after.Total() - before;
    }
    color += T * step.Value.Emitted;
    T = endT;
    t += hs;
    lastMiddle = m;
    lastSecond = step.Second;
    lastHalf = 0.5 * hs;
    haveLast = true;
    a = b;
    haveB = false;
    clear = a.Tau == 0.0 && m.Tau == 0.0 && step.Value.Depth == 0.0;
    // Doubling a second-order step multiplies its error by about eight: tried where what was
    // unspent before this step is AVR_GROWTH_MARGIN times what it spent, but not right after a
    // refusal, whose cause (mostly a knot the guard sees within reach) lies ahead still
    // (measured: half the doublings were refused, and the benchmark's scenes took 2-9% fewer
    // evaluations, their sharp ones 12-14% less time, without them).
    if (!refused && AVR_GROWTH_MARGIN * (spent.Total() - before) <= unspent)
    {
      h = std::min(2.0 * hs, maxStep);
    }
    refused = false;
  }
  result.ErrorEstimate = spent.Total() + overrun;
  if (ray.T1 - t > roundOff)
  {
    result.ErrorEstimate += T; // the light left behind by early termination
  }
  result.Rgba = glm::dvec4(color, 1.0 - T);
  return result;
}

} // namespace avr
