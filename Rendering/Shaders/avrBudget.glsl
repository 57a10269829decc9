// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The budget error control on the GPU: the GLSL side of Core/avrBudget.cxx, with
// the same functions in the same order. A fix in one is owed to the other. Float-only
// differences: the round-off constant, 1e30 where the C++ has infinity, and a series for
// 1 - exp(-x) where the C++ calls expm1.
//
// Coupled and Decoupled share this integrator: each sample gives tau and C at once, so that
// the outer integral's steps are the inner integral's.

// What a segment of the ray absorbs and emits per unit transmittance at its start, from the
// means of tau and C tau over its scalar run.
struct avrSegment
{
  float Tau;      // mean tau
  vec3 Emission;  // mean C tau
  float Depth;    // optical depth
  float Absorbed; // 1 - exp(-Depth)
  vec3 Emitted;   // premultiplied colour
};

// The share of a colour gradient along a segment of optical depth x that attenuation within
// it moves from the mean: exact for constant tau and linear C, -x^2 / 12 for thin segments,
// -1/2 (the front colour) for opaque ones.
float avrGradientWeight(float x, float absorbed)
{
  if (x < 1e-2)
  {
    return x * x * (-1.0 / 12.0 + x * (1.0 / 24.0 - x / 80.0));
  }
  return absorbed / x - (1.0 - absorbed) - 0.5 * absorbed;
}

// 1 - exp(-x), exact for small x as expm1 is.
float avrAbsorbed(float x)
{
  return x < 1e-3 ? x * (1.0 - x * (0.5 - x / 6.0)) : 1.0 - exp(-x);
}

// The segment from sample p to sample q, length apart, along which s runs linearly.
avrSegment avrSegmentOf(avrPoint p, avrPoint q, float len)
{
  avrSegment g = avrSegment(0.0, vec3(0.0), 0.0, 0.0, vec3(0.0));
  avrSegmentMeans(p, q, g.Tau, g.Emission);
  g.Depth = g.Tau * len;
  if (g.Tau > 0.0)
  {
    g.Absorbed = avrAbsorbed(g.Depth);
    // The tau-weighted mean colour, moved towards the front by attenuation.
    g.Emitted = clamp(g.Absorbed * (g.Emission / g.Tau) +
        avrGradientWeight(g.Depth, g.Absorbed) * (q.Color - p.Color),
      vec3(0.0), vec3(g.Absorbed));
  }
  return g;
}

// Two neighbouring segments, of lengths d1 and d2, as one.
avrSegment avrCombined(avrSegment first, avrSegment second, float d1, float d2)
{
  avrSegment g;
  g.Tau = (d1 * first.Tau + d2 * second.Tau) / (d1 + d2);
  g.Emission = (d1 * first.Emission + d2 * second.Emission) / (d1 + d2);
  g.Depth = first.Depth + second.Depth;
  g.Absorbed = 1.0 - (1.0 - first.Absorbed) * (1.0 - second.Absorbed);
  g.Emitted = first.Emitted + (1.0 - first.Absorbed) * second.Emitted;
  return g;
}

// The signed error of two neighbouring segments, p to q and q to r (lengths d1 and d2, two
// their avrCombined), from the one segment p to r against them (per unit transmittance at p).
struct avrEstimate
{
  float Depth;
  vec3 Emitted;
};

float avrMagnitude(avrEstimate e)
{
  vec3 c = abs(e.Emitted);
  return abs(e.Depth) + max(c.x, max(c.y, c.z));
}

avrEstimate avrEstimateOf(avrSegment first, avrSegment second, avrSegment two, avrPoint p,
  avrPoint q, avrPoint r, float d1, float d2)
{
  // Where s runs one way the one segment's means are the two's weighted by their runs, and
  // the difference of depths is a product of differences: computed so, it keeps its digits in
  // float as in double (the GLSL's decisions then follow the C++'s). Its absorption follows
  // from the two segments' to first order in that difference.
  float run1 = q.Scalar - p.Scalar;
  float run2 = r.Scalar - q.Scalar;
  float tau;
  float gap; // the one segment's mean tau, and its depth less the two segments'
  vec3 emission;
  if (abs(run1 + run2) > AVR_ONE_WAY * max(abs(run1), abs(run2)))
  {
    tau = (run1 * first.Tau + run2 * second.Tau) / (run1 + run2);
    emission = (run1 * first.Emission + run2 * second.Emission) / (run1 + run2);
    // (d1 + d2) tau - d1 tau1 - d2 tau2, written so that equal halves take one product.
    gap = (d1 * (run1 - run2) + (d2 - d1) * run1) * (first.Tau - second.Tau) / (run1 + run2);
  }
  else
  {
    avrSegmentMeans(p, r, tau, emission);
    gap = tau * (d1 + d2) - two.Depth;
  }
  float depth = two.Depth + gap;
  float absorbed = clamp(1.0 - (1.0 - two.Absorbed) * (1.0 - gap), 0.0, 1.0);
  // Premultiplied: no channel above the absorption (a mean of tau that cancelled to nearly
  // nothing would otherwise divide the emission's round-off into a colour).
  vec3 emitted = tau > 0.0
    ? clamp(absorbed * (emission / tau) + avrGradientWeight(depth, absorbed) * (r.Color - p.Color),
        vec3(0.0), vec3(absorbed))
    : vec3(0.0);
  return avrEstimate(
    -gap / AVR_SEGMENT_RICHARDSON, (two.Emitted - emitted) / AVR_SEGMENT_RICHARDSON);
}

