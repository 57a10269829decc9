// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The paper error control on the GPU, adaptive Simpson as the slides publish it: the GLSL side
// of IntegratePaper in Core/avrIntegrator.cxx, with the same functions in the same
// order. A fix in one is owed to the other.
//
// The mapper defines AVR_COUPLED (the outer step restarts at each inner step, else it keeps
// its own size).

// The step after an accepted one, as the slides: doubled after two successes in a row (the
// process starts as if one had just succeeded), at most h_max.
void avrGrowAfterSuccess(inout int successes, inout float h, float maxStep)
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

// The step after a rejection of h: half of it, at least h_min (the slides: a step at h_min is
// a success).
float avrHalvedStep(float h)
{
  return max(0.5 * h, avr_minStep);
}

// The five equally spaced nodes of a Simpson step [a, a + h]: D uses all five, S nodes 0, 2, 4.
struct avrStepNodes
{
  avrSample Node[5];
  int Known; // bit i: node i is evaluated for the current step
};

float avrSimpson(float f0, float f1, float f2, float h)
{
  return h / 6.0 * (f0 + 4.0 * f1 + f2);
}

vec3 avrSimpson(vec3 f0, vec3 f1, vec3 f2, float h)
{
  return h / 6.0 * (f0 + 4.0 * f1 + f2);
}

// D + E, E = |D - S| / 15: the slides' return value.
float avrRichardson(float d, float s)
{
  return d + abs(d - s) / AVR_RICHARDSON;
}

vec3 avrRichardson(vec3 d, vec3 s)
{
  return d + abs(d - s) / AVR_RICHARDSON;
}

void avrEvaluateNode(avrRay ray, float a, float h, int i, inout avrStepNodes n, inout int evaluations)
{
  if ((n.Known & (1 << i)) == 0)
  {
    n.Node[i] = avrEvaluate(ray, a + 0.25 * h * float(i));
    ++evaluations;
  }
}

void avrEvaluateNodes(avrRay ray, float a, float h, inout avrStepNodes n, inout int evaluations)
{
  avrEvaluateNode(ray, a, h, 0, n, evaluations);
  avrEvaluateNode(ray, a, h, 1, n, evaluations);
  avrEvaluateNode(ray, a, h, 2, n, evaluations);
  avrEvaluateNode(ray, a, h, 3, n, evaluations);
  avrEvaluateNode(ray, a, h, 4, n, evaluations);
  n.Known = AVR_ALL_NODES;
}

// After a rejection the left half's nodes 0, 2, 4 are the old nodes 0, 1, 2 (when h halved).
void avrHalveNodes(inout avrStepNodes n, bool exactHalf)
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
void avrAdvanceNodes(inout avrStepNodes n)
{
  n.Node[0] = n.Node[4];
  n.Known = AVR_FIRST_NODE;
}

bool avrAllTauZero(avrStepNodes n)
{
  return n.Node[0].Tau == 0.0 && n.Node[1].Tau == 0.0 && n.Node[2].Tau == 0.0 &&
    n.Node[3].Tau == 0.0 && n.Node[4].Tau == 0.0;
}

// T at the five nodes of [a, a + h] from T(a) = Ta: the slides' non-adaptive Simpson rule of
// tau from a to each node, which needs tau at two more points.
void avrTransmittanceAtNodes(avrRay ray, float a, float h, avrStepNodes n, float Ta,
  out float T[5], inout int evaluations)
{
  float t0 = n.Node[0].Tau;
  float t1 = n.Node[1].Tau;
  float t2 = n.Node[2].Tau;
  float t3 = n.Node[3].Tau;
  float t4 = n.Node[4].Tau;
  float m1 = avrEvaluate(ray, a + 0.125 * h).Tau;
  float m3 = avrEvaluate(ray, a + 0.375 * h).Tau;
  evaluations += 2;
  T[0] = Ta;
  T[1] = Ta * exp(-avrSimpson(t0, m1, t1, 0.25 * h));
  T[2] = Ta * exp(-avrSimpson(t0, t1, t2, 0.5 * h));
  T[3] = Ta * exp(-avrSimpson(t0, m3, t3, 0.75 * h));
  T[4] = Ta * exp(-avrSimpson(t0, t2, t4, h));
}

