// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The Riemann sum on the GPU: the GLSL side of IntegrateRiemann in Core/avrIntegrator.cxx.
// AVR_RIEMANN_STOCK selects VTK's placement (first sample one step in, every step full length),
// else midpoint samples with a clipped last step.

avrRayResult avrIntegrateRiemann(avrRay ray)
{
  avrRayResult result = avrRayResult(vec4(0.0), 0.0, 0, 0, 0, false); // Riemann has no estimate
  float h = avr_riemannStep;
  float stopT = avr_tolerance * AVR_TERMINATION_FRACTION;
  float T = 1.0;
  vec3 color = vec3(0.0);
  float L = ray.T1 - ray.T0;
#if AVR_RIEMANN_STOCK
  // VTK takes the first sample even where it lies beyond the exit.
  int count = max(1, int(floor(L / h * (1.0 + AVR_STEP_ROUND_OFF))));
#else
  int count = int(ceil(L / h * (1.0 - AVR_STEP_ROUND_OFF)));
#endif
  int k = 0;
  for (; k < count && T >= stopT; ++k)
  {
    if (result.Steps >= avr_maxStepsPerRay)
    {
      result.Truncated = true;
      break;
    }
    ++result.Steps;
#if AVR_RIEMANN_STOCK
    float t = ray.T0 + float(k + 1) * h;
    float w = h;
#else
    float a = ray.T0 + float(k) * h;
    float w = min(h, ray.T1 - a);
    float t = a + 0.5 * w;
#endif
    avrSample s = avrEvaluate(ray, t);
    ++result.Evaluations;
    float transmit = exp(-s.Tau * w); // (1 - alpha)^(w / u), VTK's correction
    color += T * (1.0 - transmit) * s.Color;
    T *= transmit;
  }
  // Unlike on the CPU, a driver may end loops too (llvmpipe: after 65535 iterations).
  result.Truncated = result.Truncated || (k < count && T >= stopT);
  result.Rgba = vec4(color, 1.0 - T);
  return result;
}

avrRayResult avrIntegrateRay(avrRay ray)
{
  return avrIntegrateRiemann(ray);
}