// A step: its two segments, them combined, the larger of their optical depths, and its
// signed error (per unit transmittance at its start).
struct avrStep
{
  avrSegment First;
  avrSegment Second;
  avrSegment Value;
  float Thickest;
  avrEstimate Error;
};

avrStep avrEvaluateStep(avrPoint a, avrPoint m, avrPoint b, float h)
{
  avrStep step;
  step.First = avrSegmentOf(a, m, 0.5 * h);
  step.Second = avrSegmentOf(m, b, 0.5 * h);
  step.Value = avrCombined(step.First, step.Second, 0.5 * h, 0.5 * h);
  step.Thickest = max(step.First.Depth, step.Second.Depth);
  step.Error = avrEstimateOf(step.First, step.Second, step.Value, a, m, b, 0.5 * h, 0.5 * h);
  return step;
}

// What the ray has spent of its budget: the signed sums of its steps' estimates, which
// cancel along a ray as its errors do, and a share of their magnitudes, since estimates are
// not exact; what may hide from the samples is spent whole.
struct avrSpending
{
  float Magnitudes;
  float Depth;
  vec3 Emitted;
  float Hidden;
};

float avrTotal(avrSpending s)
{
  vec3 e = abs(s.Emitted);
  return AVR_MAGNITUDE_SHARE * s.Magnitudes + s.Hidden + abs(s.Depth) + max(e.x, max(e.y, e.z));
}

// The spending with a step of transmittance T at its start added.
avrSpending avrWith(avrSpending s, avrStep step, float T, float hidden)
{
  s.Magnitudes += T * avrMagnitude(step.Error);
  s.Depth += T * step.Error.Depth;
  s.Emitted += T * step.Error.Emitted;
  s.Hidden += T * hidden;
  return s;
}

// What the ray may have spent at t, where its transmittance is T: the budget, earned in part
// with the length travelled (a share of the whole dataset's ray length, so that bricks
// composited in depth order add up to one budget: each brick's spending is scaled by the
// transmittance in front of it) and in part with the opacity gathered.
float avrEarned(float budget, avrRay ray, float t, float T)
{
  return budget * (AVR_LENGTH_SHARE * (t - ray.T0) / ray.BudgetLength +
    (1.0 - AVR_LENGTH_SHARE) * (1.0 - T));
}

// True if a sharp (onset, colour) knot lies between the scalars lo and hi, of the pieces
// loPiece and hiPiece.
bool avrSharpKnotIn(float lo, float hi, int loPiece, int hiPiece)
{
  return lo < hi && avrPieceTexel(hiPiece, 4).x != avrPieceTexel(loPiece, 4).x;
}

bool avrOnsetKnotIn(float lo, float hi, int loPiece, int hiPiece)
{
  return lo < hi && avrPieceTexel(hiPiece, 4).y != avrPieceTexel(loPiece, 4).y;
}

bool avrColorKnotIn(float lo, float hi, int loPiece, int hiPiece)
{
  return lo < hi && avrPieceTexel(hiPiece, 4).z != avrPieceTexel(loPiece, 4).z;
}


// How far the colour at the scalar s, of the piece piece, lies from the line through the
// colours of the samples low and high (their piece's line where their scalars are one): the
// largest channel. Over the samples' run the segment integrates the colour exactly; past it
// the estimate extrapolates that line.
float avrColorBend(avrPoint low, avrPoint high, float s, int piece)
{
  float run = high.Scalar - low.Scalar;
  vec3 slope = run > 0.0 ? (high.Color - low.Color) / run : avrPieceTexel(high.Piece, 2).rgb;
  vec3 bend = abs(avrColorOnPiece(piece, s) - high.Color - slope * (s - high.Scalar));
  return max(bend.x, max(bend.y, bend.z));
}

