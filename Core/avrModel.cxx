// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "avrModel.h"

#include "avrConstants.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <type_traits>

namespace avr
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();
constexpr double NotANumber = std::numeric_limits<double>::quiet_NaN();

// Empty if every node of the function is finite, else which one is not.
std::string NonFiniteNode(
  const std::vector<TransferFunction::Node>& nodes, int values, const char* what)
{
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    const TransferFunction::Node& n = nodes[i];
    bool finite = std::isfinite(n.X);
    for (int c = 0; c < values; ++c)
    {
      finite = finite && std::isfinite(n.Value[c]);
    }
    if (!finite)
    {
      std::ostringstream text;
      text << what << " node " << i << " is not finite (x = " << n.X << ", value = " << n.Value.x;
      for (int c = 1; c < values; ++c)
      {
        text << ", " << n.Value[c];
      }
      text << ")";
      return text.str();
    }
  }
  return std::string();
}

// True if a node's value lies outside [0, 1] in one of its first \p values components.
bool OutsideUnit(const std::vector<TransferFunction::Node>& nodes, int values)
{
  for (const TransferFunction::Node& n : nodes)
  {
    for (int c = 0; c < values; ++c)
    {
      if (n.Value[c] < 0.0 || n.Value[c] > 1.0)
      {
        return true;
      }
    }
  }
  return false;
}

// |x|, or infinity where a difference of values met a non-finite one (NaN).
double magnitudeOrInfinity(double x)
{
  return std::isnan(x) ? Infinity : std::abs(x);
}

// A scalar as the model reads it: non-finite values are NaN.
template<class T>
double ValueOf(T v)
{
  if constexpr (std::is_floating_point_v<T>)
  {
    return std::isfinite(v) ? static_cast<double>(v) : NotANumber;
  }
  else
  {
    return static_cast<double>(v);
  }
}

// Set()'s refusals, worded as the VTK classes and the Python package report them.
bool Refuse(std::string* error, const char* what, const std::string& why)
{
  *error = std::string("Unusable ") + what + ": " + why + ".";
  return false;
}
} // namespace

