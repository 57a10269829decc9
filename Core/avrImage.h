// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// An image of rays as a vtkRenderer of the same size places them: one per pixel centre, from
// the near plane to the far plane of the camera's projection. Shared by
// vtkAdaptiveVolumeIntegrator and the Python package's CPU path.
#ifndef avrImage_h
#define avrImage_h

#include "avrIntegrator.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace avr
{
struct ImageRays
{
  glm::dmat4 NdcToWorld{ 1.0 }; // the inverse of the camera's composite projection
  int Width = 0;
  int Height = 0;
};

struct RowCost
{
  std::int64_t Evaluations = 0;
  std::int64_t TruncatedRays = 0;
};

/// Empty when the rays are usable, else what is wrong: a projection that is singular or not
/// finite (a camera whose view up is parallel to its direction of projection, or whose
/// position is its focal point).
std::string CheckRays(const ImageRays& rays);

/// Integrates the rays of image row \p row into \p rgba (premultiplied, 4 floats per pixel)
/// and \p evaluations (one per pixel), both for the whole image; rays that miss the volume
/// get zeros.
RowCost IntegrateRow(const Scene& scene, const Settings& settings, const ImageRays& rays, int row,
  float* rgba, int* evaluations);

/// The error of an RGBA image against a reference over the covered pixels: per channel R, G,
/// B, A the fraction above the tolerance (a NaN error counts as above), the largest and the
/// mean error (NaN where one is), the fraction within it in every channel at once, and the
/// image's mean cost per covered ray. The one rule of vtkAdaptiveVolumeImageComparison and of
/// the Python package's compare().
struct ImageError
{
  std::int64_t Covered = 0;
  double FractionAbove[4] = { 0.0, 0.0, 0.0, 0.0 };
  double MaxError[4] = { 0.0, 0.0, 0.0, 0.0 };
  double MeanError[4] = { 0.0, 0.0, 0.0, 0.0 };
  double FractionWithin = 0.0;
  double MeanEvaluations = 0.0;
};

/// Which pixels count where the reference's own evaluations are not at hand: those where
/// either image has alpha.
inline bool EitherHasAlpha(const double image[4], const double reference[4])
{
  return image[3] != 0.0 || reference[3] != 0.0;
}

/// Over \p pixels pixels: \p read(i, p, q) gives pixel i's RGBA of the image (p) and the
/// reference (q), \p covered(i, p, q) whether it counts, \p cost(i) the image's evaluations.
template<class Read, class Covered, class Cost>
ImageError CompareImages(
  std::int64_t pixels, double tolerance, Read read, Covered covered, Cost cost)
{
  ImageError result;
  std::int64_t above[4] = { 0, 0, 0, 0 }, within = 0;
  double sum[4] = { 0.0, 0.0, 0.0, 0.0 }, evaluations = 0.0;
  for (std::int64_t i = 0; i < pixels; ++i)
  {
    double p[4], q[4];
    read(i, p, q);
    if (!covered(i, p, q))
    {
      continue;
    }
    ++result.Covered;
    evaluations += cost(i);
    bool ok = true;
    for (int c = 0; c < 4; ++c)
    {
      const double e = std::abs(p[c] - q[c]);
      sum[c] += e;
      result.MaxError[c] = e != e ? e : std::max(result.MaxError[c], e); // NaN stays
      if (!(e <= tolerance))
      {
        ++above[c];
        ok = false;
      }
    }
    within += ok ? 1 : 0;
  }
  if (result.Covered > 0)
  {
    const double n = static_cast<double>(result.Covered);
    for (int c = 0; c < 4; ++c)
    {
      result.FractionAbove[c] = above[c] / n;
      result.MeanError[c] = sum[c] / n;
    }
    result.FractionWithin = within / n;
    result.MeanEvaluations = evaluations / n;
  }
  return result;
}
} // namespace avr

#endif