#if AVR_SHARP_KNOTS
// Whether the knot at the start of piece is sharp (none past the last piece, whose counts the
// rows past it hold).
bool avrSharpKnotAt(int piece)
{
  return piece > 0 && avrPieceTexel(piece, 4).x != avrPieceTexel(piece - 1, 4).x;
}

// Whether piece is sharp: both of its ends are sharp knots.
bool avrSharpPiece(int piece)
{
  return avrSharpKnotAt(piece) && avrSharpKnotAt(piece + 1);
}

// The steepest slopes of tau and of the colour over the scalars [lo, hi] (of the pieces loPiece
// and hiPiece), the colour's range there, and the span of the sharp pieces within it (those
// between sharp knots, both of whose ends are sharp): from lo where its piece may be sharp,
// else from the first sharp knot above it; likewise to hi (an empty span, First > Last, where
// no sharp knot lies there).
struct avrRunSlopes
{
  float Tau;
  float Color;
  float ColorRange;
  float First;
  float Last;
};

avrRunSlopes avrRunSlopesOf(float lo, float hi, int loPiece, int hiPiece)
{
  vec3 colorLo = avrColorOnPiece(loPiece, lo);
  vec3 colorHi = avrColorOnPiece(hiPiece, hi);
  vec3 least = min(colorLo, colorHi);
  vec3 most = max(colorLo, colorHi);
  float steepest = avrPieceTexel(loPiece, 8).w;
  vec3 steepestColor = abs(avrPieceTexel(loPiece, 2).rgb);
  float first = avrSharpPiece(loPiece) ? lo : AVR_INFINITY;
  float last = avrSharpPiece(hiPiece) ? hi : -AVR_INFINITY;
  for (int k = 1; k <= AVR_STRADDLE_PIECES; ++k)
  {
    int piece = loPiece + k;
    if (piece > hiPiece)
    {
      break;
    }
    vec3 color = avrPieceTexel(piece, 1).rgb;
    steepest = max(steepest, avrPieceTexel(piece, 8).w);
    steepestColor = max(steepestColor, abs(avrPieceTexel(piece, 2).rgb));
    least = min(least, color);
    most = max(most, color);
    if (avrSharpKnotAt(piece))
    {
      float x = avrPieceTexel(piece, 0).x;
      first = min(first, x);
      last = max(last, x);
    }
  }
  vec3 range = most - least;
  return avrRunSlopes(steepest, max(steepestColor.x, max(steepestColor.y, steepestColor.z)),
    max(range.x, max(range.y, range.z)), first, last);
}

// What a segment may be off by, per unit transmittance and length (a tau), where s leaves its
// chord by deviation on the run's sharp pieces, over the share share of its length: tau and
// the colour differ from theirs on the chord by at most their steepest slopes times how far s
// lies from it, on average over that share no farther than the deviation's peak or its mean
// over the whole chord, whichever is less; tau by no more than the most tau there (reached),
// the colour by no more than its range; tau's share by no more than tauChange either (a bound
// found otherwise, or AVR_INFINITY).
float avrOffChordTau(avrRunSlopes run, avrChordDeviation deviation, float share, float reached,
  float tauChange)
{
  float distance = min(share * avrDeviationPeak(deviation), avrDeviationMean(deviation));
  return min(min(share * reached, run.Tau * distance), tauChange) +
    reached * min(share * run.ColorRange, run.Color * distance);
}

// What a segment, d long and of optical depth depth, from the sample low to the sample high
// (by scalar) across a sharp knot may be off by, per unit transmittance and per unit length (a
// tau), where s strays no farther than deviation from the chord, within a run of s whose
// slopes are run's:
// - Along the chord its means are exact; only the weighting of its colour by attenuation is
//   not, as light comes from the front where tau is front-loaded. Its emission is a mean of
//   the colour over the run weighted by tau exp(-optical depth so far), the segment's a mean
//   weighted by tau alone, moved by the gradient term. The weights differ by at most
//   f(depth) = integral over [0, depth] of |exp(-x) - absorbed / depth| <= depth^2 / 4 (and 2),
//   so the weighting is off by half the colour's range times that, and by the gradient term.
// - Off the chord, over the share of the run that its sharp pieces span (avrOffChordTau);
//   elsewhere s keeps to pieces that are not sharp, as between samples that straddle nothing.
float avrStraddleTau(float d, float depth, avrChordDeviation deviation, float reached,
  avrRunSlopes run, avrPoint low, avrPoint high)
{
  vec3 change = abs(high.Color - low.Color);
  float weighting = 0.5 * run.ColorRange * min(0.25 * depth * depth, 2.0) +
    abs(avrGradientWeight(depth, avrAbsorbed(depth))) * max(change.x, max(change.y, change.z));
  float stretch = min(1.0,
    (run.Last - run.First + 2.0 * avrDeviationPeak(deviation)) / (high.Scalar - low.Scalar));
  return weighting / d + avrOffChordTau(run, deviation, stretch, reached, AVR_INFINITY);
}
#endif