//------------------------------------------------------------------------------
bool ScalarTypeOf(bool floating, bool isSigned, size_t bytes, ScalarType* type)
{
  if (floating)
  {
    if (bytes == 4 || bytes == 8)
    {
      *type = bytes == 4 ? ScalarType::Float32 : ScalarType::Float64;
      return true;
    }
    return false;
  }
  const ScalarType signedTypes[4] = { ScalarType::Int8, ScalarType::Int16, ScalarType::Int32,
    ScalarType::Int64 };
  const ScalarType unsignedTypes[4] = { ScalarType::UInt8, ScalarType::UInt16, ScalarType::UInt32,
    ScalarType::UInt64 };
  for (int k = 0; k < 4; ++k)
  {
    if (bytes == size_t(1) << k)
    {
      *type = isSigned ? signedTypes[k] : unsignedTypes[k];
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
template<class F>
decltype(auto) Volume::WithScalars(F&& f) const
{
  const void* d = this->Scalars.Data;
  switch (this->Scalars.Type)
  {
    case ScalarType::Int8:
      return f(static_cast<const std::int8_t*>(d));
    case ScalarType::UInt8:
      return f(static_cast<const std::uint8_t*>(d));
    case ScalarType::Int16:
      return f(static_cast<const std::int16_t*>(d));
    case ScalarType::UInt16:
      return f(static_cast<const std::uint16_t*>(d));
    case ScalarType::Int32:
      return f(static_cast<const std::int32_t*>(d));
    case ScalarType::UInt32:
      return f(static_cast<const std::uint32_t*>(d));
    case ScalarType::Int64:
      return f(static_cast<const std::int64_t*>(d));
    case ScalarType::UInt64:
      return f(static_cast<const std::uint64_t*>(d));
    case ScalarType::Float32:
      return f(static_cast<const float*>(d));
    case ScalarType::Float64:
    default:
      return f(static_cast<const double*>(d));
  }
}

//------------------------------------------------------------------------------
bool Volume::Set(const glm::ivec3& dims, const glm::dvec3& origin, const glm::dvec3& spacing,
  std::vector<double> scalars, bool nearest, std::string* error)
{
  auto owned = std::make_shared<std::vector<double>>(std::move(scalars));
  return this->Set(dims, origin, spacing,
    ScalarArray{ owned->data(), owned->size(), ScalarType::Float64, owned }, nearest, error);
}

//------------------------------------------------------------------------------
std::string InputProblem(const InputTraits& input)
{
  if (input.Empty)
  {
    return "The input's extent is empty.";
  }
  if (!input.HasScalars)
  {
    return "The input has no point scalars.";
  }
  if (input.Components != 1)
  {
    return "The input scalars \"" + input.ScalarsName + "\" have " +
      std::to_string(input.Components) + " components; exactly one is supported.";
  }
  if (input.Oriented)
  {
    return "Oriented image data (a direction matrix other than identity) is not supported.";
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool Volume::Set(const glm::ivec3& dims, const glm::dvec3& origin, const glm::dvec3& spacing,
  ScalarArray scalars, bool nearest, std::string* error)
{
  if (dims.x < 1 || dims.y < 1 || dims.z < 1)
  {
    return Refuse(error, "input", "the grid has an empty extent");
  }
  if (!scalars.Data || scalars.Count != static_cast<size_t>(dims.x) * dims.y * dims.z)
  {
    return Refuse(error, "input", "the number of scalars does not match the grid");
  }
  for (int k = 0; k < 3; ++k)
  {
    if (!(spacing[k] > 0.0) || !std::isfinite(spacing[k]) || !std::isfinite(origin[k]))
    {
      return Refuse(error, "input", "the spacing must be positive and finite, the origin finite");
    }
  }
  this->Dims = dims;
  this->Origin = origin;
  this->Spacing = spacing;
  this->Nearest = nearest;
  this->WholeSet = false;
  this->Scalars = std::move(scalars);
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
  this->WithScalars([this](const auto* values) { this->BuildBlocksIn(values); });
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
  return this->WithScalars(
    [this, &index](const auto* values) { return this->SampleIn(values, index); });
}

//------------------------------------------------------------------------------
template<class T>
double Volume::SampleIn(const T* values, const glm::dvec3& index) const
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
      i0[k] = i1[k] = static_cast<int>(FloorOf(g + 0.5));
      f[k] = 0.0;
      continue;
    }
    i0[k] = std::min(static_cast<int>(g), this->Dims[k] - 2);
    i1[k] = i0[k] + 1;
    f[k] = g - i0[k];
  }
  auto at = [this, values](int x, int y, int z) {
    return ValueOf(values[this->Offset({ x, y, z })]);
  };
  if (this->Nearest)
  {
    return at(i0.x, i0.y, i0.z);
  }
  // Trilinear: a NaN corner makes the whole cell NaN, i.e. transparent.
  const double c00 = glm::mix(at(i0.x, i0.y, i0.z), at(i1.x, i0.y, i0.z), f.x);
  const double c10 = glm::mix(at(i0.x, i1.y, i0.z), at(i1.x, i1.y, i0.z), f.x);
  const double c01 = glm::mix(at(i0.x, i0.y, i1.z), at(i1.x, i0.y, i1.z), f.x);
  const double c11 = glm::mix(at(i0.x, i1.y, i1.z), at(i1.x, i1.y, i1.z), f.x);
  return glm::mix(glm::mix(c00, c10, f.y), glm::mix(c01, c11, f.y), f.z);
}

//------------------------------------------------------------------------------
ChordDeviation Volume::LineDeviation(const BlockRange& blocks, const glm::dvec3& direction,
  const glm::dvec3& from, const glm::dvec3& to, double d)
{
  const glm::dvec3 w = glm::abs(direction);
  ChordDeviation deviation{
    2.0 * blocks.MaxCross * (w.x * w.y + w.x * w.z + w.y * w.z) * d * d / 8.0, 0.0
  };
  for (int k = 0; k < 3; ++k)
  {
    const double faces = std::abs(FloorOf(to[k]) - FloorOf(from[k]));
    if (faces > 0.0)
    {
      deviation.Kinks += faces * blocks.MaxKink[k] * w[k] * d / 4.0;
    }
  }
  // An unbounded block times zero.
  for (double* share : { &deviation.Bend, &deviation.Kinks })
  {
    *share = std::isnan(*share) ? Infinity : *share;
  }
  return deviation;
}

//------------------------------------------------------------------------------
template<class T>
void Volume::BuildBlocksIn(const T* values)
{
  auto at = [this, values](const glm::ivec3& p) { return ValueOf(values[this->Offset(p)]); };
  const glm::ivec3 cells = glm::max(this->Dims - 1, glm::ivec3(1));
  this->BlockCount = (cells + AVR_BLOCK_CELLS - 1) / AVR_BLOCK_CELLS;
  this->Blocks.assign(
    static_cast<size_t>(this->BlockCount.x) * this->BlockCount.y * this->BlockCount.z,
    BlockRange{});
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
        // Largest |second difference| along each axis at the nodes of the faces the block's
        // cells share (its own faces too), and largest |cross difference| of its cells' faces;
        // infinite where a value is not finite.
        glm::dvec3 kink(0.0);
        double cross = 0.0;
        for (int z = lo.z; z <= hi.z; ++z)
        {
          for (int y = lo.y; y <= hi.y; ++y)
          {
            for (int x = lo.x; x <= hi.x; ++x)
            {
              const glm::ivec3 p(x, y, z);
              const double v = at(p);
              if (std::isnan(v))
              {
                continue;
              }
              vmin = std::min(vmin, v);
              vmax = std::max(vmax, v);
              for (int k = 0; k < 3; ++k)
              {
                glm::ivec3 q = p, o = p;
                ++q[k];
                --o[k];
                if (p[k] < hi[k])
                {
                  const double w = at(q);
                  if (!std::isnan(w))
                  {
                    edge[k] = std::max(edge[k], std::abs(w - v));
                  }
                  // The cross difference of the face of the cell at p spanned by axes k and
                  // k + 1.
                  glm::ivec3 r = p, c = q;
                  const int j = (k + 1) % 3;
                  ++r[j];
                  ++c[j];
                  if (p[j] < hi[j])
                  {
                    cross = std::max(cross, magnitudeOrInfinity(at(c) - at(q) - at(r) + v));
                  }
                }
                if (p[k] > 0 && p[k] + 1 < this->Dims[k])
                {
                  kink[k] = std::max(kink[k], magnitudeOrInfinity(at(q) - 2.0 * v + at(o)));
                }
              }
            }
          }
        }
        BlockRange& r =
          this
            ->Blocks[(static_cast<size_t>(bz) * this->BlockCount.y + by) * this->BlockCount.x + bx];
        r.MinScalar = vmin;
        r.MaxScalar = vmax;
        // Inside a cell each partial derivative of the trilinear interpolant is a blend of the
        // cell's edge differences, so |grad s| <= |edge / spacing|. Nearest reconstruction
        // jumps: no slope bound.
        r.MaxSlope = this->Nearest ? Infinity : glm::length(edge / this->Spacing);
        r.MaxKink = this->Nearest ? glm::dvec3(Infinity) : kink;
        r.MaxCross = this->Nearest ? Infinity : cross;
      }
    }
  }
}

