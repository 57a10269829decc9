// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The emission-absorption model both integrators evaluate: a scalar grid, its transfer
// functions, and a ray through them. Plain C++17 and GLM, no VTK types, so that it can be
// tested alone and read beside the GLSL.
#ifndef avrModel_h
#define avrModel_h

#include "avrConstants.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

namespace avr
{

/// std::floor(x), exactly (but for the sign of a zero), without what it compiles to where the
/// CPU's rounding instruction is not assumed (x86-64 before SSE 4.1): a library call or a
/// sequence of bit operations. The budget control takes a dozen per step (measured on the
/// spike: 3% fewer of its instructions, 0-3% less time).
inline double FloorOf(double x)
{
  constexpr double integral = 4503599627370496.0; // 2^52: from here on every double is whole
  if (!(x < integral && x > -integral))
  {
    return x; // whole already, or not finite
  }
  const double truncated = static_cast<double>(static_cast<long long>(x));
  return truncated > x ? truncated - 1.0 : truncated;
}

/// Bounds of the scalar and of its rate of change over a box of cells, and of how far s along
/// a line may leave the chord between two of its points (Volume::LineDeviation).
struct BlockRange
{
  double MinScalar;
  double MaxScalar;
  double MaxSlope;    // bound on |ds/dt| along any unit-speed world-space line
  glm::dvec3 MaxKink; // bound on the jump of ds/di across a cell face normal to index axis i
  double MaxCross;    // bound on |d2s/di dj|, i != j, within the cells (index units)
};

/// How far s along a line may leave the chord between two of its points
/// (Volume::LineDeviation): the bend's share within cells and the kinks' at the cell faces.
struct ChordDeviation
{
  double Bend;
  double Kinks;

  /// The bound on |s - chord| anywhere along it.
  double Peak() const { return this->Bend + this->Kinks; }
  /// The bound on its mean over the chord.
  double Mean() const { return AVR_BEND_MEAN * this->Bend + AVR_KINK_MEAN * this->Kinks; }
};

/// The types of scalars a Volume reads where they are.
enum class ScalarType
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

/// The ScalarType of values \p bytes long, floating-point or integer of that signedness;
/// false if there is none.
bool ScalarTypeOf(bool floating, bool isSigned, size_t bytes, ScalarType* type);

/// Scalars in place, in VTK's point order (x fastest): Count values at Data, which Owner keeps
/// alive for as long as a volume refers to them (a VTK array, a numpy array, or a vector of
/// the volume's own).
struct ScalarArray
{
  const void* Data = nullptr;
  size_t Count = 0;
  ScalarType Type = ScalarType::Float64;
  std::shared_ptr<const void> Owner;
};

/// A scalar field on a regular grid, with trilinear (or nearest) reconstruction. It reads the
/// scalars where they are, in their own type, and keeps only its min-max blocks besides.
/// What the VTK classes and the Python package know of an input image before reading it.
struct InputTraits
{
  bool Empty = false;      // no points, or an empty extent
  bool HasScalars = true;  // the array to integrate exists
  int Components = 1;      // its number of components
  std::string ScalarsName; // its name, for the message
  bool Oriented = false;   // a direction matrix other than identity
};

/// Empty when the model can read such an input, else the error to report.
std::string InputProblem(const InputTraits& input);

/// Non-finite samples read as NaN; any cell touching one is transparent.
class Volume
{
public:
  /// Refers to the scalars (dims.x * dims.y * dims.z of them); \p dims counts points per axis
  /// (>= 1 each). On false, \p error holds the message the VTK classes and the Python package
  /// report.
  bool Set(const glm::ivec3& dims, const glm::dvec3& origin, const glm::dvec3& spacing,
    ScalarArray scalars, bool nearest, std::string* error);
  /// Takes the scalars over.
  bool Set(const glm::ivec3& dims, const glm::dvec3& origin, const glm::dvec3& spacing,
    std::vector<double> scalars, bool nearest, std::string* error);

  const glm::ivec3& GetDimensions() const { return this->Dims; }
  const glm::dvec3& GetOrigin() const { return this->Origin; }
  const glm::dvec3& GetSpacing() const { return this->Spacing; }
  bool GetNearest() const { return this->Nearest; }
  ScalarType GetScalarType() const { return this->Scalars.Type; }
  double GetVoxelSize() const; // the smallest spacing: the length of one "voxel unit"

  /// World-space box that rays are clipped to. An axis with one point has a slab one spacing
  /// thick centred on it, so that a single slice still renders.
  glm::dvec3 GetBoundsMin() const { return this->BoundsMin; }
  glm::dvec3 GetBoundsMax() const { return this->BoundsMax; }