// What s may do between the neighbouring samples u and v, a distance d apart at the index points gu
// and gv, beyond what they show, and the tau it may reach there above theirs. Near sharp knots
// (only in blocks marked so) the blocks bound how far s may stray: no farther from the chord than
// avrLineDeviation, and |s(t) - u| + |s(t) - v| <= MaxSlope d between them. Where they straddle a
// sharp knot, what their segment may be off by is charged too (avrStraddleTau), or, where their run
// holds too many pieces to look through, the answer is infinity (the step is shortened). Near onset
// knots, gentle by definition, s is taken to stray beyond the samples as far as the step's samples
// vary (variation), within the slope bound (measured: within the chord's bound instead, the heads'
// smooth preset took 20% fewer evaluations, but a random scene's kink of s that the estimates miss,
// which those charges had kept steps short across, then missed epsilon = 0.001 by 1.4 times), and
// the tau it may reach there counts whether it lies beyond the knot or past a knot the samples
// straddle. Beyond a sharp knot tau may fall as well as rise: the samples' tau is what may then go
// missing. Past a colour knot, within AVR_COLOR_REACH of that reach, the colour may leave the line
// the samples show while tau does not change: what it emits off that line, at the most tau there,
// is counted too.
float avrBeyond(float hidden, float from, float to, int fromPiece, int toPiece, float seen)
{
  return from < to ? max(hidden, avrMaxTau(from, to, fromPiece, toPiece) - seen) : hidden;
}

