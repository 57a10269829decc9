// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "avrImage.h"

#include <cmath>

namespace avr
{
//------------------------------------------------------------------------------
std::string CheckRays(const ImageRays& rays)
{
  if (rays.Width < 1 || rays.Height < 1)
  {
    return "the image must be at least 1 x 1 (got " + std::to_string(rays.Width) + " x " +
      std::to_string(rays.Height) + ")";
  }
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      if (!std::isfinite(rays.NdcToWorld[c][r]))
      {
        return "the camera's projection cannot be inverted (is its view up parallel to its "
               "direction of projection, or its position its focal point?)";
      }
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
RowCost IntegrateRow(const Scene& scene, const Settings& settings, const ImageRays& rays, int row,
  float* rgba, int* evaluations)
{
  auto unproject = [&rays](double x, double y, double z) {
    const glm::dvec4 p = rays.NdcToWorld * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(p) / p.w;
  };
  RowCost cost;
  const double y = 2.0 * (row + 0.5) / rays.Height - 1.0;
  for (int i = 0; i < rays.Width; ++i)
  {
    const double x = 2.0 * (i + 0.5) / rays.Width - 1.0;
    const glm::dvec3 nearPoint = unproject(x, y, -1.0);
    const glm::dvec3 farPoint = unproject(x, y, 1.0);
    const size_t pixel = static_cast<size_t>(row) * rays.Width + i;
    Ray ray;
    RayResult r;
    if (MakeRay(*scene.Field, nearPoint, farPoint - nearPoint, ray))
    {
      r = IntegrateRay(scene, ray, settings);
    }
    for (int c = 0; c < 4; ++c)
    {
      rgba[4 * pixel + c] = static_cast<float>(r.Rgba[c]);
    }
    evaluations[pixel] = r.Evaluations;
    cost.Evaluations += r.Evaluations;
    cost.TruncatedRays += r.Truncated ? 1 : 0;
  }
  return cost;
}
} // namespace avr