  /// The box of the whole dataset when this volume is one brick of it (each rank of a
  /// distributed render draws its own): the budget control then spreads its error budget over
  /// the ray's length through the whole box, so that the bricks' errors, composited, add up to
  /// at most the tolerance. Unset (the default, and after Set), the volume is the whole.
  void SetWholeBounds(const glm::dvec3& lo, const glm::dvec3& hi)
  {
    this->WholeMin = lo;
    this->WholeMax = hi;
    this->WholeSet = true;
  }
  void ClearWholeBounds() { this->WholeSet = false; }
  bool HasWholeBounds() const { return this->WholeSet; }
  glm::dvec3 GetWholeBoundsMin() const { return this->WholeMin; }
  glm::dvec3 GetWholeBoundsMax() const { return this->WholeMax; }

  /// Continuous index coordinates of a world point (point i sits at index i).
  glm::dvec3 WorldToIndex(const glm::dvec3& world) const
  {
    return (world - this->Origin) / this->Spacing;
  }

  /// The reconstructed scalar at continuous index coordinates (clamped to the grid).
  double Sample(const glm::dvec3& index) const;

  /// How far s may lie from the chord between the index points \p from and \p to, a distance
  /// \p d apart along the index-space direction \p direction (per unit of d), within cells
  /// that \p blocks bounds: at most the chord's bend over its length plus a quarter of the
  /// slope's jump at each cell face it crosses. Within a cell s along a line is a cubic whose
  /// second derivative the cross differences bound (d2s/di2 = 0); at a face its slope jumps
  /// by a blend of the second differences there. Infinity where the blocks bound nothing.
  static ChordDeviation LineDeviation(const BlockRange& blocks, const glm::dvec3& direction,
    const glm::dvec3& from, const glm::dvec3& to, double d);

  /// Min-max grid over blocks of AVR_BLOCK_CELLS^3 cells.
  const glm::ivec3& GetBlockCount() const { return this->BlockCount; }
  const BlockRange& GetBlock(const glm::ivec3& b) const
  {
    return this
      ->Blocks[(static_cast<size_t>(b.z) * this->BlockCount.y + b.y) * this->BlockCount.x + b.x];
  }

private:
  // Calls f with the scalars as a pointer to their own type.
  template<class F>
  decltype(auto) WithScalars(F&& f) const;
  template<class T>
  double SampleIn(const T* scalars, const glm::dvec3& index) const;
  template<class T>
  void BuildBlocksIn(const T* scalars);

  size_t Offset(const glm::ivec3& ijk) const
  {
    return (static_cast<size_t>(ijk.z) * this->Dims.y + ijk.y) * this->Dims.x + ijk.x;
  }

  glm::ivec3 Dims{ 0 };
  glm::dvec3 Origin{ 0.0 };
  glm::dvec3 Spacing{ 1.0 };
  glm::dvec3 BoundsMin{ 0.0 };
  glm::dvec3 BoundsMax{ 0.0 };
  glm::dvec3 WholeMin{ 0.0 };
  glm::dvec3 WholeMax{ 0.0 };
  bool WholeSet = false;
  bool Nearest = false;
  ScalarArray Scalars;
  glm::ivec3 BlockCount{ 0 };
  std::vector<BlockRange> Blocks;
};

/// Whether a VTK transfer-function node's midpoint and sharpness bend the segment after it
/// (anything but the linear default), which this model joins linearly.
constexpr bool NodeBends(double midpoint, double sharpness)
{
  return midpoint != 0.5 || sharpness != 0.0;
}

/// What reading VTK's transfer functions into this model loses, as the VTK classes and the
/// Python package warn it (empty when nothing): nodes that bend, and a colour function that
/// interpolates in a space other than RGB.
std::string TransferReadingWarning(bool nodesBend, bool colorSpaceNotRgb);

/// Piecewise-linear transfer functions: opacity alpha(s) and colour C(s), and the extinction
/// tau(s) = -ln(1 - min(alpha, AVR_ALPHA_MAX)) / u they define.
class TransferFunction
{
public:
  struct Node
  {
    double X;
    glm::dvec3 Value; // opacity nodes use Value.x only
  };

  /// Nodes must be finite and sorted by X (ties allowed: a jump). With clamping off a function
  /// is zero outside its nodes' range, as in VTK. The functions between the nodes are clamped
  /// to [0, 1], as a framebuffer clamps what it is given: the opacity at AVR_ALPHA_MAX, each
  /// colour channel where it leaves [0, 1], so that the premultiplied colour never exceeds
  /// the opacity. GetWarning() says when nodes lay outside and were so clamped. On false,
  /// \p error holds the message the VTK classes and the Python package report.
  bool Set(std::vector<Node> opacity, bool clampOpacity, std::vector<Node> color, bool clampColor,
    double unitDistance, std::string* error);
  const std::string& GetWarning() const { return this->Warning; }

