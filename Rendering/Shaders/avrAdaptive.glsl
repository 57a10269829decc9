// Adaptive Simpson integration on the GPU: the GLSL side of IntegrateAdaptive in
// Rendering/Core/avrIntegrator.cxx, with the same functions in the same order. A fix in one
// is owed to the other.
//
// The mapper defines AVR_PAPER (the slides' error control, else ours: the budget) and
// AVR_COUPLED (the outer step restarts at each inner step, else it keeps its own size).

// How the error of a step is judged and corrected: the two error controls differ only here.
struct avrControl
{
  float InnerSlope;  // tolerance per unit length for the inner integral
  float OuterSlope;  // tolerance per unit length for the outer integral
  bool WeightInner;  // judge the inner error by its effect on the light: T(a) * E
  bool SignedReturn; // add the signed Richardson term (D - S) / 15, not |D - S| / 15
  bool Guard;        // refuse steps whose samples may hide a transfer-function feature, cut
                     // steps at the breakpoints they cross, skip empty blocks
  bool SharedNodes;  // T at the outer nodes from the step's own tau samples
  float MinStep;     // h_min: halving clamps here first
  float Floor;       // the smallest step: accepted whatever its error
};

// The step after an accepted one, as the slides: doubled after two successes in a row (the
// process starts as if one had just succeeded), at most h_max.
void growAfterSuccess(inout int successes, inout float h, float maxStep)
{
  if (successes == 1)
  {
    h = min(2.0 * h, maxStep);
  }
  else
  {
    successes = 1;
  }
}

// The step after a rejection of h: half of it, clamped first at h_min, then at the floor. A
// step within round-off of h_min counts as at h_min, as step ends snap to cuts and exits.
float halvedStep(avrControl control, float h, float roundOff)
{
  float clampAt = h > control.MinStep + roundOff ? control.MinStep : control.Floor;
  return max(0.5 * h, clampAt);
}

avrControl makeControl(float rayLength)
{
  avrControl c;
  c.MinStep = avr_minStep;
#if AVR_PAPER
  // The slides halve and double epsilon with h; tying it to h says the same and stays
  // bounded where h is clamped at h_max.
  c.InnerSlope = avr_tolerance / avr_initialStep;
  c.OuterSlope = c.InnerSlope;
  c.WeightInner = false;
  c.SignedReturn = false;
  c.Guard = false;
  c.SharedNodes = false;
  c.Floor = avr_minStep; // the slides: a step below h_min is a success
#else
  // A per-ray budget: steps of total length L may spend what the termination leaves of
  // epsilon, in proportion to their length, with the safety factor on the estimates.
  float slope = AVR_BUDGET_SAFETY * avr_tolerance * (1.0 - AVR_TERMINATION_FRACTION) / rayLength;
  c.InnerSlope = AVR_INNER_SHARE * slope;
  c.OuterSlope = (1.0 - AVR_INNER_SHARE) * slope;
  c.WeightInner = true;
  c.SignedReturn = true;
  c.Guard = true;
  c.SharedNodes = true;
  // Where a step at h_min still fails, the promise of epsilon needs a smaller one.
  c.Floor = avr_minStep / AVR_BELOW_MIN_STEP;
#endif
  return c;
}

// The five equally spaced nodes of a Simpson step [a, a + h]: D uses all five, S nodes 0, 2, 4.
struct avrStepNodes
{
  avrSample Node[5];
  int Known; // bit i: node i is evaluated for the current step
};

float simpson(float f0, float f1, float f2, float h)
{
  return h / 6.0 * (f0 + 4.0 * f1 + f2);
}

vec3 simpson(vec3 f0, vec3 f1, vec3 f2, float h)
{
  return h / 6.0 * (f0 + 4.0 * f1 + f2);
}

// Integral over the first third-spacing [x0, x0 + q] of the parabola through (x0, f0),
// (x0 + q, f1), (x0 + 2q, f2).
float parabolaFirstPanel(float f0, float f1, float f2, float q)
{
  return q * (5.0 * f0 + 8.0 * f1 - f2) / 12.0;
}

float richardson(float d, float s, bool signedReturn)
{
  float e = (d - s) / AVR_RICHARDSON;
  return d + (signedReturn ? e : abs(e));
}

vec3 richardson(vec3 d, vec3 s, bool signedReturn)
{
  vec3 e = (d - s) / AVR_RICHARDSON;
  return d + (signedReturn ? e : abs(e));
}

void evaluateNode(avrRay ray, float a, float h, int i, inout avrStepNodes n, inout int evaluations)
{
  if ((n.Known & (1 << i)) == 0)
  {
    n.Node[i] = evaluate(ray, a + 0.25 * h * float(i));
    ++evaluations;
  }
}

