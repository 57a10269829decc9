// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The mapper's replacement of VTK's per-sample compositing: it runs once per fragment, in the
// first pass of VTK's marching loop, integrates the whole ray and ends the loop.
void avrCastRay()
{
  avrRay ray;
  avrRayResult r = avrRayResult(vec4(0.0), 0.0, 0, 0, 0, false);
  if (avrMakeRay(ray))
  {
    r = avrIntegrateRay(ray);
  }
#if AVR_OUTPUT_EVALUATIONS
  // Counts instead of colour, added by blending to a black background (alpha 0): evaluations,
  // steps, and -1 for a truncated ray.
  g_fragColor = vec4(float(r.Evaluations), float(r.Steps), r.Truncated ? -1.0 : 0.0, 0.0);
#else
  g_fragColor = r.Rgba;
#endif
  g_exit = true;
}
