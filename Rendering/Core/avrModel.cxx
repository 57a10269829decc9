#include "avrModel.h"

#include "avrConstants.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace avr
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();
constexpr double NotANumber = std::numeric_limits<double>::quiet_NaN();
} // namespace

//------------------------------------------------------------------------------
bool Volume::Set(const glm::ivec3& dims, const glm::dvec3& origin, const glm::dvec3& spacing,
  std::vector<double> scalars, bool nearest, std::string* error)
{
  if (dims.x < 1 || dims.y < 1 || dims.z < 1)
  {
    *error = "the grid has an empty extent";
    return false;
  }
  const size_t count = static_cast<size_t>(dims.x) * dims.y * dims.z;
  if (scalars.size() != count)
  {
    *error = "the number of scalars does not match the grid";
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    if (!(spacing[k] > 0.0) || !std::isfinite(spacing[k]) || !std::isfinite(origin[k]))
    {
      *error = "the spacing must be positive and finite, the origin finite";
      return false;
    }
  }
  this->Dims = dims;
  this->Origin = origin;
  this->Spacing = spacing;
  this->Nearest = nearest;
  this->Scalars = std::move(scalars);
  for (double& v : this->Scalars)
  {
    if (!std::isfinite(v))
    {
      v = NotANumber;
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    if (dims[k] > 1)
    {
      this->BoundsMin[k] = origin[k];
      this->BoundsMax[k] = origin[k] + (dims[k] - 1) * spacing[k];
    }
    else
    {
      this->BoundsMin[k] = origin[k] - 0.5 * spacing[k];
      this->BoundsMax[k] = origin[k] + 0.5 * spacing[k];
    }
  }
  this->BuildBlocks();
  return true;
}

//------------------------------------------------------------------------------
double Volume::GetVoxelSize() const
{
  return std::min(this->Spacing.x, std::min(this->Spacing.y, this->Spacing.z));
}

//------------------------------------------------------------------------------
double Volume::Sample(const glm::dvec3& index) const
{
  glm::ivec3 i0, i1;
  glm::dvec3 f;
  for (int k = 0; k < 3; ++k)
  {
    if (this->Dims[k] == 1)
    {
      i0[k] = i1[k] = 0;
      f[k] = 0.0;
      continue;
    }
    const double g = std::min(std::max(index[k], 0.0), double(this->Dims[k] - 1));
    if (this->Nearest)
    {
      i0[k] = i1[k] = static_cast<int>(std::floor(g + 0.5));
      f[k] = 0.0;
      continue;
    }
    i0[k] = std::min(static_cast<int>(g), this->Dims[k] - 2);
    i1[k] = i0[k] + 1;
    f[k] = g - i0[k];
  }
  if (this->Nearest)
  {
    return this->Point(i0);
  }
  // Trilinear: a NaN corner makes the whole cell NaN, i.e. transparent.
  const double c00 = glm::mix(this->Point({ i0.x, i0.y, i0.z }), this->Point({ i1.x, i0.y, i0.z }), f.x);
  const double c10 = glm::mix(this->Point({ i0.x, i1.y, i0.z }), this->Point({ i1.x, i1.y, i0.z }), f.x);
  const double c01 = glm::mix(this->Point({ i0.x, i0.y, i1.z }), this->Point({ i1.x, i0.y, i1.z }), f.x);
  const double c11 = glm::mix(this->Point({ i0.x, i1.y, i1.z }), this->Point({ i1.x, i1.y, i1.z }), f.x);
  return glm::mix(glm::mix(c00, c10, f.y), glm::mix(c01, c11, f.y), f.z);
}

//------------------------------------------------------------------------------
void Volume::BuildBlocks()
{
  const glm::ivec3 cells = glm::max(this->Dims - 1, glm::ivec3(1));
  this->BlockCount = (cells + AVR_BLOCK_CELLS - 1) / AVR_BLOCK_CELLS;
  this->Blocks.assign(
    static_cast<size_t>(this->BlockCount.x) * this->BlockCount.y * this->BlockCount.z, BlockRange{});
  for (int bz = 0; bz < this->BlockCount.z; ++bz)
  {
    for (int by = 0; by < this->BlockCount.y; ++by)
    {
      for (int bx = 0; bx < this->BlockCount.x; ++bx)
      {
        const glm::ivec3 b(bx, by, bz);
        const glm::ivec3 lo = b * AVR_BLOCK_CELLS;
        const glm::ivec3 hi = glm::min(lo + AVR_BLOCK_CELLS, this->Dims - 1);
        double vmin = Infinity, vmax = -Infinity;
        glm::dvec3 edge(0.0); // largest |difference| along each axis between finite neighbours
        for (int z = lo.z; z <= hi.z; ++z)
        {
          for (int y = lo.y; y <= hi.y; ++y)
          {
            for (int x = lo.x; x <= hi.x; ++x)
            {
              const glm::ivec3 p(x, y, z);
              const double v = this->Point(p);
              if (std::isnan(v))
              {
                continue;
              }
              vmin = std::min(vmin, v);
              vmax = std::max(vmax, v);
              for (int k = 0; k < 3; ++k)
              {
                if (p[k] < hi[k])
                {
                  glm::ivec3 q = p;
                  ++q[k];
                  const double w = this->Point(q);
                  if (!std::isnan(w))
                  {
                    edge[k] = std::max(edge[k], std::abs(w - v));
                  }
                }
              }
            }
          }
        }
        BlockRange& r =
          this->Blocks[(static_cast<size_t>(bz) * this->BlockCount.y + by) * this->BlockCount.x + bx];
        r.MinScalar = vmin;
        r.MaxScalar = vmax;
        // Inside a cell each partial derivative of the trilinear interpolant is a blend of the
        // cell's edge differences, so |grad s| <= |edge / spacing|. Nearest reconstruction
        // jumps: no slope bound.
        r.MaxSlope = this->Nearest ? Infinity : glm::length(edge / this->Spacing);
      }
    }
  }
}

//------------------------------------------------------------------------------
BlockRange Volume::GetRange(const glm::dvec3& lo, const glm::dvec3& hi) const
{
  const glm::ivec3 last = this->BlockCount - 1;
  const glm::ivec3 b0 = glm::clamp(glm::ivec3(glm::floor(lo / double(AVR_BLOCK_CELLS))), glm::ivec3(0), last);
  const glm::ivec3 b1 = glm::clamp(glm::ivec3(glm::floor(hi / double(AVR_BLOCK_CELLS))), glm::ivec3(0), last);
  BlockRange r{ Infinity, -Infinity, 0.0 };
  for (int z = b0.z; z <= b1.z; ++z)
  {
    for (int y = b0.y; y <= b1.y; ++y)
    {
      for (int x = b0.x; x <= b1.x; ++x)
      {
        const BlockRange& b = this->GetBlock({ x, y, z });
        r.MinScalar = std::min(r.MinScalar, b.MinScalar);
        r.MaxScalar = std::max(r.MaxScalar, b.MaxScalar);
        r.MaxSlope = std::max(r.MaxSlope, b.MaxSlope);
      }
    }
  }
  return r;
}

//------------------------------------------------------------------------------
bool TransferFunction::Set(std::vector<Node> opacity, bool clampOpacity, std::vector<Node> color,
  bool clampColor, double unitDistance, std::string* error)
{
  if (opacity.empty())
  {
    *error = "the scalar opacity function has no nodes";
    return false;
  }
  if (color.empty())
  {
    *error = "the colour transfer function has no nodes";
    return false;
  }
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    *error = "the scalar opacity unit distance must be positive";
    return false;
  }
  auto byX = [](const Node& a, const Node& b) { return a.X < b.X; };
  if (!std::is_sorted(opacity.begin(), opacity.end(), byX) ||
    !std::is_sorted(color.begin(), color.end(), byX))
  {
    *error = "transfer function nodes must be sorted by scalar";
    return false;
  }
  this->OpacityNodes = std::move(opacity);
  this->ColorNodes = std::move(color);
  this->ClampOpacity = clampOpacity;
  this->ClampColor = clampColor;
  this->UnitDistance = unitDistance;

  this->Breakpoints.clear();
  for (const Node& n : this->OpacityNodes)
  {
    this->Breakpoints.push_back(n.X);
  }
  for (const Node& n : this->ColorNodes)
  {
    this->Breakpoints.push_back(n.X);
  }
  for (size_t i = 1; i < this->OpacityNodes.size(); ++i)
  {
    const Node& a = this->OpacityNodes[i - 1];
    const Node& b = this->OpacityNodes[i];
    if ((a.Value.x - AVR_ALPHA_MAX) * (b.Value.x - AVR_ALPHA_MAX) < 0.0)
    {
      this->Breakpoints.push_back(
        a.X + (AVR_ALPHA_MAX - a.Value.x) / (b.Value.x - a.Value.x) * (b.X - a.X));
    }
  }
  std::sort(this->Breakpoints.begin(), this->Breakpoints.end());
  this->Breakpoints.erase(
    std::unique(this->Breakpoints.begin(), this->Breakpoints.end()), this->Breakpoints.end());
  // Where the opacity is zero on both sides of a breakpoint the integrand is zero around it:
  // such a breakpoint changes nothing and is dropped.
  std::vector<double> relevant;
  for (size_t i = 0; i < this->Breakpoints.size(); ++i)
  {
    const double before = i > 0 ? this->Breakpoints[i - 1] : -Infinity;
    const double after = i + 1 < this->Breakpoints.size() ? this->Breakpoints[i + 1] : Infinity;
    if (this->MaxOpacity(before, after) > 0.0)
    {
      relevant.push_back(this->Breakpoints[i]);
    }
  }
  this->Breakpoints = std::move(relevant);
  return true;
}