void evaluateNodes(avrRay ray, float a, float h, inout avrStepNodes n, inout int evaluations)
{
  evaluateNode(ray, a, h, 0, n, evaluations);
  evaluateNode(ray, a, h, 1, n, evaluations);
  evaluateNode(ray, a, h, 2, n, evaluations);
  evaluateNode(ray, a, h, 3, n, evaluations);
  evaluateNode(ray, a, h, 4, n, evaluations);
  n.Known = 31;
}

// After a rejection the left half's nodes 0, 2, 4 are the old nodes 0, 1, 2 (when h halved).
void halveNodes(inout avrStepNodes n, bool exactHalf)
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
void advanceNodes(inout avrStepNodes n)
{
  n.Node[0] = n.Node[4];
  n.Known = 1;
}

bool allTauZero(avrStepNodes n)
{
  return n.Node[0].Tau == 0.0 && n.Node[1].Tau == 0.0 && n.Node[2].Tau == 0.0 &&
    n.Node[3].Tau == 0.0 && n.Node[4].Tau == 0.0;
}

// The guard for the two samples u, v that are a quarter step apart: between them the slope
// bound lets s leave their values by at most reach / 2 (the block range bounds it
// absolutely). A breakpoint in that reach is unseen, and so is one the two samples straddle
// where s could turn back: by the time the guard runs, such a straddle is a crossing at a
// step end (see firstCrossing), trusted only where s is monotone between the samples.
bool pairRefuses(avrBlockRange block, float reach, float u, float v)
{
  float lo = block.MinScalar;
  float hi = block.MaxScalar;
  float seenLo = min(u, v);
  float seenHi = max(u, v);
  if (isnan(u) || isnan(v))
  {
    // The field is undefined at a sample: only the block range holds, nothing is seen.
    seenLo = 1e30;
    seenHi = -1e30;
  }
  else if (block.MaxSlope < AVR_NO_SLOPE_BOUND)
  {
    lo = max(lo, 0.5 * (u + v - reach));
    hi = min(hi, 0.5 * (u + v + reach));
  }
  return hasUnseenBreakpoint(lo, hi, seenLo, seenHi) ||
    ((lo < seenLo || hi > seenHi) && hasBreakpointIn(seenLo, seenHi));
}

// The guard: could s(t) on [a, a + h] meet a transfer-function breakpoint that the samples do
// not show? Each pair of neighbouring samples is asked (pairRefuses), with the slope bound of
// the blocks the step crosses.
bool guardRefuses(avrRay ray, float a, float h, avrStepNodes n)
{
  vec3 g0 = indexAt(ray, a);
  vec3 g1 = indexAt(ray, a + h);
  avrBlockRange block = getRange(min(g0, g1), max(g0, g1));
  float reach = block.MaxSlope * 0.25 * h;
  return pairRefuses(block, reach, n.Node[0].Scalar, n.Node[1].Scalar) ||
    pairRefuses(block, reach, n.Node[1].Scalar, n.Node[2].Scalar) ||
    pairRefuses(block, reach, n.Node[2].Scalar, n.Node[3].Scalar) ||
    pairRefuses(block, reach, n.Node[3].Scalar, n.Node[4].Scalar);
}

// Where quarter i of the step [a, a + h], between samples u and v, shows s crossing a
// breakpoint first past a + snap (by linear interpolation between u and v); a + h if it
// shows none there or the crossing is within snap of the step's end.
float quarterCrossing(float a, float h, float snap, int i, float u, float v)
{
  if (isnan(u) || isnan(v) || u == v)
  {
    return a + h;
  }
  float q = 0.25 * h;
  // The first breakpoint the ray meets past a + snap: past the level s has there, by the same
  // interpolation, where that is in this quarter; past u in the others.
  float past = u + (v - u) * max(snap / q - float(i), 0.0);
  bool rising = v > u;
  float level = rising ? breakpointAbove(past) : breakpointBelow(past);
  float t = a + q * (float(i) + (level - u) / (v - u));
  // Rounding can put t back on a.
  return (rising ? level < v : level > v) && t > a + snap && t < a + h - snap ? t : a + h;
}