//------------------------------------------------------------------------------
std::string TransferReadingWarning(bool nodesBend, bool colorSpaceNotRgb)
{
  std::string text;
  if (colorSpaceNotRgb)
  {
    text = "The colour transfer function interpolates in a space other than RGB; this model "
           "interpolates RGB linearly between its nodes.";
  }
  if (nodesBend)
  {
    text += std::string(text.empty() ? "" : " ") +
      "Transfer-function nodes with a midpoint other than 0.5 or a non-zero sharpness are joined "
      "linearly by this model.";
  }
  return text;
}

//------------------------------------------------------------------------------
bool TransferFunction::Set(std::vector<Node> opacity, bool clampOpacity, std::vector<Node> color,
  bool clampColor, double unitDistance, std::string* error)
{
  if (opacity.empty())
  {
    return Refuse(error, "volume property", "the scalar opacity function has no nodes");
  }
  if (color.empty())
  {
    return Refuse(error, "volume property", "the colour transfer function has no nodes");
  }
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    return Refuse(error, "volume property", "the scalar opacity unit distance must be positive");
  }
  for (const std::string& nonFinite : { NonFiniteNode(opacity, 1, "the scalar opacity function's"),
         NonFiniteNode(color, 3, "the colour transfer function's") })
  {
    if (!nonFinite.empty())
    {
      return Refuse(error, "volume property", nonFinite);
    }
  }
  auto byX = [](const Node& a, const Node& b) { return a.X < b.X; };
  if (!std::is_sorted(opacity.begin(), opacity.end(), byX) ||
    !std::is_sorted(color.begin(), color.end(), byX))
  {
    return Refuse(error, "volume property", "transfer function nodes must be sorted by scalar");
  }
  this->Warning.clear();
  if (OutsideUnit(opacity, 1))
  {
    this->Warning += "Opacity nodes outside [0, 1] are clamped to it between the nodes. ";
  }
  if (OutsideUnit(color, 3))
  {
    this->Warning += "Colour nodes outside [0, 1] are clamped to it between the nodes. ";
  }
  if (!this->Warning.empty())
  {
    this->Warning.pop_back();
  }
  this->OpacityNodes = std::move(opacity);
  this->ColorNodes = std::move(color);
  this->ClampOpacity = clampOpacity;
  this->ClampColor = clampColor;
  this->UnitDistance = unitDistance;

  this->BuildPieces();
  // Where the opacity is zero on both sides of a knot the integrand is zero around it: such a
  // knot changes nothing, and is no breakpoint.
  std::vector<double> relevant;
  for (size_t i = 1; i < this->Pieces.size(); ++i)
  {
    const double before = this->Pieces[i - 1].X,
                 after = i + 1 < this->Pieces.size() ? this->Pieces[i + 1].X : Infinity;
    if (this->MaxOpacity(i > 1 ? before : -Infinity, after) > 0.0)
    {
      relevant.push_back(this->Pieces[i].X);
    }
  }
  this->Breakpoints = std::move(relevant);
  return true;
}