//------------------------------------------------------------------------------
glm::dvec3 TransferFunction::Evaluate3(const std::vector<Node>& nodes, bool clamp, double s)
{
  if (s < nodes.front().X)
  {
    return clamp ? nodes.front().Value : glm::dvec3(0.0);
  }
  if (s > nodes.back().X)
  {
    return clamp ? nodes.back().Value : glm::dvec3(0.0);
  }
  auto hi = std::upper_bound(
    nodes.begin(), nodes.end(), s, [](double v, const Node& n) { return v < n.X; });
  if (hi == nodes.end())
  {
    return nodes.back().Value;
  }
  const Node& b = *hi;
  const Node& a = *(hi - 1);
  const double w = (s - a.X) / (b.X - a.X);
  return glm::mix(a.Value, b.Value, w);
}

//------------------------------------------------------------------------------
double TransferFunction::Opacity(double s) const
{
  return std::max(Evaluate3(this->OpacityNodes, this->ClampOpacity, s).x, 0.0);
}

//------------------------------------------------------------------------------
double TransferFunction::Tau(double s) const
{
  if (std::isnan(s))
  {
    return 0.0;
  }
  return -std::log1p(-std::min(this->Opacity(s), AVR_ALPHA_MAX)) / this->UnitDistance;
}

//------------------------------------------------------------------------------
glm::dvec3 TransferFunction::Color(double s) const
{
  if (std::isnan(s))
  {
    return glm::dvec3(0.0);
  }
  return Evaluate3(this->ColorNodes, this->ClampColor, s);
}