// The outer integral of C tau T over the inner step [a, a + H], with T(a) = Ta, in sub-steps
// of its own adaptive size hOut and tolerance slope * hOut, added to color; brightest gets the
// largest colour of their nodes. The inner step's nodes serve its first sub-step when that
// covers the whole inner step.
void avrOuterIntegral(avrRay ray, float slope, float roundOff, float a, float H, float Ta,
  avrStepNodes inner, inout float hOut, inout int outerSuccesses, inout vec3 color,
  inout vec3 brightest, inout avrRayResult result)
{
  float b = a + H;
  // A step at h_min passes; the margin is the one the step ends snap with.
  float floorStep = avr_minStep + roundOff;
  avrStepNodes n = inner;
  if (H > hOut + roundOff)
  {
    n.Known = AVR_FIRST_NODE; // the first sub-step is shorter: only its start is shared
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
    avrEvaluateNodes(ray, x, g, n, result.Evaluations);
    float T[5];
    avrTransmittanceAtNodes(ray, x, g, n, Tx, T, result.Evaluations);
    vec3 f[5];
    f[0] = n.Node[0].Color * (n.Node[0].Tau * T[0]);
    f[1] = n.Node[1].Color * (n.Node[1].Tau * T[1]);
    f[2] = n.Node[2].Color * (n.Node[2].Tau * T[2]);
    f[3] = n.Node[3].Color * (n.Node[3].Tau * T[3]);
    f[4] = n.Node[4].Color * (n.Node[4].Tau * T[4]);
    vec3 D = avrSimpson(f[0], f[1], f[2], 0.5 * g) + avrSimpson(f[2], f[3], f[4], 0.5 * g);
    vec3 S = avrSimpson(f[0], f[2], f[4], g);
    vec3 e = abs(D - S) / AVR_RICHARDSON;
    float E = max(e.x, max(e.y, e.z));
    if (g > floorStep && E > slope * g)
    {
      ++result.Rejections;
      hOut = avrHalvedStep(g);
      avrHalveNodes(n, hOut == 0.5 * g);
      outerSuccesses = 0;
      continue;
    }
    color += avrRichardson(D, S);
    brightest = max(brightest, max(max(max(n.Node[0].Color, n.Node[1].Color),
      max(n.Node[2].Color, n.Node[3].Color)), n.Node[4].Color));
    result.ErrorEstimate += E;
    Tx = T[4];
    x += g;
    avrAdvanceNodes(n);
    avrGrowAfterSuccess(outerSuccesses, hOut, avr_maxStep);
  }
}

avrRayResult avrIntegratePaper(avrRay ray)
{
  avrRayResult result = avrRayResult(vec4(0.0), 0.0, 0, 0, 0, false);
  float L = ray.T1 - ray.T0;
  // The slides halve and double epsilon with h; tying it to h says the same and stays bounded
  // where h is clamped at h_max.
  float slope = avr_tolerance / avr_initialStep;
  float stopT = avr_tolerance * AVR_TERMINATION_FRACTION;
  float roundOff = AVR_STEP_ROUND_OFF * L;
  // A step at h_min passes; the margin is the one the step ends snap with.
  float floorStep = avr_minStep + roundOff;

  float t = ray.T0;
  float T = 1.0;
  vec3 color = vec3(0.0);
  float hInner = min(avr_initialStep, L);
  float hOuter = hInner;
  vec3 brightest = vec3(0.0); // the largest colour of the outer steps' nodes
  int innerSuccesses = 1; // as the slides: the first success already doubles
  int outerSuccesses = 1;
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
    float h = (ray.T1 - t <= hInner + roundOff) ? ray.T1 - t : hInner;

    // Inner integral: the first step from t whose error passes.
    avrEvaluateNodes(ray, t, h, n, result.Evaluations);
    float D = avrSimpson(n.Node[0].Tau, n.Node[1].Tau, n.Node[2].Tau, 0.5 * h) +
      avrSimpson(n.Node[2].Tau, n.Node[3].Tau, n.Node[4].Tau, 0.5 * h);
    float S = avrSimpson(n.Node[0].Tau, n.Node[2].Tau, n.Node[4].Tau, h);
    float E = abs(D - S) / AVR_RICHARDSON;
    if (h > floorStep && E > slope * h)
    {
      ++result.Rejections;
      hInner = avrHalvedStep(h);
      avrHalveNodes(n, hInner == 0.5 * h);
      innerSuccesses = 0;
      continue;
    }
    float innerIntegral = max(avrRichardson(D, S), 0.0);
    result.ErrorEstimate += T * E;

    // Outer integral over the accepted inner step; nothing to add where tau vanishes.
    if (!avrAllTauZero(n))
    {
#if AVR_COUPLED
      hOuter = h;
      outerSuccesses = 1;
#endif
      avrOuterIntegral(ray, slope, roundOff, t, h, T, n, hOuter, outerSuccesses, color,
        brightest, result);
    }
    T *= exp(-innerIntegral);
    t += h;
    avrAdvanceNodes(n);
    avrGrowAfterSuccess(innerSuccesses, hInner, avr_maxStep);
  }
  if (ray.T1 - t > roundOff)
  {
    result.ErrorEstimate += T; // the light left behind by early termination
    // Unlike on the CPU, a driver may end loops too (llvmpipe: after 65535 iterations of
    // all of a shader's loops together): report it as a truncated ray.
    result.Truncated = result.Truncated || T >= stopT;
  }
  // No more light than the ray absorbs in its brightest colour: where tau h >> 1 the outer
  // rule overshoots that by orders of magnitude (elsewhere this is the scheme as published).
  result.Rgba = vec4(min(color, (1.0 - T) * brightest), 1.0 - T);
  return result;
}

avrRayResult avrIntegrateRay(avrRay ray)
{
  return avrIntegratePaper(ray);
}