//------------------------------------------------------------------------------
void TransferFunction::PieceIntegrals(
  const Piece& piece, double y, double& tauAt, double& tau, glm::dvec3& emission) const
{
  if (piece.Slope == 0.0)
  {
    tauAt = piece.Tau;
    tau = y * piece.Tau;
    emission = piece.Color * tau + piece.ColorSlope * (0.5 * y * tau);
    return;
  }
  // Along the piece 1 - alpha = (1 - Alpha)(1 - q x), x = (s - X) / y in [0, 1], so that
  // tau = Tau - ln(1 - q x) / u.
  const double q = piece.Slope * y / (1.0 - piece.Alpha);
  double log, mean, moment; // -ln(1 - q), int_0^1 -ln(1 - q x) dx, and with x dx
  if (std::abs(q) < AVR_SERIES_BELOW)
  {
    // sum q^n / n, q^n / (n (n + 1)), q^n / (n (n + 2)), n = 1..12, by Horner's rule.
    log = mean = moment = 0.0;
    for (int n = 12; n >= 1; --n)
    {
      log = q * (1.0 / n + log);
      mean = q * (1.0 / (n * (n + 1.0)) + mean);
      moment = q * (1.0 / (n * (n + 2.0)) + moment);
    }
  }
  else
  {
    const double p = 1.0 - q;
    log = -std::log1p(-q);
    mean = 1.0 - p * log / q;
    moment = (0.75 - p * log - p + 0.5 * p * p * log + 0.25 * p * p) / (q * q);
  }
  const double u = this->UnitDistance;
  tauAt = piece.Tau + log / u;
  tau = y * (piece.Tau + mean / u);
  emission = piece.Color * tau + piece.ColorSlope * (y * y * (0.5 * piece.Tau + moment / u));
}

