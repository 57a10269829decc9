// An image of rays as a vtkRenderer of the same size places them: one per pixel centre, from
// the near plane to the far plane of the camera's projection. Shared by
// vtkAdaptiveVolumeIntegrator and the Python package's CPU path.
#ifndef avrImage_h
#define avrImage_h

#include "avrIntegrator.h"

#include <glm/glm.hpp>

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
RowCost IntegrateRow(const Scene& scene, const Settings& settings, const ImageRays& rays,
  int row, float* rgba, int* evaluations);
} // namespace avr

#endif