float avrHiddenTau(avrBlockRange blocks, vec3 direction, float d, float depth, float variation,
  avrPoint u, vec3 gu, avrPoint v, vec3 gv)
{
  if (u.Piece < 0 || v.Piece < 0)
  {
    // Undefined data at one sample (transparent there): where the defined cells end between
    // them is unknown, and what the other sample's tau lights there too.
    return max(u.Tau, v.Tau);
  }
#if !AVR_KNOTS
  return 0.0; // no knot for s to stray past
#else
  avrPoint low = u.Scalar < v.Scalar ? u : v;
  avrPoint high = u.Scalar < v.Scalar ? v : u;
  bool straddles = blocks.Kind >= float(AVR_BLOCK_SHARP) &&
    avrSharpKnotIn(low.Scalar, high.Scalar, low.Piece, high.Piece);
  float reach = blocks.MaxSlope * d;
  float reachLo = max(blocks.MinScalar, 0.5 * (u.Scalar + v.Scalar - reach));
  float reachHi = min(blocks.MaxScalar, 0.5 * (u.Scalar + v.Scalar + reach));
  if (!straddles && reachLo >= low.Scalar && reachHi <= high.Scalar)
  {
    return 0.0; // s cannot leave what the samples show
  }
  float seen = max(u.Tau, v.Tau);
  float hidden = 0.0;
  // The pieces of the scalars s may reach, found once for the tests below.
  float below = max(reachLo, low.Scalar - variation);
  float above = min(reachHi, high.Scalar + variation);
  int belowPiece = avrPieceOf(below);
  int abovePiece = avrPieceOf(above);
  // How far below and above the samples' scalars s is taken to reach unseen: a range each
  // side, whose largest tau is looked up once.
  float from = low.Scalar;
  int fromPiece = low.Piece;
  float to = high.Scalar;
  int toPiece = high.Piece;
  float offChord = 0.0; // what the pair's segment may be off by, per unit length
#if AVR_SHARP_KNOTS
  if (blocks.Kind >= float(AVR_BLOCK_SHARP))
  {
    // Where s may stray near sharp knots: within the chord's bound too.
    avrChordDeviation deviation = avrLineDeviation(blocks, direction, gu, gv, d);
    float lo = max(reachLo, low.Scalar - avrDeviationPeak(deviation));
    float hi = min(reachHi, high.Scalar + avrDeviationPeak(deviation));
    int loPiece = avrPieceOf(lo);
    int hiPiece = avrPieceOf(hi);
    bool under = avrSharpKnotIn(lo, low.Scalar, loPiece, low.Piece);
    bool over = avrSharpKnotIn(high.Scalar, hi, high.Piece, hiPiece);
    // Where the samples straddle a sharp knot, what their segment may be off by; elsewhere,
    // where s bends at a cell face between them, the estimates, which compare the chords
    // through the step's samples, need not see it: on sharp pieces what it may change is
    // charged; its bend within cells they see, as a smooth s's. A run of more than one piece
    // holds a sharp one only where it holds a sharp knot. Where the run holds more than
    // AVR_STRADDLE_PIECES pieces past the first, too many to look through, a straddling pair's
    // step is shortened, and a bent pair's charge is the most tau there, which bounds both
    // shares. Written once for both, as llvmpipe pays for each inlined copy.
    if (straddles || deviation.Kinks > 0.0)
    {
      float reached = avrMaxTau(lo, hi, loPiece, hiPiece);
      if (hiPiece - loPiece > AVR_STRADDLE_PIECES)
      {
        if (straddles)
        {
          return AVR_INFINITY;
        }
        offChord = under || over ? 2.0 * reached : 0.0;
      }
      else
      {
        avrRunSlopes run = avrRunSlopesOf(lo, hi, loPiece, hiPiece);
        if (straddles)
        {
          offChord = avrStraddleTau(d, depth, deviation, reached, run, low, high);
        }
        else if (run.First <= run.Last)
        {
          // On one piece tau is monotone in s: s off the chord by at most K changes the
          // integral of tau over the pair by at most 2 K |tau(hi) - tau(lo)| over the run of
          // the samples' s, per unit length.
          float tauChange = loPiece == hiPiece && high.Scalar > low.Scalar
            ? 2.0 * deviation.Kinks *
              abs(avrTauOnPiece(hiPiece, hi) - avrTauOnPiece(loPiece, lo)) /
              (high.Scalar - low.Scalar)
            : AVR_INFINITY;
          offChord =
            avrOffChordTau(run, avrChordDeviation(0.0, deviation.Kinks), 1.0, reached, tauChange);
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
    // of the light from behind may get through.
    if (under || over)
    {
      hidden = seen;
    }
  }
#endif
  // The onset's reach (below, above) lies within the slope bound's (reachLo, reachHi): it
  // widens a range only where no sharp knot did.
#if AVR_ONSET_KNOTS
  if (avrOnsetKnotIn(below, above, belowPiece, abovePiece))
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
#endif
#if AVR_COLOR_KNOTS
  float colorBelow = max(reachLo, low.Scalar - AVR_COLOR_REACH * variation);
  float colorAbove = min(reachHi, high.Scalar + AVR_COLOR_REACH * variation);
  int colorBelowPiece = avrPieceOf(colorBelow);
  int colorAbovePiece = avrPieceOf(colorAbove);
  if (avrColorKnotIn(colorBelow, colorAbove, colorBelowPiece, colorAbovePiece))
  {
    float bend = max(avrColorBend(low, high, colorBelow, colorBelowPiece),
      avrColorBend(low, high, colorAbove, colorAbovePiece));
    hidden = max(hidden, avrMaxTau(colorBelow, colorAbove, colorBelowPiece, colorAbovePiece) * bend);
  }
#endif
  hidden = avrBeyond(hidden, from, low.Scalar, fromPiece, low.Piece, seen);
  return offChord + avrBeyond(hidden, high.Scalar, to, high.Piece, toPiece, seen);
#endif
}

// The light the samples of the step [t, t + h] may hide, per unit transmittance: what s may
// reach unseen between each pair of neighbouring samples, over the pair's length.
float avrHiddenLight(
  avrRay ray, float t, float h, avrStep step, avrPoint a, avrPoint m, avrPoint b)
{
  // How far s strays beyond samples, estimated from how they differ: their first and second
  // differences.
  float variation = max(abs(a.Scalar - 2.0 * m.Scalar + b.Scalar),
    max(abs(m.Scalar - a.Scalar), abs(b.Scalar - m.Scalar)));
  bool undefined = a.Piece < 0 || m.Piece < 0 || b.Piece < 0;
  // The samples with the least and the largest scalar.
  avrPoint low = a.Scalar < m.Scalar ? (a.Scalar < b.Scalar ? a : b) : (m.Scalar < b.Scalar ? m : b);
  avrPoint high = a.Scalar > m.Scalar ? (a.Scalar > b.Scalar ? a : b) : (m.Scalar > b.Scalar ? m : b);
  // The blocks' bounds, and the samples' index points for them, are read only where a block of
  // the step may hold a sharp knot; without sharp knots the reads are compiled out, since a
  // branch not taken costs its code all the same.
  vec3 g0 = vec3(0.0);
  vec3 gm = vec3(0.0);
  vec3 g1 = vec3(0.0);
  avrBlockRange blocks = avrBlockRange(-AVR_INFINITY, AVR_INFINITY, AVR_INFINITY,
    float(AVR_BLOCK_PLAIN), vec3(AVR_NO_SLOPE_BOUND), AVR_NO_SLOPE_BOUND);
#if AVR_SHARP_KNOTS
  g0 = avrIndexAt(ray, t);
  gm = avrIndexAt(ray, t + 0.5 * h);
  g1 = avrIndexAt(ray, t + h);
  blocks = avrStepBlocks(min(g0, g1), max(g0, g1));
#endif
  // The colour's reach lies within the onset's. Without onset (colour) knots in the data's
  // range their code is compiled out, like the block reads.
  float below = low.Scalar - variation;
  float above = high.Scalar + variation;
  int belowPiece = avrPieceOf(below);
  int abovePiece = avrPieceOf(above);
  bool onsetKnot = false;
  bool colorKnot = false;
#if AVR_ONSET_KNOTS
  onsetKnot = avrOnsetKnotIn(below, above, belowPiece, abovePiece);
#endif
#if AVR_COLOR_KNOTS
  colorKnot = avrColorKnotIn(below, above, belowPiece, abovePiece);
#endif
  if (!undefined && blocks.Kind < float(AVR_BLOCK_SHARP) && !onsetKnot && !colorKnot)
  {
    return 0.0;
  }
  float d = 0.5 * h;
  float hidden =
    max(avrHiddenTau(blocks, ray.IndexDirection, d, step.First.Depth, variation, a, g0, m, gm),
      avrHiddenTau(blocks, ray.IndexDirection, d, step.Second.Depth, variation, m, gm, b, g1));
  return hidden >= AVR_INFINITY ? AVR_INFINITY : d * hidden;
}

// The step from t to half the floor short of where the chord between the first pair of the
// step's samples that straddles a sharp knot (an infinite avrHiddenTau) crosses it, where that
// is less than half the step: the knot is then approached in one step, not by halvings, and
// the floor step after it straddles the knot midway. Half the step where the pair straddles
// more than one knot.
float avrCrossingStep(float hs, float floorStep, avrPoint a, avrPoint m, avrPoint b)
{
  float sharpA = avrPieceTexel(max(a.Piece, 0), 4).x;
  float sharpM = avrPieceTexel(max(m.Piece, 0), 4).x;
  float sharpB = avrPieceTexel(max(b.Piece, 0), 4).x;
  bool first = a.Piece >= 0 && m.Piece >= 0 && sharpA != sharpM;
  avrPoint u = first ? a : m;
  avrPoint v = first ? m : b;
  float sharpU = first ? sharpA : sharpM;
  float sharpV = first ? sharpM : sharpB;
  bool second = m.Piece >= 0 && b.Piece >= 0 && sharpM != sharpB;
  if ((!first && !second) || abs(sharpV - sharpU) != 1.0)
  {
    return 0.5 * hs;
  }
  float knot = avrPieceTexel(max(u.Piece, v.Piece), 4).w;
  float crossing =
    (first ? 0.0 : 0.5 * hs) + 0.5 * hs * (knot - u.Scalar) / (v.Scalar - u.Scalar);
  float to = max(crossing - 0.5 * floorStep, floorStep);
  return to < 0.5 * hs ? to : 0.5 * hs;
}

// Empty-space skipping: if the block the ray is in at t has zero opacity over its whole scalar
// range, returns where the ray leaves that block; otherwise returns t.
float avrEmptyBlockExit(avrRay ray, float t)
{
  vec3 g = avrIndexAt(ray, t);
  vec3 d = ray.IndexDirection;
  ivec3 b = avrBlockAt(g, d);
  if (avrBlockTexel(b, 0).w != float(AVR_BLOCK_EMPTY))
  {
    return t;
  }
  // Where the ray leaves the block through each pair of faces (axes it runs along: never).
  vec3 face = (vec3(b) + step(0.0, d)) * float(AVR_BLOCK_CELLS);
  vec3 exits = mix((face - g) / d, vec3(AVR_INFINITY), equal(d, vec3(0.0)));
  return max(t + min(exits.x, min(exits.y, exits.z)), t);
}

// Where the ray, at t, next crosses the boundary between two points' cells of nearest
// reconstruction (the planes halfway between points), or leaves the volume.
float avrNextCellBoundary(avrRay ray, float t)
{
  vec3 g = avrIndexAt(ray, t);
  vec3 d = ray.IndexDirection;
  vec3 plane = mix(ceil(g - 0.5) - 0.5, floor(g + 0.5) + 0.5, greaterThan(d, vec3(0.0)));
  bvec3 crosses = bvec3(d.x != 0.0 && avr_dimensions.x > 1.5, d.y != 0.0 && avr_dimensions.y > 1.5,
    d.z != 0.0 && avr_dimensions.z > 1.5);
  vec3 next = mix(vec3(ray.T1), t + (plane - g) / d, crosses);
  return min(ray.T1, min(next.x, min(next.y, next.z)));
}

// Nearest reconstruction: s is constant on each cell a ray crosses, and so is the integrand:
// each piece is integrated exactly, in one evaluation.
avrRayResult avrIntegrateCells(avrRay ray)
{
  avrRayResult result = avrRayResult(vec4(0.0), 0.0, 0, 0, 0, false);
  float stopT = avr_tolerance * AVR_TERMINATION_FRACTION;
  float roundOff = AVR_STEP_ROUND_OFF * (ray.T1 - ray.T0);
  float t = ray.T0;
  float T = 1.0;
  vec3 color = vec3(0.0);
  while (ray.T1 - t > roundOff && T >= stopT)
  {
    if (result.Steps >= avr_maxStepsPerRay)
    {
      result.Truncated = true;
      break;
    }
    ++result.Steps;
    float skipTo = avrEmptyBlockExit(ray, t);
    if (skipTo > t)
    {
      t = min(skipTo, ray.T1);
      continue;
    }
    // A boundary within round-off ahead is the one t stands on.
    float end = max(avrNextCellBoundary(ray, t), t + roundOff);
    float len = min(end, ray.T1) - t;
    avrSample s = avrEvaluate(ray, t + 0.5 * len);
    ++result.Evaluations;
    float absorbed = avrAbsorbed(s.Tau * len);
    color += T * absorbed * s.Color;
    T *= 1.0 - absorbed;
    t += len;
  }
  if (ray.T1 - t > roundOff)
  {
    result.ErrorEstimate = T; // the light left behind by early termination
    // Unlike on the CPU, a driver may end loops too (llvmpipe: after 65535 iterations of
    // all of a shader's loops together): report it as a truncated ray.
    result.Truncated = result.Truncated || T >= stopT;
  }
  result.Rgba = vec4(color, 1.0 - T);
  return result;
}

avrRayResult avrIntegrateBudget(avrRay ray)
{
#if AVR_NEAREST
  return avrIntegrateCells(ray);
#else
  avrRayResult result = avrRayResult(vec4(0.0), 0.0, 0, 0, 0, false);
  float L = ray.T1 - ray.T0;
  float stopT = avr_tolerance * AVR_TERMINATION_FRACTION;
  float roundOff = AVR_STEP_ROUND_OFF * L;
  float budget = AVR_BUDGET_SAFETY * avr_tolerance * (1.0 - AVR_TERMINATION_FRACTION);
  // A step at the floor passes. The floor follows the tolerance as the rule's error does, the
  // square of the step.
  float floorStep = avr_minStep / AVR_BELOW_MIN_STEP *
    min(1.0, sqrt(avr_tolerance / AVR_FLOOR_TOLERANCE));

  // Samples at most AVR_SAMPLE_CELLS cells apart along the axis the ray crosses fastest: the
  // reconstruction's features are a cell wide, and what falls between samples farther apart
  // no estimate sees.
  vec3 cells = abs(ray.IndexDirection);
  float maxStep = min(avr_maxStep, 2.0 * AVR_SAMPLE_CELLS / max(cells.x, max(cells.y, cells.z)));
  float t = ray.T0;
  float T = 1.0;
  vec3 color = vec3(0.0);
  float h = min(min(avr_initialStep, maxStep), L);
  avrSpending spent = avrSpending(0.0, 0.0, vec3(0.0), 0.0);
  float overrun = 0.0; // what steps at the floor cost beyond the budget
  avrPoint a;
  avrPoint m;
  avrPoint b;
  bool haveA = false;
  bool haveB = false;
  // The last step's middle sample and its second segment, up to a: the window across a.
  avrPoint lastMiddle;
  avrSegment lastSecond = avrSegment(0.0, vec3(0.0), 0.0, 0.0, vec3(0.0));
  float lastHalf = 0.0;
  bool haveLast = false;
  bool clear = true;    // the last step absorbed nothing: the block ahead may be empty
  bool refused = false; // the last step tried was refused
  while (ray.T1 - t > roundOff && T >= stopT)
  {
    if (result.Steps >= avr_maxStepsPerRay)
    {
      result.Truncated = true;
      break;
    }
    ++result.Steps;
    // Empty blocks are skipped in a loop of their own, each skip counted as a step, so that a
    // skip costs its few instructions and not a whole step's.
    bool stop = false;
    float skipTo = clear ? avrEmptyBlockExit(ray, t) : t;
    while (skipTo > t)
    {
      t = min(skipTo, ray.T1);
      haveA = false;
      haveB = false;
      haveLast = false;
      if (!(ray.T1 - t > roundOff))
      {
        stop = true;
        break;
      }
      if (result.Steps >= avr_maxStepsPerRay)
      {
        result.Truncated = true;
        stop = true;
        break;
      }
      ++result.Steps;
      skipTo = avrEmptyBlockExit(ray, t);
    }
    if (stop)
    {
      break;
    }
    bool last = ray.T1 - t <= h + roundOff;
    float hs = last ? ray.T1 - t : h;
    // The step's ends that are not known (a at the start and after a skip, b but after a
    // halving): one evaluation written out, run twice only where both are missing.
    while (!haveA || !haveB)
    {
      avrPoint p = avrTransferAt(avrSampleScalar(avrIndexAt(ray, haveA ? t + hs : t)));
      ++result.Evaluations;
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
    m = avrTransferAt(avrSampleScalar(avrIndexAt(ray, t + 0.5 * hs)));
    ++result.Evaluations;
    avrStep step = avrEvaluateStep(a, m, b, hs);
    // A kink of s (a cell face) near a sample is a bend that the two segments on either side
    // of it see and the step's two halves may not: the window from the last step's middle to
    // this one's, across a, is estimated too, and the larger of the two estimates charged.
    if (haveLast)
    {
      avrEstimate window =
        avrEstimateOf(lastSecond, step.First, avrCombined(lastSecond, step.First, lastHalf,
          0.5 * hs), lastMiddle, a, m, lastHalf, 0.5 * hs);
      if (avrMagnitude(window) > avrMagnitude(step.Error))
      {
        step.Error = window;
      }
    }
    float hidden = avrHiddenLight(ray, t, hs, step, a, m, b);
    float endT = T * (1.0 - step.Value.Absorbed);
    float allowed = avrEarned(budget, ray, t + hs, endT);
    // A step at the floor passes, the ray's last, snapped to its end, within round-off of it.
    float passAt = floorStep * (1.0 + AVR_STEP_SLACK) + (last ? roundOff : 0.0);
    if (hs > passAt &&
      (step.Thickest > AVR_MAX_SEGMENT_DEPTH || hidden >= AVR_INFINITY ||
        avrTotal(avrWith(spent, step, T, hidden)) > allowed))
    {
      ++result.Rejections;
      // Halved (the middle sample is the new end), or ended short of a straddled knot.
      float clampAt = hs > avr_minStep * (1.0 + AVR_STEP_SLACK) ? avr_minStep : floorStep;
      float to = 0.5 * hs;
#if AVR_SHARP_KNOTS
      // Only a straddled sharp knot hides an infinity.
      to = hidden >= AVR_INFINITY ? avrCrossingStep(hs, floorStep, a, m, b) : to;
#endif
      h = to < 0.5 * hs ? to : max(0.5 * hs, clampAt);
      b = m;
      haveB = h == 0.5 * hs;
      refused = true;
      continue;
    }
    float unspent = allowed - avrTotal(spent);
    float before = avrTotal(spent);
    avrSpending after = avrWith(spent, step, T, hidden >= AVR_INFINITY ? 0.0 : hidden);
    // A step at the floor passes whatever it costs: beyond the budget its cost is reported,
    // not charged, lest one hard spot starve the rest of the ray.
    if (avrTotal(after) <= allowed)
    {
      spent = after;
    }
    else
    {
      overrun += avrTotal(after) - before;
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
    // refusal, whose cause (mostly a knot the guard sees within reach) lies ahead still.
    if (!refused && AVR_GROWTH_MARGIN * (avrTotal(spent) - before) <= unspent)
    {
      h = min(2.0 * hs, maxStep);
    }
    refused = false;
  }
  result.ErrorEstimate = avrTotal(spent) + overrun;
  if (ray.T1 - t > roundOff)
  {
    result.ErrorEstimate += T; // the light left behind by early termination
    // Unlike on the CPU, a driver may end loops too (llvmpipe: after 65535 iterations of
    // all of a shader's loops together): report it as a truncated ray.
    result.Truncated = result.Truncated || T >= stopT;
  }
  result.Rgba = vec4(color, 1.0 - T);
  return result;
#endif
}

avrRayResult avrIntegrateRay(avrRay ray)
{
  return avrIntegrateBudget(ray);
}