// The first place in (a, a + h) where the samples show s crossing a transfer-function
// breakpoint; a + h if there is none. Crossings within AVR_CROSSING_SNAP of the step, or within
// round-off, of an end are on that end: a jump of nearest reconstruction would otherwise be cut
// at ever closer estimates, down to steps that no longer advance t.
float firstCrossing(float a, float h, float roundOff, avrStepNodes n)
{
  float snap = max(AVR_CROSSING_SNAP * h, roundOff);
  float t = quarterCrossing(a, h, snap, 0, n.Node[0].Scalar, n.Node[1].Scalar);
  if (t < a + h)
  {
    return t;
  }
  t = quarterCrossing(a, h, snap, 1, n.Node[1].Scalar, n.Node[2].Scalar);
  if (t < a + h)
  {
    return t;
  }
  t = quarterCrossing(a, h, snap, 2, n.Node[2].Scalar, n.Node[3].Scalar);
  if (t < a + h)
  {
    return t;
  }
  return quarterCrossing(a, h, snap, 3, n.Node[3].Scalar, n.Node[4].Scalar);
}

// Empty-space skipping: if the block the ray is in at t has zero opacity over its whole scalar
// range, returns where the ray leaves that block; otherwise returns t.
float emptyBlockExit(avrRay ray, float t)
{
  vec3 g = indexAt(ray, t);
  vec3 d = ray.IndexDirection;
  ivec3 b = blockAt(g, d);
  if (texelFetch(avr_blocks, b, 0).w == 0.0)
  {
    return t;
  }
  // Where the ray leaves the block through each pair of faces (axes it runs along: never).
  vec3 face = (vec3(b) + step(0.0, d)) * float(AVR_BLOCK_CELLS);
  vec3 exits = mix((face - g) / d, vec3(1e30), equal(d, vec3(0.0)));
  return max(t + min(exits.x, min(exits.y, exits.z)), t);
}

// T at the five nodes of [a, a + h] from T(a) = Ta.
void transmittanceAtNodes(avrRay ray, avrControl control, float a, float h, avrStepNodes n, float Ta,
  out float T[5], inout int evaluations)
{
  float t0 = n.Node[0].Tau;
  float t1 = n.Node[1].Tau;
  float t2 = n.Node[2].Tau;
  float t3 = n.Node[3].Tau;
  float t4 = n.Node[4].Tau;
  T[0] = Ta;
  if (control.SharedNodes)
  {
    // The parabolas through the step's own samples: no new evaluations.
    float q = 0.25 * h;
    T[1] = Ta * exp(-max(parabolaFirstPanel(t0, t1, t2, q), 0.0));
    T[2] = Ta * exp(-simpson(t0, t1, t2, 0.5 * h));
    T[3] = T[2] * exp(-max(parabolaFirstPanel(t2, t3, t4, q), 0.0));
    T[4] = T[2] * exp(-simpson(t2, t3, t4, 0.5 * h));
  }
  else
  {
    // The slides: a non-adaptive Simpson rule of tau from a to each node, which needs tau at
    // two more points.
    float m1 = evaluate(ray, a + 0.125 * h).Tau;
    float m3 = evaluate(ray, a + 0.375 * h).Tau;
    evaluations += 2;
    T[1] = Ta * exp(-simpson(t0, m1, t1, 0.25 * h));
    T[2] = Ta * exp(-simpson(t0, t1, t2, 0.5 * h));
    T[3] = Ta * exp(-simpson(t0, m3, t3, 0.75 * h));
    T[4] = Ta * exp(-simpson(t0, t2, t4, h));
  }
}

// The outer integral of C tau T over the inner step [a, a + H], with T(a) = Ta, in sub-steps
// of its own adaptive size hOut. The inner step's nodes serve its first sub-step when that
// covers the whole inner step.
void outerIntegral(avrRay ray, avrControl control, float roundOff, float a, float H, float Ta,
  avrStepNodes inner, inout float hOut, inout int outerSuccesses, inout vec3 color,
  inout avrRayResult result)
{
  float b = a + H;
  // A step at the floor passes; the margin is the one the step ends snap with.
  float floorStep = control.Floor + roundOff;
  avrStepNodes n = inner;
  if (H > hOut + roundOff)
  {
    n.Known = 1; // the first sub-step is shorter than the inner step: only its start is shared
  }
  float x = a;
  float Tx = Ta;
  while (b - x > roundOff)
  {
    if (result.Steps >= avr_maxStepsPerRay)
    {
      result.Truncated = true;
      return;
    }
    ++result.Steps;
    float g = (b - x <= hOut + roundOff) ? b - x : hOut;
    evaluateNodes(ray, x, g, n, result.Evaluations);
    float T[5];
    transmittanceAtNodes(ray, control, x, g, n, Tx, T, result.Evaluations);
    vec3 f[5];
    f[0] = n.Node[0].Color * (n.Node[0].Tau * T[0]);
    f[1] = n.Node[1].Color * (n.Node[1].Tau * T[1]);
    f[2] = n.Node[2].Color * (n.Node[2].Tau * T[2]);
    f[3] = n.Node[3].Color * (n.Node[3].Tau * T[3]);
    f[4] = n.Node[4].Color * (n.Node[4].Tau * T[4]);
    vec3 D = simpson(f[0], f[1], f[2], 0.5 * g) + simpson(f[2], f[3], f[4], 0.5 * g);
    vec3 S = simpson(f[0], f[2], f[4], g);
    vec3 e = abs(D - S) / AVR_RICHARDSON;
    float E = max(e.x, max(e.y, e.z));
    // The inner step passed the guard and its cuts: its sub-steps need neither.
    if (g > floorStep && E > control.OuterSlope * g)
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
    growAfterSuccess(outerSuccesses, hOut, avr_maxStep);
  }
}