  double Opacity(double s) const;
  double Tau(double s) const; // 0 for NaN: non-finite data is transparent
  glm::dvec3 Color(double s) const;

  /// Largest opacity over the scalar interval [lo, hi].
  double MaxOpacity(double lo, double hi) const;

  /// Scalars where the integrand may fail to be smooth: the nodes of either function and where
  /// the opacity crosses AVR_ALPHA_MAX, less those with zero opacity on both sides. Sorted.
  const std::vector<double>& GetBreakpoints() const { return this->Breakpoints; }

  /// The smallest breakpoint above \p x (+infinity if none) and the largest below it
  /// (-infinity if none).
  double BreakpointAbove(double x) const;
  double BreakpointBelow(double x) const;

  /// True if a breakpoint lies in the open interval (lo, hi).
  bool HasBreakpointIn(double lo, double hi) const { return this->BreakpointAbove(lo) < hi; }

  /// True if a breakpoint lies in (lo, hi) but outside [seenLo, seenHi]: the possible scalar
  /// range of a step reaches a feature its samples do not show. With seenLo > seenHi (nothing
  /// seen), true for any breakpoint in (lo, hi).
  bool HasUnseenBreakpoint(double lo, double hi, double seenLo, double seenHi) const;

  /// A piece of the transfer functions between two knots (the nodes of either function and
  /// where the opacity crosses 0 or AVR_ALPHA_MAX): from X on, alpha = Alpha + Slope (s - X)
  /// and C = Color + ColorSlope (s - X). The first piece reaches to -infinity, the last to
  /// +infinity. With the integrals over s of tau and of C tau from the first knot to X, the
  /// integrals over any scalar interval take a few operations (pre-integration).
  struct Piece
  {
    double X;
    double Alpha;
    double Slope;
    glm::dvec3 Color;
    glm::dvec3 ColorSlope;
    double Tau;                // tau at X
    double EndTau;             // tau at the next knot, from this side
    double MaxTau;             // the largest tau on the piece
    double TauSlope;           // the largest |dtau/ds| on the piece
    double TauBefore;          // int tau ds from the first knot to X
    glm::dvec3 EmissionBefore; // int C tau ds likewise
  };
  const std::vector<Piece>& GetPieces() const { return this->Pieces; }

  /// The transfer functions at s as the budget control reads them: tau and C, and the
  /// integrals of tau and C tau from the start of the piece s lies in (Piece < 0: s is NaN).
  struct Point
  {
    double Scalar;
    double Tau;
    glm::dvec3 Color;
    int Piece;
    double Offset; // s - X of its piece
    double TauIntegral;
    glm::dvec3 EmissionIntegral;
  };
  /// \p hint as PieceOf's.
  Point At(double s, int hint = -1) const;

  /// The index of the piece s lies in; \p hint, if it is that piece, saves the search (inline:
  /// the guard asks a few times per pair of samples, mostly of the samples' own pieces).
  int PieceOf(double s) const;
  int PieceOf(double s, int hint) const
  {
    const int count = static_cast<int>(this->Starts.size());
    const bool holds = hint >= 0 && (hint == 0 || this->Starts[hint] <= s) &&
      (hint + 1 == count || s < this->Starts[hint + 1]);
    return holds ? hint : this->PieceOf(s);
  }

  /// The colour at the scalar s of the piece \p piece (past its ends too: its line).
  glm::dvec3 ColorOnPiece(int piece, double s) const
  {
    const Piece& at = this->Pieces[piece];
    return at.Color + at.ColorSlope * (s - at.X);
  }

  /// The means of tau and of C tau over the scalars from p to q: what a segment of a ray along
  /// which s runs linearly from p to q absorbs and emits per unit length.
  void SegmentMeans(const Point& p, const Point& q, double& tau, glm::dvec3& emission) const;

  /// tau at the scalar s of the piece \p piece (monotone in s on it).
  double TauOnPiece(int piece, double s) const;

  /// The largest tau over [lo, hi] (lo <= hi, of the pieces \p first and \p last): at an end,
  /// at a knot between, or the largest MaxTau of the pieces wholly inside (a sparse table: two
  /// look-ups).
  double MaxTau(double lo, double hi, int first, int last) const;
  /// Level k holds the largest MaxTau of pieces i..i + 2^k - 1 at i.
  const std::vector<std::vector<double>>& GetMaxTauTable() const { return this->MaxTauTable; }

private:
  static glm::dvec3 Evaluate3(const std::vector<Node>& nodes, bool clamp, double s);
  void BuildPieces();
  // The means of tau and C tau over a run within one piece from tau and C at its ends.
  void TrapezoidMeans(double tauP, const glm::dvec3& colorP, double tauQ, const glm::dvec3& colorQ,
    double& tau, glm::dvec3& emission) const;
  // tau at piece.X + y and the integrals of tau and C tau over [piece.X, piece.X + y].
  void PieceIntegrals(
    const Piece& piece, double y, double& tauAt, double& tau, glm::dvec3& emission) const;

