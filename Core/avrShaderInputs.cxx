// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "avrShaderInputs.h"

#include "avrConstants.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace avr
{
namespace
{
// What the shader reads as "no piece" (the rows past the last) and "no slope bound" (nearest
// reconstruction jumps).
constexpr float NoPiece = 1e30f;
constexpr float NoSlopeBound = 1e30f;

// The box in data coordinates, as avrMakeRay bounds it (an axis of one point: a slab).
void DataBox(const ShaderTables& t, glm::dvec3& low, glm::dvec3& high)
{
  for (int k = 0; k < 3; ++k)
  {
    const double a = t.Dimensions[k] < 2 ? -0.5 : 0.0;
    const double b = std::max(t.Dimensions[k] - 1.0, 0.5);
    low[k] = t.Origin[k] + std::min(a * t.Spacing[k], b * t.Spacing[k]);
    high[k] = t.Origin[k] + std::max(a * t.Spacing[k], b * t.Spacing[k]);
  }
}

// The last piece whose start is <= s, the first reaching to -infinity, as the shader finds it
// among the starts in float.
int PieceOfStart(const std::vector<float>& starts, double s)
{
  return std::max(0,
    static_cast<int>(std::upper_bound(starts.begin() + 1, starts.end(), s,
                       [](double v, float x) { return v < x; }) -
      starts.begin()) -
      1);
}

// The bins of the shader's piece search (ShaderPieceBinsPerPiece), over [0, 1] and the
// pieces' starts: per bin its first piece and the start its search's first halving compares
// with in \p bins; their count, map, the search's halvings and the texture's rows in \p t.
void MakePieceBins(const std::vector<float>& starts, ShaderTables& t, std::vector<float>& bins)
{
  const int binsPerRow = 2 * ShaderPieceTexels;
  const int count = static_cast<int>(starts.size());
  const double low = count > 1 ? std::min(0.0, double(starts[1])) : 0.0;
  const double high = count > 1 ? std::max(1.0, double(starts.back())) : 1.0;
  // The shader's bin of s, s * scale + bias in float, may be a bin off within a few units in
  // the last place of the span's largest scalar of an edge: each bin is built for its
  // scalars widened by that much.
  const double slack =
    8.0 * std::numeric_limits<float>::epsilon() * std::max(std::fabs(low), std::fabs(high));
  int binRows = std::min(
    ShaderMaxPieces, std::max(1, (ShaderPieceBinsPerPiece * count + binsPerRow - 1) / binsPerRow));
  std::vector<int> firsts;
  int widest = 0; // the most pieces past a bin's first that its scalars reach
  for (int before = std::numeric_limits<int>::max();; before = widest)
  {
    t.PieceBins = binRows * binsPerRow;
    const double width = (high - low) / t.PieceBins;
    firsts.assign(static_cast<size_t>(t.PieceBins), 0);
    widest = 0;
    for (int b = 0; b < t.PieceBins; ++b)
    {
      const double from =
        b == 0 ? -std::numeric_limits<double>::infinity() : low + b * width - slack;
      const double to = b + 1 == t.PieceBins ? std::numeric_limits<double>::infinity()
                                             : low + (b + 1) * width + slack;
      firsts[static_cast<size_t>(b)] = PieceOfStart(starts, from);
      widest = std::max(widest, PieceOfStart(starts, to) - firsts[static_cast<size_t>(b)]);
    }
    t.PieceBinMap[0] = static_cast<float>(1.0 / width);
    t.PieceBinMap[1] = static_cast<float>(-low / width);
    if (widest <= 1 || widest >= before || 2 * binRows > ShaderMaxPieces)
    {
      break;
    }
    binRows *= 2;
  }
  t.PieceSearchSteps = 0;
  while ((1 << t.PieceSearchSteps) <= widest && t.PieceSearchSteps < ShaderMaxPieceSearchSteps)
  {
    ++t.PieceSearchSteps;
  }
  const int half = (1 << t.PieceSearchSteps) / 2;
  bins.clear();
  for (int first : firsts)
  {
    const int next = first + half;
    bins.push_back(static_cast<float>(first));
    bins.push_back(half > 0 && next < count ? starts[static_cast<size_t>(next)] : NoPiece);
  }
  // A search from the last pieces may read up to 2^steps - 1 rows past them, the guard one
  // (whether the knot after the last is sharp: it is none).
  t.PieceRows = std::max(count, 1) + std::max((1 << t.PieceSearchSteps) - 1, 1);
  t.TransferRows = t.PieceRows + binRows;
}
} // namespace

//------------------------------------------------------------------------------
std::string ShaderDefines(const ShaderSwitches& s)
{
  std::ostringstream defines;
  defines << "\n#define AVR_PIECE_SEARCH_STEPS " << s.PieceSearchSteps << "\n"
          << "#define AVR_PIECE_TEXELS " << ShaderPieceTexels << "\n"
          << "#define AVR_BLOCK_TEXELS " << ShaderBlockTexels << "\n"
          << "#define AVR_NO_SLOPE_BOUND " << NoSlopeBound << "\n"
          << "#define AVR_NEAREST " << (s.Nearest ? 1 : 0) << "\n"
          << "#define AVR_EXACT_TRILINEAR " << (s.ExactInterpolation ? 1 : 0) << "\n"
          << "#define AVR_OUTPUT_EVALUATIONS " << (s.EvaluationOutput ? 1 : 0) << "\n"
          << "#define AVR_WHOLE_BOUNDS " << (s.WholeBounds ? 1 : 0) << "\n"
          << "#define AVR_SHARP_KNOTS " << (s.SharpKnots ? 1 : 0) << "\n"
          << "#define AVR_ONSET_KNOTS " << (s.OnsetKnots ? 1 : 0) << "\n"
          << "#define AVR_COLOR_KNOTS " << (s.ColorKnots ? 1 : 0) << "\n";
  if (s.IntegrationMethod != Method::Riemann)
  {
    defines << "#define AVR_COUPLED " << (s.IntegrationMethod == Method::Coupled ? 1 : 0) << "\n";
  }
  else
  {
    defines << "#define AVR_RIEMANN_STOCK " << (s.Placement == RiemannPlacement::Stock ? 1 : 0)
            << "\n";
  }
  return defines.str();
}

//------------------------------------------------------------------------------
std::string ShaderDeclarations(const ShaderSwitches& switches, const ShaderSources& sources)
{
  const std::string& integrator = switches.IntegrationMethod == Method::Riemann ? sources.Riemann
    : switches.Control == ErrorControl::Paper                                   ? sources.Paper
                                                                                : sources.Budget;
  return ShaderDefines(switches) + sources.Constants + "\n" + sources.Model + "\n" + integrator +
    "\n" + sources.RayCast + "\n";
}

//------------------------------------------------------------------------------
std::string ShaderFallbackReason(const ShaderSceneTraits& s)
{
  // In the order a user meets them: what the input is, then the property, then the mapper.
  const std::pair<bool, const char*> reasons[] = { { !s.ImageData, "input that is not image data" },
    { !s.CompositeBlend, "a blend mode other than composite" },
    { !s.OneComponentPoints, "input that is not one component of point scalars" },
    { s.Shade, "shading" }, { s.TransferFunction2D, "a 2D transfer function" },
    { s.GradientOpacity, "gradient opacity" }, { s.Cropping, "cropping" }, { s.Mask, "a mask" },
    { s.Oriented, "oriented image data" },
    { s.SingleSliceUnsupported, "a single-slice input in the Python variant" },
    { s.Unreadable, "an input or volume property it cannot read (see the error)" } };
  for (const auto& reason : reasons)
  {
    if (reason.first)
    {
      return reason.second;
    }
  }
  if (s.PieceCount > ShaderMaxPieces)
  {
    return "transfer functions of more than " + std::to_string(ShaderMaxPieces) + " pieces";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string ShaderFallbackWarning(const std::string& reason)
{
  return "This integrator does not model " + reason +
    ": rendering with the stock ray caster at RiemannStep.";
}

//------------------------------------------------------------------------------
double ShaderTexelUnit(ScalarType type)
{
  switch (type)
  {
    case ScalarType::UInt8:
      return 255.0;
    case ScalarType::Int8:
      return 127.0;
    case ScalarType::UInt16:
      return 65535.0;
    case ScalarType::Int16:
      return 32767.0;
    default:
      return 0.0;
  }
}

//------------------------------------------------------------------------------
bool ShaderTexelsShifted(ScalarType type, const double range[2])
{
  return (type == ScalarType::Int8 || type == ScalarType::Int16) &&
    range[0] < -ShaderTexelUnit(type);
}

//------------------------------------------------------------------------------
double ShaderTexelShift(ScalarType type)
{
  return ShaderTexelUnit(type) + 1.0;
}

//------------------------------------------------------------------------------
ShaderTables MakeShaderTables(
  const Scene& scene, const double range[2], double unitDistance, bool shifted)
{
  const Volume& field = *scene.Field;
  const TransferFunction& transfer = *scene.Transfer;
  ShaderTables t;
  const double span = range[1] > range[0] ? range[1] - range[0] : 1.0;
  auto toTable = [range, span](double s) {
    return static_cast<float>(std::max(-1e30, std::min(1e30, (s - range[0]) / span)));
  };
  t.Dimensions = field.GetDimensions();
  t.BlockCount = field.GetBlockCount();
  t.Blocks.reserve(
    4 * ShaderBlockTexels * static_cast<size_t>(t.BlockCount.x) * t.BlockCount.y * t.BlockCount.z);
  // A bound on a scalar's change in table coordinates (NoSlopeBound if none).
  auto toTableBound = [span](double bound) {
    return std::isfinite(bound) ? static_cast<float>(bound / span) : NoSlopeBound;
  };
  for (int z = 0; z < t.BlockCount.z; ++z)
  {
    for (int y = 0; y < t.BlockCount.y; ++y)
    {
      for (int x = 0; x < t.BlockCount.x; ++x)
      {
        const BlockRange& b = field.GetBlock({ x, y, z });
        t.Blocks.push_back(toTable(b.MinScalar));
        t.Blocks.push_back(toTable(b.MaxScalar));
        t.Blocks.push_back(toTableBound(b.MaxSlope));
        t.Blocks.push_back(static_cast<float>(scene.Index->GetBlockKind({ x, y, z })));
        for (int k = 0; k < 3; ++k)
        {
          t.Blocks.push_back(toTableBound(b.MaxKink[k]));
        }
        t.Blocks.push_back(toTableBound(b.MaxCross));
      }
    }
  }
  // The pieces in table coordinates: slopes over s times the span, integrals over s over it.
  const std::vector<TransferFunction::Piece>& pieces = transfer.GetPieces();
  const std::vector<std::vector<double>>& maxTau = transfer.GetMaxTauTable();
  t.PieceCount = static_cast<int>(pieces.size());
  // The starts as the shader compares them, in the texture and in the bins built from them.
  std::vector<float> starts(pieces.size());
  std::transform(pieces.begin(), pieces.end(), starts.begin(),
    [&toTable](const TransferFunction::Piece& p) { return toTable(p.X); });
  std::vector<float> bins;
  MakePieceBins(starts, t, bins);
  const size_t rows = static_cast<size_t>(t.PieceRows);
  t.Transfer.assign(static_cast<size_t>(t.TransferRows) * ShaderPieceTexels * 4, 0.0f);
  std::copy(bins.begin(), bins.end(), t.Transfer.begin() + rows * ShaderPieceTexels * 4);
  for (size_t k = 0; k < rows; ++k)
  {
    float* row = &t.Transfer[k * ShaderPieceTexels * 4];
    if (k >= pieces.size())
    {
      // No piece, and no knot: the knot counts of the last piece.
      row[0] = NoPiece;
      const int lastPiece = static_cast<int>(pieces.size()) - 1;
      row[16] = float(scene.Index->SharpKnotsThrough(lastPiece));
      row[17] = float(scene.Index->OnsetKnotsThrough(lastPiece));
      row[18] = float(scene.Index->ColorKnotsThrough(lastPiece));
      continue;
    }
    const TransferFunction::Piece& p = pieces[k];
    const double lastSharp = scene.Index->LastSharpKnot(static_cast<int>(k));
    const float texels[4 * 5] = { starts[k], float(p.Alpha), float(p.Slope * span), float(p.Tau),
      float(p.Color.r), float(p.Color.g), float(p.Color.b), float(p.TauBefore / span),
      float(p.ColorSlope.r * span), float(p.ColorSlope.g * span), float(p.ColorSlope.b * span),
      float(p.EndTau), float(p.EmissionBefore.r / span), float(p.EmissionBefore.g / span),
      float(p.EmissionBefore.b / span), float(p.MaxTau),
      float(scene.Index->SharpKnotsThrough(static_cast<int>(k))),
      float(scene.Index->OnsetKnotsThrough(static_cast<int>(k))),
      float(scene.Index->ColorKnotsThrough(static_cast<int>(k))),
      std::isfinite(lastSharp) ? toTable(lastSharp) : 0.0f };
    std::copy(texels, texels + 20, row);
    for (size_t level = 0; level < maxTau.size(); ++level)
    {
      row[20 + level] = k < maxTau[level].size() ? static_cast<float>(maxTau[level][k]) : 0.0f;
    }
    row[ShaderTauSlopeSlot] = static_cast<float>(p.TauSlope * span);
  }
  t.SharpKnots = scene.Index->SharpKnotsThrough(t.PieceCount - 1);
  t.OnsetKnots = scene.Index->OnsetKnotsThrough(t.PieceCount - 1);
  t.ColorKnots = scene.Index->ColorKnotsThrough(t.PieceCount - 1);
  // A texel k / unit holds the scalar k, or k - shift where the scalars were shifted into the
  // unsigned type of their width (whose unit is the signed one's twice plus one).
  const double signedUnit = ShaderTexelUnit(field.GetScalarType());
  const double shift = shifted ? ShaderTexelShift(field.GetScalarType()) : 0.0;
  const double texelUnit = shifted ? 2.0 * signedUnit + 1.0 : signedUnit;
  t.TexelsShifted = shifted;
  t.TexelMap[0] = static_cast<float>(texelUnit / span);
  t.TexelMap[1] = texelUnit != 0.0 ? static_cast<float>((-shift - range[0]) / span) : 0.0f;
  t.UnitDistance = unitDistance;
  t.VoxelSize = field.GetVoxelSize();
  t.Origin = field.GetOrigin();
  t.Spacing = field.GetSpacing();
  const bool whole = field.HasWholeBounds();
  t.WholeMin = field.WorldToIndex(whole ? field.GetWholeBoundsMin() : field.GetBoundsMin());
  t.WholeMax = field.WorldToIndex(whole ? field.GetWholeBoundsMax() : field.GetBoundsMax());
  return t;
}

//------------------------------------------------------------------------------
std::string ShaderPrecisionWarning(const Volume& field, const double range[2], bool shifted)
{
  std::ostringstream text;
  const glm::dvec3 far = glm::max(glm::abs(field.GetBoundsMin()), glm::abs(field.GetBoundsMax()));
  const double voxels = std::max(far.x, std::max(far.y, far.z)) / field.GetVoxelSize();
  if (voxels > ShaderMaxVoxelsFromOrigin)
  {
    text << "The volume lies " << voxels << " voxels from the world origin, farther than float "
         << "positions resolve (" << ShaderMaxVoxelsFromOrigin << "): the GPU image may be blank "
         << "or wrong, as the stock mapper's. Translate the data nearer the origin "
         << "(vtkAdaptiveVolumeIntegrator, in double, is right there).";
  }
  const ScalarType type = field.GetScalarType();
  const double unit = ShaderTexelUnit(type);
  if (!shifted && ShaderTexelsShifted(type, range))
  {
    text << (text.tellp() > 0 ? " " : "") << "The scalars reach " << range[0]
         << ", which GL's signed texels hold as " << -unit
         << ": the GPU image is off where the transfer functions change between them. Shift "
            "the data, or cast it to a wider type (vtkAdaptiveVolumeIntegrator is right there).";
  }
  return text.str();
}

//------------------------------------------------------------------------------
std::string ShaderToleranceWarning(double tolerance)
{
  if (!(tolerance < ShaderMinTolerance))
  {
    return std::string();
  }
  std::ostringstream text;
  text << "Tolerance " << tolerance << " is below what float keeps on the GPU: it integrates at "
       << ShaderMinTolerance << " (vtkAdaptiveVolumeIntegrator, in double, takes any tolerance).";
  return text.str();
}

//------------------------------------------------------------------------------
ShaderView ViewInData(const glm::dvec3& position, const glm::dvec3& focalPoint, double near,
  double far, const glm::dmat4& projection, const glm::dmat4& dataToWorld)
{
  const glm::dmat4 toData = glm::inverse(dataToWorld);
  auto point = [&toData](const glm::dvec3& p) {
    const glm::dvec4 q = toData * glm::dvec4(p, 1.0);
    return glm::dvec3(q) / q.w;
  };
  const glm::dvec3 direction = glm::normalize(focalPoint - position);
  ShaderView view;
  view.NearPoint = point(position + near * direction);
  // A plane's normal maps by the transpose of the linear part of the inverse map.
  view.Normal = glm::normalize(glm::transpose(glm::dmat3(dataToWorld)) * direction);
  view.CapOffset = std::max(ShaderNearOffsetShare * (far - near), ShaderNearOffsetMinimum);
  const glm::dmat4 fromDevice = toData * glm::inverse(projection);
  view.DeviceToData = fromDevice;
  const double cap = glm::dot(view.Normal, view.NearPoint) + view.CapOffset;
  for (int c = 0; c < 4; ++c)
  {
    auto at = [&](double z) {
      const glm::dvec4 q = fromDevice * glm::dvec4(c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, z, 1.0);
      return glm::dvec3(q) / q.w;
    };
    const glm::dvec3 a = at(-1.0), b = at(1.0);
    view.CapCorners[c] =
      a + (b - a) * ((cap - glm::dot(view.Normal, a)) / glm::dot(view.Normal, b - a));
  }
  return view;
}

//------------------------------------------------------------------------------
ShaderProxy MakeShaderProxy(const ShaderTables& t, const ShaderView& view)
{
  glm::dvec3 low, high;
  DataBox(t, low, high);
  glm::dvec3 corners[8];
  double nearest = std::numeric_limits<double>::infinity(), farthest = -nearest, largest = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    corners[c] = glm::dvec3(c & 1 ? high.x : low.x, c & 2 ? high.y : low.y, c & 4 ? high.z : low.z);
    const double beyond = glm::dot(view.Normal, corners[c] - view.NearPoint);
    nearest = std::min(nearest, beyond);
    farthest = std::max(farthest, beyond);
    for (int k = 0; k < 3; ++k)
    {
      largest = std::max(largest, std::abs(corners[c][k]));
    }
  }
  ShaderProxy proxy;
  proxy.Center = 0.5 * (low + high);
  // VTK's test (vtkOpenGLGPUVolumeRayCastMapper::IsCameraInside): the near plane cuts the box.
  proxy.Capped = nearest <= 0.0 && farthest >= 0.0;
  // Faces move out, by no more than the share of the box's distance to the near plane, or of
  // the cap's offset where the cap draws every ray (and the faces none).
  const glm::dvec3 push = ShaderProxyPush * (high - low);
  const double along = glm::dot(glm::abs(view.Normal), push);
  const double room = ShaderProxyPush * (proxy.Capped ? view.CapOffset : std::abs(nearest));
  proxy.Push = along > room ? push * (room / along) : push;
  if (!proxy.Capped)
  {
    return proxy;
  }
  // The cap: where the box's edges cross its plane.
  const double capPlane = glm::dot(view.Normal, view.NearPoint) + view.CapOffset;
  std::vector<glm::dvec3> cap;
  for (int c = 0; c < 8; ++c)
  {
    const double at = glm::dot(view.Normal, corners[c]);
    for (int axis = 0; axis < 3; ++axis)
    {
      const int d = c | (1 << axis);
      const double to = glm::dot(view.Normal, corners[d]);
      if (d != c && (at < capPlane) != (to < capPlane)) // each edge once, from its low end
      {
        cap.push_back(corners[c] + (corners[d] - corners[c]) * ((capPlane - at) / (to - at)));
      }
    }
  }
  proxy.CapNormal = view.Normal;
  proxy.CapPlane = capPlane;
  proxy.CapTolerance = std::max(ShaderCapToleranceShare * view.CapOffset,
    ShaderCapToleranceUlps * std::numeric_limits<float>::epsilon() * largest);
  if (cap.empty())
  {
    return proxy; // VTK's clipped box is empty: nothing is drawn
  }
  // The cap grows about a point of it until it covers the view frustum's section (every ray
  // of the image): it holds the disc about that point out to the nearest face plane (each of
  // its edges lies on a face). Of its centroid, the frustum's centre and the point between,
  // the one that needs it to grow least (the vertices stay near, where float is fine).
  glm::dvec3 centroid(0.0), middle(0.0);
  for (const glm::dvec3& p : cap)
  {
    centroid += p / static_cast<double>(cap.size());
  }
  for (const glm::dvec3& q : view.CapCorners)
  {
    middle += 0.25 * q;
  }
  proxy.CapScale = std::numeric_limits<double>::infinity();
  for (const glm::dvec3& centre : { centroid, middle, 0.5 * (centroid + middle) })
  {
    double inner = std::numeric_limits<double>::infinity(), reach = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      inner = std::min(inner, std::min(centre[k] - low[k], high[k] - centre[k]));
    }
    for (const glm::dvec3& q : view.CapCorners)
    {
      reach = std::max(reach, glm::length(q - centre));
    }
    const double scale = std::max(1.0, ShaderCapMargin * reach / inner);
    if (inner > 0.0 && scale < proxy.CapScale)
    {
      proxy.CapScale = scale;
      proxy.CapCenter = centre;
    }
  }
  if (!(proxy.CapScale < std::numeric_limits<double>::infinity()))
  {
    proxy.CapScale = 1.0; // the cap has no area
    proxy.CapCenter = centroid;
  }
  return proxy;
}

//------------------------------------------------------------------------------
ShaderPixelRays MakeShaderPixelRays(const ShaderTables& t, const ShaderView& view)
{
  auto unproject = [&view](double x, double y, double z) {
    const glm::dvec4 q = view.DeviceToData * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(q) / q.w;
  };
  glm::dvec3 low, high;
  DataBox(t, low, high);
  const glm::dvec3 centre = 0.5 * (low + high);
  // The plane through the centre, at its device depth (there w > 0), or the near plane's.
  double depth = -1.0;
  if (glm::dot(view.Normal, centre - view.NearPoint) > 0.0)
  {
    const glm::dvec4 c = glm::inverse(view.DeviceToData) * glm::dvec4(centre, 1.0);
    depth = c.z / c.w;
  }
  // Both are affine in (x, y): a plane of constant device depth is one of constant eye depth.
  auto pointAt = [&](double x, double y) {
    const glm::dvec3 data = unproject(x, y, depth);
    return (data - t.Origin) / t.Spacing;
  };
  auto directionAt = [&](double x, double y) {
    const glm::dvec3 towards = unproject(x, y, 1.0);
    return towards - unproject(x, y, -1.0);
  };
  ShaderPixelRays rays;
  rays.Point = pointAt(0.0, 0.0);
  rays.PointX = pointAt(1.0, 0.0) - rays.Point;
  rays.PointY = pointAt(0.0, 1.0) - rays.Point;
  // Scaled to unit length at the image's centre, where float holds it best.
  const glm::dvec3 d = directionAt(0.0, 0.0);
  const double unit = 1.0 / glm::length(d);
  rays.Direction = unit * d;
  rays.DirectionX = unit * (directionAt(1.0, 0.0) - d);
  rays.DirectionY = unit * (directionAt(0.0, 1.0) - d);
  return rays;
}

//------------------------------------------------------------------------------
std::vector<ShaderReplacement> ShaderReplacements(
  const std::string& declarations, const std::string& custom, const std::string& proxy)
{
  const std::string customUniforms = "//VTK::CustomUniforms::Dec";
  const std::string afterRayDirection = "//VTK::ComputeRayDirection::Dec";
  const std::string compositing = "//VTK::Shading::Impl";
  const std::string vertexCode = "//VTK::ComputeClipPos::Impl";
  return { { false, afterRayDirection, afterRayDirection + declarations },
    { false, compositing, "avrCastRay();\n" }, { false, customUniforms, custom },
    { true, customUniforms, customUniforms + "\n" + proxy },
    { true, vertexCode,
      "vec3 avr_vertexPos = avrProxyVertex(in_vertexPos);\n#define in_vertexPos avr_vertexPos\n" +
        vertexCode } };
}

//------------------------------------------------------------------------------
std::vector<ShaderUniform> ShaderUniforms(
  const Settings& s, const ShaderTables& t, const ShaderView& view, int blockUnit, int transferUnit)
{
  auto f = [](const char* name, std::vector<float> values) {
    return ShaderUniform{ name, false, std::move(values) };
  };
  auto v3 = [](const glm::dvec3& v) {
    return std::vector<float>{ float(v.x), float(v.y), float(v.z) };
  };
  // The near plane in index coordinates g (world = Origin + Spacing g): dot(normal, g) equals
  // its first offset there, its second on VTK's cap.
  const glm::dvec3 normal = view.Normal * t.Spacing;
  const double nearOffset = glm::dot(view.Normal, view.NearPoint - t.Origin);
  const ShaderProxy proxy = MakeShaderProxy(t, view);
  const ShaderPixelRays rays = MakeShaderPixelRays(t, view);
  return {
    f("avr_pixelPoint", v3(rays.Point)),
    f("avr_pixelPointX", v3(rays.PointX)),
    f("avr_pixelPointY", v3(rays.PointY)),
    f("avr_pixelDirection", v3(rays.Direction)),
    f("avr_pixelDirectionX", v3(rays.DirectionX)),
    f("avr_pixelDirectionY", v3(rays.DirectionY)),
    f("avr_spacing", v3(t.Spacing)),
    f("avr_nearNormal", v3(normal)),
    f("avr_nearOffsets",
      { float(nearOffset), float(nearOffset + view.CapOffset), float(proxy.CapTolerance) }),
    ShaderUniform{ "avr_nearCapped", true, { proxy.Capped ? 1.0f : 0.0f } },
    f("avr_proxyCenter", v3(proxy.Center)),
    f("avr_proxyPush", v3(proxy.Push)),
    f("avr_capNormal", v3(proxy.CapNormal)),
    f("avr_capPlane", { float(proxy.CapPlane), float(proxy.CapTolerance) }),
    f("avr_capCenter", v3(proxy.CapCenter)),
    f("avr_capScale", { float(proxy.CapScale) }),
    f("avr_wholeMin", v3(t.WholeMin)),
    f("avr_wholeMax", v3(t.WholeMax)),
    f("avr_tolerance", { static_cast<float>(std::max(s.Tolerance, ShaderMinTolerance)) }),
    f("avr_initialStep", { static_cast<float>(s.InitialStep) }),
    f("avr_minStep", { static_cast<float>(s.MinStep) }),
    f("avr_maxStep", { static_cast<float>(s.MaxStep) }),
    f("avr_riemannStep", { static_cast<float>(s.RiemannStep) }),
    ShaderUniform{ "avr_maxStepsPerRay", true,
      { static_cast<float>(std::min(s.MaxStepsPerRay, ShaderMaxStepsPerRay)) } },
    f("avr_dimensions", v3(glm::dvec3(t.Dimensions))),
    f("avr_texelMap", { t.TexelMap[0], t.TexelMap[1] }),
    f("avr_unitDistance", { static_cast<float>(t.UnitDistance) }),
    f("avr_blockCount", v3(glm::dvec3(t.BlockCount))),
    ShaderUniform{ "avr_blocks", true, { static_cast<float>(blockUnit) } },
    ShaderUniform{ "avr_transfer", true, { static_cast<float>(transferUnit) } },
    f("avr_pieceBins", { t.PieceBinMap[0], t.PieceBinMap[1], float(t.PieceBins - 1) }),
    ShaderUniform{ "avr_binRow", true, { static_cast<float>(t.PieceRows) } },
  };
}

//------------------------------------------------------------------------------
bool IsShaderUniform(const std::string& name)
{
  return name.compare(0, 4, "avr_") == 0;
}

//------------------------------------------------------------------------------
std::string ShaderCustomDeclarations(const std::string& vtkDeclarations)
{
  // VTK writes one "uniform TYPE NAME;" (NAME[N] for arrays) a line.
  std::istringstream lines(vtkDeclarations);
  std::string line, kept = "// custom uniforms but the integrator's (declared with its GLSL)\n";
  while (std::getline(lines, line))
  {
    const std::size_t name = line.find_last_of(' ');
    if (!IsShaderUniform(line.substr(name == std::string::npos ? 0 : name + 1)))
    {
      kept += line + "\n";
    }
  }
  return kept;
}
} // namespace avr
