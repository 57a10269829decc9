#include "avrImage.h"

namespace avr
{
//------------------------------------------------------------------------------
RowCost IntegrateRow(const Scene& scene, const Settings& settings, const ImageRays& rays,
  int row, float* rgba, int* evaluations)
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