  std::vector<Node> OpacityNodes;
  std::vector<Node> ColorNodes;
  bool ClampOpacity = true;
  bool ClampColor = true;
  double UnitDistance = 1.0;
  std::vector<double> Breakpoints;
  std::vector<Piece> Pieces;
  std::vector<double> Starts; // the pieces' X, searched without the rest of them
  std::vector<std::vector<double>> MaxTauTable;
  std::string Warning;
};

/// A ray clipped to the volume: world point Origin + t * Direction (unit length) for t in
/// [T0, T1], and the same line in index coordinates for sampling.
struct Ray
{
  glm::dvec3 Origin;
  glm::dvec3 Direction;
  double T0 = 0.0;
  double T1 = 0.0;
  // The length the budget control spreads its error budget over: Length(), or the ray's
  // length through the whole dataset when the volume is a brick of it.
  double BudgetLength = 0.0;
  glm::dvec3 IndexOrigin;
  glm::dvec3 IndexDirection;

  double Length() const { return this->T1 - this->T0; }
  glm::dvec3 IndexAt(double t) const { return this->IndexOrigin + t * this->IndexDirection; }
};

/// Clips origin + t * direction, t >= 0, to the volume's bounds. Returns false (and an empty
/// ray) if it misses; the direction is normalised (it must be non-zero and finite).
bool MakeRay(const Volume& volume, const glm::dvec3& origin, const glm::dvec3& direction, Ray& ray);

/// What one evaluation of the integrand gives: the scalar, its extinction and colour.
struct Sample
{
  double Scalar;
  double Tau;
  glm::dvec3 Color;
};

/// What the budget control precomputes for a field and its transfer functions: the blocks
/// the opacity leaves empty, and the knots a sample may miss. Sharp knots end the pieces on
/// which tau changes by more than AVR_SHARP_DEPTH_CHANGE per voxel of travel at the field's
/// steepest slope, or are jumps of tau: features that s can cross or reach between samples
/// however close. Onset knots, where the opacity sets in from zero within the field's scalar
/// range, start what samples that all see nothing may miss, such as a thin shell of faint
/// material. Colour knots, where the colour's slope changes on pieces that emit, within that
/// range, start colours that samples on one side of them do not show (sharp knots are neither).
class SceneIndex
{
public:
  void Build(const Volume& field, const TransferFunction& transfer);

  /// AVR_BLOCK_EMPTY where the opacity is zero over the whole scalar range of block \p b,
  /// AVR_BLOCK_SHARP where a sharp knot lies within it, AVR_BLOCK_PLAIN elsewhere.
  int GetBlockKind(const glm::ivec3& b) const
  {
    return this
      ->Kinds[(static_cast<size_t>(b.z) * this->BlockCount.y + b.y) * this->BlockCount.x + b.x];
  }

  /// How many sharp (onset, colour) knots the pieces' starts 1..piece hold: a knot lies
  /// between the pieces of two scalars where these counts differ.
  int SharpKnotsThrough(int piece) const { return this->SharpThrough[piece]; }
  int OnsetKnotsThrough(int piece) const { return this->OnsetThrough[piece]; }
  int ColorKnotsThrough(int piece) const { return this->ColorThrough[piece]; }
  /// The largest sharp knot at or below the start of \p piece (-infinity if none): the knot
  /// between two scalars whose pieces' SharpKnotsThrough differ by one.
  double LastSharpKnot(int piece) const { return this->LastSharp[piece]; }
  bool HasSharpKnots() const { return this->SharpThrough.back() > 0; }
  bool HasOnsetKnots() const { return this->OnsetThrough.back() > 0; }
  bool HasColorKnots() const { return this->ColorThrough.back() > 0; }

private:
  glm::ivec3 BlockCount{ 0 };
  std::vector<unsigned char> Kinds;
  std::vector<int> SharpThrough; // per piece of the transfer functions
  std::vector<int> OnsetThrough;
  std::vector<int> ColorThrough;
  std::vector<double> LastSharp;
};

/// The field and transfer functions a ray is integrated through, and their index.
struct Scene
{
  const Volume* Field = nullptr;
  const TransferFunction* Transfer = nullptr;
  const SceneIndex* Index = nullptr;

  Sample Evaluate(const Ray& ray, double t) const
  {
    Sample s;
    s.Scalar = this->Field->Sample(ray.IndexAt(t));
    s.Tau = this->Transfer->Tau(s.Scalar);
    s.Color = this->Transfer->Color(s.Scalar);
    return s;
  }
};

} // namespace avr

#endif