//------------------------------------------------------------------------------
double TransferFunction::MaxOpacity(double lo, double hi) const
{
  if (!(lo <= hi))
  {
    return 0.0;
  }
  double m = std::max(this->Opacity(lo), this->Opacity(hi));
  for (const Node& n : this->OpacityNodes)
  {
    if (n.X > lo && n.X < hi)
    {
      m = std::max(m, n.Value.x);
    }
  }
  return m;
}

//------------------------------------------------------------------------------
double TransferFunction::BreakpointAbove(double x) const
{
  auto above = std::upper_bound(this->Breakpoints.begin(), this->Breakpoints.end(), x);
  return above != this->Breakpoints.end() ? *above : Infinity;
}

//------------------------------------------------------------------------------
double TransferFunction::BreakpointBelow(double x) const
{
  auto notBelow = std::lower_bound(this->Breakpoints.begin(), this->Breakpoints.end(), x);
  return notBelow != this->Breakpoints.begin() ? *(notBelow - 1) : -Infinity;
}

//------------------------------------------------------------------------------
bool TransferFunction::HasUnseenBreakpoint(
  double lo, double hi, double seenLo, double seenHi) const
{
  return this->HasBreakpointIn(lo, std::min(seenLo, hi)) ||
    this->HasBreakpointIn(std::max(seenHi, lo), hi);
}

//------------------------------------------------------------------------------
bool MakeRay(const Volume& volume, const glm::dvec3& origin, const glm::dvec3& direction, Ray& ray)
{
  ray = Ray{};
  const double length = glm::length(direction);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return false;
  }
  const glm::dvec3 d = direction / length;
  const glm::dvec3 lo = volume.GetBoundsMin();
  const glm::dvec3 hi = volume.GetBoundsMax();
  double t0 = 0.0, t1 = Infinity;
  for (int k = 0; k < 3; ++k)
  {
    if (d[k] == 0.0)
    {
      if (origin[k] < lo[k] || origin[k] > hi[k])
      {
        return false;
      }
      continue;
    }
    double a = (lo[k] - origin[k]) / d[k];
    double b = (hi[k] - origin[k]) / d[k];
    if (a > b)
    {
      std::swap(a, b);
    }
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (!(t1 > t0))
  {
    return false;
  }
  ray.Origin = origin;
  ray.Direction = d;
  ray.T0 = t0;
  ray.T1 = t1;
  ray.IndexOrigin = volume.WorldToIndex(origin);
  ray.IndexDirection = d / volume.GetSpacing();
  return true;
}

} // namespace avr