//------------------------------------------------------------------------------
void TransferFunction::BuildPieces()
{
  std::vector<double> knots;
  for (const Node& n : this->OpacityNodes)
  {
    knots.push_back(n.X);
  }
  for (const Node& n : this->ColorNodes)
  {
    knots.push_back(n.X);
  }
  // Where the opacity crosses 0 or AVR_ALPHA_MAX, or a colour channel 0 or 1, a clamp bends it.
  auto crossings = [&knots](const std::vector<Node>& nodes, int values, double low, double high) {
    for (size_t i = 1; i < nodes.size(); ++i)
    {
      const Node& a = nodes[i - 1];
      const Node& b = nodes[i];
      for (int c = 0; c < values; ++c)
      {
        for (double level : { low, high })
        {
          if ((a.Value[c] - level) * (b.Value[c] - level) < 0.0)
          {
            knots.push_back(a.X + (level - a.Value[c]) / (b.Value[c] - a.Value[c]) * (b.X - a.X));
          }
        }
      }
    }
  };
  crossings(this->OpacityNodes, 1, 0.0, AVR_ALPHA_MAX);
  crossings(this->ColorNodes, 3, 0.0, 1.0);
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  const double u = this->UnitDistance;
  auto alpha = [this](double s) { return std::min(this->Opacity(s), AVR_ALPHA_MAX); };
  auto color = [this](double s) { return this->Color(s); };
  auto tauOf = [u](double a) { return -std::log1p(-a) / u; };
  this->Pieces.clear();
  // The pieces are read at points within, never at a knot (which may be a jump). The one
  // before the first knot and the one after the last are constant.
  const double front = knots.front(), back = knots.back();
  const double before = alpha(front - 1.0);
  this->Pieces.push_back(Piece{ front, before, 0.0, color(front - 1.0), glm::dvec3(0.0),
    tauOf(before), tauOf(before), tauOf(before), 0.0, 0.0, glm::dvec3(0.0) });
  for (size_t i = 0; i < knots.size(); ++i)
  {
    Piece p{ knots[i], 0.0, 0.0, glm::dvec3(0.0), glm::dvec3(0.0), 0.0, 0.0, 0.0, 0.0, 0.0,
      glm::dvec3(0.0) };
    double end; // alpha at the piece's end
    if (i + 1 < knots.size())
    {
      const double w = knots[i + 1] - knots[i];
      const double a1 = alpha(knots[i] + 0.25 * w), a3 = alpha(knots[i] + 0.75 * w);
      const glm::dvec3 c1 = color(knots[i] + 0.25 * w), c3 = color(knots[i] + 0.75 * w);
      p.Slope = (a3 - a1) / (0.5 * w);
      p.ColorSlope = (c3 - c1) / (0.5 * w);
      p.Alpha = a1 - 0.25 * w * p.Slope;
      p.Color = c1 - 0.25 * w * p.ColorSlope;
      end = p.Alpha + p.Slope * w;
    }
    else
    {
      p.Alpha = end = alpha(back + 1.0);
      p.Color = color(back + 1.0);
    }
    end = std::min(std::max(end, 0.0), AVR_ALPHA_MAX);
    p.Tau = tauOf(p.Alpha);
    p.EndTau = tauOf(end);
    p.MaxTau = std::max(p.Tau, p.EndTau);
    // dtau/ds = Slope / (u (1 - alpha)), largest at the more opaque end.
    p.TauSlope = std::abs(p.Slope) / (u * (1.0 - std::max(p.Alpha, end)));
    const Piece& last = this->Pieces.back();
    if (i > 0)
    {
      double tauAt, tau;
      glm::dvec3 emission;
      this->PieceIntegrals(last, p.X - last.X, tauAt, tau, emission);
      p.TauBefore = last.TauBefore + tau;
      p.EmissionBefore = last.EmissionBefore + emission;
    }
    this->Pieces.push_back(p);
  }
  // The pieces' starts, for PieceOf, and the sparse table of MaxTau over runs of 2^k pieces.
  this->MaxTauTable.assign(1, std::vector<double>());
  this->Starts.clear();
  for (const Piece& p : this->Pieces)
  {
    this->MaxTauTable[0].push_back(p.MaxTau);
    this->Starts.push_back(p.X);
  }
  for (size_t run = 2; run <= this->Pieces.size(); run *= 2)
  {
    const std::vector<double>& below = this->MaxTauTable.back();
    std::vector<double> level(this->Pieces.size() - run + 1);
    for (size_t i = 0; i < level.size(); ++i)
    {
      level[i] = std::max(below[i], below[i + run / 2]);
    }
    this->MaxTauTable.push_back(std::move(level));
  }
}