avrRayResult integrateAdaptive(avrRay ray)
{
  avrRayResult result = avrRayResult(vec4(0.0), 0.0, 0, 0, 0, false);
  float L = ray.T1 - ray.T0;
  avrControl control = makeControl(L);
  float stopT = avr_tolerance * AVR_TERMINATION_FRACTION;
  float roundOff = AVR_STEP_ROUND_OFF * L;
  // A step at the floor passes; the margin is the one the step ends snap with.
  float floorStep = control.Floor + roundOff;

  float t = ray.T0;
  float T = 1.0;
  vec3 color = vec3(0.0);
  float hInner = min(avr_initialStep, L);
  float hOuter = hInner;
  int innerSuccesses = 1; // as the slides: the first success already doubles
  int outerSuccesses = 1;
  float cutEnd = ray.T1; // where the current step must end: a breakpoint crossing ahead
  avrStepNodes n;
  n.Known = 0;
  while (ray.T1 - t > roundOff && T >= stopT)
  {
    if (result.Steps >= avr_maxStepsPerRay)
    {
      result.Truncated = true;
      break;
    }
    ++result.Steps;
    if (control.Guard)
    {
      float skipTo = emptyBlockExit(ray, t);
      if (skipTo > t)
      {
        t = min(skipTo, ray.T1);
        n.Known = 0;
        cutEnd = ray.T1;
        continue;
      }
    }
    float h = (cutEnd - t <= hInner + roundOff) ? cutEnd - t : hInner;

    // Inner integral: the first step from t whose error passes.
    evaluateNodes(ray, t, h, n, result.Evaluations);
    if (control.Guard)
    {
      float crossing = firstCrossing(t, h, roundOff, n);
      if (crossing < t + h)
      {
        cutEnd = crossing; // try again up to the kink; the step size itself stays
        n.Known = 1;
        continue;
      }
    }
    float D = simpson(n.Node[0].Tau, n.Node[1].Tau, n.Node[2].Tau, 0.5 * h) +
      simpson(n.Node[2].Tau, n.Node[3].Tau, n.Node[4].Tau, 0.5 * h);
    float S = simpson(n.Node[0].Tau, n.Node[2].Tau, n.Node[4].Tau, h);
    float E = abs(D - S) / AVR_RICHARDSON;
    float weight = control.WeightInner ? T : 1.0;
    if (h > floorStep &&
      (weight * E > control.InnerSlope * h || (control.Guard && guardRefuses(ray, t, h, n))))
    {
      ++result.Rejections;
      hInner = halvedStep(control, h, roundOff);
      halveNodes(n, hInner == 0.5 * h);
      innerSuccesses = 0;
      continue;
    }
    float innerIntegral = max(richardson(D, S, control.SignedReturn), 0.0);
    result.ErrorEstimate += T * E;

    // Outer integral over the accepted inner step; nothing to add where tau vanishes.
    if (!allTauZero(n))
    {
#if AVR_COUPLED
      hOuter = h;
      outerSuccesses = 1;
#endif
      outerIntegral(ray, control, roundOff, t, h, T, n, hOuter, outerSuccesses, color, result);
    }
    T *= exp(-innerIntegral);
    t += h;
    advanceNodes(n);
    cutEnd = ray.T1;
    growAfterSuccess(innerSuccesses, hInner, avr_maxStep);
  }
  if (ray.T1 - t > roundOff)
  {
    result.ErrorEstimate += T; // the light left behind by early termination
    // Unlike on the CPU, a driver may end loops too (llvmpipe: after 65535 iterations of
    // all of a shader's loops together): report it as a truncated ray.
    result.Truncated = result.Truncated || T >= stopT;
  }
  result.Rgba = vec4(color, 1.0 - T);
  return result;
}

avrRayResult integrateRay(avrRay ray)
{
  return integrateAdaptive(ray);
}