//------------------------------------------------------------------------------
int TransferFunction::PieceOf(double s) const
{
  // The last piece whose start is <= s; the first piece reaches to -infinity.
  auto after = std::upper_bound(this->Starts.begin() + 1, this->Starts.end(), s);
  return static_cast<int>(after - this->Starts.begin()) - 1;
}

//------------------------------------------------------------------------------
TransferFunction::Point TransferFunction::At(double s, int hint) const
{
  Point p{ s, 0.0, glm::dvec3(0.0), -1, 0.0, 0.0, glm::dvec3(0.0) };
  if (std::isnan(s))
  {
    return p; // non-finite data is transparent
  }
  p.Piece = this->PieceOf(s, hint);
  const Piece& piece = this->Pieces[p.Piece];
  p.Offset = s - piece.X;
  p.Color = this->ColorOnPiece(p.Piece, s);
  this->PieceIntegrals(piece, p.Offset, p.Tau, p.TauIntegral, p.EmissionIntegral);
  return p;
}

//------------------------------------------------------------------------------
void TransferFunction::SegmentMeans(
  const Point& p, const Point& q, double& tau, glm::dvec3& emission) const
{
  if (p.Piece < 0 || q.Piece < 0)
  {
    // Undefined data at an end: the segment is transparent.
    tau = 0.0;
    emission = glm::dvec3(0.0);
    return;
  }
  const double ds = q.Scalar - p.Scalar;
  // The integrals grow with the offsets into the pieces: where a run is within
  // AVR_MEANS_FALLBACK of them, their difference would lose the digits the quotient divides
  // by, and the trapezoid rule in s takes the run instead (TrapezoidMeans).
  if (p.Piece == q.Piece)
  {
    if (std::abs(ds) <= AVR_MEANS_FALLBACK * std::max(std::abs(p.Offset), std::abs(q.Offset)))
    {
      this->TrapezoidMeans(p.Tau, p.Color, q.Tau, q.Color, tau, emission);
    }
    else
    {
      tau = (q.TauIntegral - p.TauIntegral) / ds;
      emission = (q.EmissionIntegral - p.EmissionIntegral) / ds;
    }
    tau = std::max(tau, 0.0);
    emission = glm::max(emission, glm::dvec3(0.0));
    return;
  }
  // Across knots, which the trapezoid cannot see (measured: over a run from far into a piece
  // across knots it took an alpha = 1 band's edge for 6% less optical depth than it has, and
  // missed epsilon = 0.001 by 8.6 times once steps across sharp knots were accepted): the rest
  // of the lower end's piece, the pieces between whole, and the higher end's from its start.
  // The rest is its piece's integral less the lower end's, which loses the digits the offset
  // has over the rest: where the rest is within AVR_MEANS_FALLBACK of the offset, the trapezoid
  // rule takes it (measured: taken as the difference, s nearly still at a knot far into a piece
  // made four random scenes of 12,000 miss epsilon, by up to 5.2 times).
  const Point& lo = ds > 0.0 ? p : q;
  const Point& hi = ds > 0.0 ? q : p;
  const Piece& piece = this->Pieces[lo.Piece];
  const Piece& next = this->Pieces[lo.Piece + 1];
  const double rest = next.X - lo.Scalar;
  double restTau;
  glm::dvec3 restEmission;
  if (rest <= AVR_MEANS_FALLBACK * std::abs(lo.Offset))
  {
    this->TrapezoidMeans(
      lo.Tau, lo.Color, piece.EndTau, this->ColorOnPiece(lo.Piece, next.X), restTau, restEmission);
    restTau *= rest;
    restEmission *= rest;
  }
  else
  {
    restTau = next.TauBefore - piece.TauBefore - lo.TauIntegral;
    restEmission = next.EmissionBefore - piece.EmissionBefore - lo.EmissionIntegral;
  }
  const Piece& last = this->Pieces[hi.Piece];
  tau =
    std::max((restTau + (last.TauBefore - next.TauBefore) + hi.TauIntegral) / std::abs(ds), 0.0);
  emission =
    glm::max((restEmission + (last.EmissionBefore - next.EmissionBefore) + hi.EmissionIntegral) /
        std::abs(ds),
      glm::dvec3(0.0));
}

//------------------------------------------------------------------------------
void TransferFunction::TrapezoidMeans(double tauP, const glm::dvec3& colorP, double tauQ,
  const glm::dvec3& colorQ, double& tau, glm::dvec3& emission) const
{
  // Corrected by its leading error term (Euler-Maclaurin, -ds (f'(q) - f'(p)) / 12: where
  // 1 - alpha runs linearly, ds tau' is u dtau^2 at either end to first order, with dtau =
  // tau(q) - tau(p)), which is not small where tau curves fast, towards AVR_ALPHA_MAX
  // (measured: epsilon = 1e-6 missed by 2.7 times on a spike's slope just past its peak).
  const double u = this->UnitDistance, dTau = tauQ - tauP;
  tau = 0.5 * (tauP + tauQ) - u * dTau * dTau / 12.0;
  emission = 0.5 * (tauP * colorP + tauQ * colorQ) -
    (2.0 * dTau * (colorQ - colorP) + 0.5 * u * dTau * dTau * (colorP + colorQ)) / 12.0;
}

//------------------------------------------------------------------------------
double TransferFunction::TauOnPiece(int piece, double s) const
{
  const Piece& p = this->Pieces[piece];
  const double alpha = std::min(std::max(p.Alpha + p.Slope * (s - p.X), 0.0), AVR_ALPHA_MAX);
  return -std::log1p(-alpha) / this->UnitDistance;
}

//------------------------------------------------------------------------------
double TransferFunction::MaxTau(double lo, double hi, int first, int last) const
{
  double m = std::max(this->TauOnPiece(first, lo), this->TauOnPiece(last, hi));
  if (last > first)
  {
    m = std::max(m, std::max(this->Pieces[first].EndTau, this->Pieces[last].Tau));
  }
  if (last > first + 1)
  {
    // Pieces first + 1 .. last - 1: two runs of 2^level pieces cover them.
    const int count = last - first - 1;
    int level = 0;
    while ((2 << level) <= count)
    {
      ++level;
    }
    const std::vector<double>& runs = this->MaxTauTable[level];
    m = std::max(m, std::max(runs[first + 1], runs[last - (1 << level)]));
  }
  return m;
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
  return glm::clamp(Evaluate3(this->ColorNodes, this->ClampColor, s), 0.0, 1.0);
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
bool TransferFunction::HasUnseenBreakpoint(double lo, double hi, double seenLo, double seenHi) const
{
  return this->HasBreakpointIn(lo, std::min(seenLo, hi)) ||
    this->HasBreakpointIn(std::max(seenHi, lo), hi);
}

//------------------------------------------------------------------------------
namespace
{
// Clips [t0, t1] of origin + t * d to the box [lo, hi]; false if nothing is left.
bool clipToBox(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dvec3& origin,
  const glm::dvec3& d, double& t0, double& t1)
{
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
  return t1 > t0;
}
} // namespace

bool MakeRay(const Volume& volume, const glm::dvec3& origin, const glm::dvec3& direction, Ray& ray)
{
  ray = Ray{};
  const double length = glm::length(direction);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return false;
  }
  const glm::dvec3 d = direction / length;
  double t0 = 0.0, t1 = Infinity;
  if (!clipToBox(volume.GetBoundsMin(), volume.GetBoundsMax(), origin, d, t0, t1))
  {
    return false;
  }
  ray.Origin = origin;
  ray.Direction = d;
  ray.T0 = t0;
  ray.T1 = t1;
  ray.BudgetLength = t1 - t0;
  if (volume.HasWholeBounds())
  {
    double w0 = 0.0, w1 = Infinity;
    if (clipToBox(volume.GetWholeBoundsMin(), volume.GetWholeBoundsMax(), origin, d, w0, w1))
    {
      ray.BudgetLength = std::max(ray.BudgetLength, w1 - w0);
    }
  }
  ray.IndexOrigin = volume.WorldToIndex(origin);
  ray.IndexDirection = d / volume.GetSpacing();
  return true;
}

//------------------------------------------------------------------------------
void SceneIndex::Build(const Volume& field, const TransferFunction& transfer)
{
  this->BlockCount = field.GetBlockCount();
  double steepest = 0.0;                         // the field's largest finite slope bound
  double lowest = Infinity, highest = -Infinity; // the field's scalar range
  for (int z = 0; z < this->BlockCount.z; ++z)
  {
    for (int y = 0; y < this->BlockCount.y; ++y)
    {
      for (int x = 0; x < this->BlockCount.x; ++x)
      {
        const BlockRange& b = field.GetBlock({ x, y, z });
        if (std::isfinite(b.MaxSlope))
        {
          steepest = std::max(steepest, b.MaxSlope);
        }
        lowest = std::min(lowest, b.MinScalar);
        highest = std::max(highest, b.MaxScalar);
      }
    }
  }
  // A piece is sharp where |dtau/ds| * steepest * voxel^2 exceeds AVR_SHARP_DEPTH_CHANGE, or
  // its colour's change over a voxel of travel, times a voxel's absorption, exceeds
  // AVR_SHARP_COLOR_CHANGE; a knot is sharp where it ends a sharp piece or tau jumps there.
  const std::vector<TransferFunction::Piece>& pieces = transfer.GetPieces();
  const double voxel = field.GetVoxelSize();
  const double sharpSlope =
    steepest > 0.0 ? AVR_SHARP_DEPTH_CHANGE / (steepest * voxel * voxel) : Infinity;
  auto sharpColor = [steepest, voxel](const TransferFunction::Piece& p) {
    const glm::dvec3 slope = glm::abs(p.ColorSlope);
    return std::max(slope.x, std::max(slope.y, slope.z)) * steepest * voxel *
      -std::expm1(-p.MaxTau * voxel) >
      AVR_SHARP_COLOR_CHANGE;
  };
  // Values of two pieces that differ by less than this share are one value computed twice (the
  // pieces are read at their quarter points).
  constexpr double roundOff = 1e-12;
  this->SharpThrough.assign(1, 0);
  this->OnsetThrough.assign(1, 0);
  this->ColorThrough.assign(1, 0);
  this->LastSharp.assign(1, -Infinity);
  for (size_t i = 1; i < pieces.size(); ++i)
  {
    const TransferFunction::Piece& p = pieces[i];
    const TransferFunction::Piece& last = pieces[i - 1];
    const bool jump = std::abs(p.Tau - last.EndTau) > roundOff * (1.0 + p.Tau);
    const bool sharp = jump || p.TauSlope > sharpSlope || last.TauSlope > sharpSlope ||
      sharpColor(p) || sharpColor(last);
    // s cannot stray past a knot at or beyond the ends of the field's range (an opacity
    // that sets in at the data's least value, as a linear ramp over the range does, has none).
    const bool within = lowest < p.X && p.X < highest;
    const bool onset = !sharp && within && (last.MaxTau == 0.0) != (p.MaxTau == 0.0);
    const bool color = !sharp && within && (last.MaxTau > 0.0 || p.MaxTau > 0.0) &&
      glm::any(glm::greaterThan(glm::abs(p.ColorSlope - last.ColorSlope),
        roundOff * (glm::abs(p.ColorSlope) + glm::abs(last.ColorSlope))));
    this->SharpThrough.push_back(this->SharpThrough.back() + (sharp ? 1 : 0));
    this->OnsetThrough.push_back(this->OnsetThrough.back() + (onset ? 1 : 0));
    this->ColorThrough.push_back(this->ColorThrough.back() + (color ? 1 : 0));
    this->LastSharp.push_back(sharp ? p.X : this->LastSharp.back());
  }
  this->Kinds.clear();
  for (int z = 0; z < this->BlockCount.z; ++z)
  {
    for (int y = 0; y < this->BlockCount.y; ++y)
    {
      for (int x = 0; x < this->BlockCount.x; ++x)
      {
        const BlockRange& b = field.GetBlock({ x, y, z });
        const bool empty = !(transfer.MaxOpacity(b.MinScalar, b.MaxScalar) > 0.0);
        const bool sharp = b.MinScalar < b.MaxScalar &&
          this->SharpThrough[transfer.PieceOf(b.MaxScalar)] !=
            this->SharpThrough[transfer.PieceOf(b.MinScalar)];
        this->Kinds.push_back(empty ? AVR_BLOCK_EMPTY : sharp ? AVR_BLOCK_SHARP : AVR_BLOCK_PLAIN);
      }
    }
  }
}

} // namespace avr
