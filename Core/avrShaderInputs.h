// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// What the GLSL integrator reads besides VTK's own volume texture and what it is compiled with:
// the switches, the min-max block grid and the transfer functions' pieces in VTK's table
// coordinates, and the uniforms. Computed here once, VTK-free, for the compiled mapper and for
// the Python one (Python/pip).
#ifndef avrShaderInputs_h
#define avrShaderInputs_h

#include "avrIntegrator.h"
#include "avrModel.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace avr
{
/// The shader's search over the transfer functions' pieces is written out for up to 2^12 of
/// them (at least 1,024 nodes of each function).
constexpr int ShaderMaxPieceSearchSteps = 12;
constexpr int ShaderMaxPieces = 1 << ShaderMaxPieceSearchSteps;
/// Texels per piece in the transfer texture (the layout avrModel.glsl describes).
constexpr int ShaderPieceTexels = 9;
/// The float of a piece's texels that holds its steepest |dtau/ds|, the last: after the sparse
/// table of MaxTau from the sixth texel on, a level for each doubling up to ShaderMaxPieces.
constexpr int ShaderTauSlopeSlot = 4 * ShaderPieceTexels - 1;
static_assert(4 * 5 + ShaderMaxPieceSearchSteps + 1 <= ShaderTauSlopeSlot,
  "the sparse table of MaxTau reaches the slope's float");
/// Texels per block in the block texture, side by side along x (the layout avrModel.glsl
/// describes).
constexpr int ShaderBlockTexels = 2;
/// The shader finds a scalar's piece from the first piece of its bin, one of PieceBins equal
/// bins of the data range and the pieces' starts (two a texel of the transfer texture, after
/// the pieces), searching on only as far as a bin's pieces reach, its first halving against a
/// start the bin holds: a colour map's evenly spaced nodes take one texel read, where a search
/// over all pieces takes log2 of their count. The bins start at this
/// many per piece and double, to at most ShaderMaxPieces rows of them, while a bin holds more
/// than two pieces and doubling makes that fewer.
constexpr int ShaderPieceBinsPerPiece = 4;

/// The smallest tolerance the GLSL integrator keeps in float: a smaller one is raised to it.
/// Measured: at 3e-4 the GL path keeps epsilon on every ray of Marschner-Lobb, the spike and
/// the band; at 1e-4 it misses it on 5-8% of them and spends 12-20 times the CPU path's
/// evaluations (its estimates drown in round-off).
constexpr double ShaderMinTolerance = 3e-4;

/// The largest MaxStepsPerRay the shader takes (integer uniforms travel as floats here, exact
/// up to 2^24): a larger one is lowered to it.
constexpr int ShaderMaxStepsPerRay = 1 << 24;

/// Positions are float in VTK's GPU ray set-up and in the shader: a volume farther from the
/// world origin than this many of its smallest spacings is resolved there to less than 1/64
/// of a voxel (2^24 / 64).
constexpr double ShaderMaxVoxelsFromOrigin = 262144.0;

/// Whether scalars of \p type over \p range reach what normalised signed texels cannot hold:
/// the type's most negative value (-128, -32768) reads as the next one (GL clamps k / 127 to
/// -1). The compiled mapper then uploads them shifted to the unsigned type of their width
/// (k + 128, k + 32768), which holds every value; the Python one cannot choose what VTK uploads.
bool ShaderTexelsShifted(ScalarType type, const double range[2]);
/// What such scalars are shifted by: 2^(n - 1) (128, 32768), the signed range onto the unsigned.
double ShaderTexelShift(ScalarType type);

/// Empty where float positions resolve \p field and GL's texels hold its values (\p range,
/// its scalars' range, uploaded \p shifted or not), else a warning that the image may be wrong.
std::string ShaderPrecisionWarning(const Volume& field, const double range[2], bool shifted);

/// Empty where the shader integrates at \p tolerance, else what it does instead.
std::string ShaderToleranceWarning(double tolerance);

/// What a mapper is asked to draw, as far as the GLSL integrator's reach goes: each mapper
/// fills it from VTK's objects, and the rule and its words are the core's.
struct ShaderSceneTraits
{
  bool ImageData = true;          // the input is vtkImageData
  bool CompositeBlend = true;     // the blend mode
  bool OneComponentPoints = true; // the selected array: one component of point scalars
  bool Shade = false;
  bool TransferFunction2D = false;
  bool GradientOpacity = false;
  bool Cropping = false;
  bool Mask = false;
  bool Oriented = false;               // a direction matrix other than identity
  bool SingleSliceUnsupported = false; // an axis of one point, where the mapper has no slab
  bool Unreadable = false;             // the model refused the input or property (and said why)
  int PieceCount = 0;                  // of the transfer functions (ShaderTables::PieceCount)
};

/// Empty where the GLSL integrator draws such a scene, else what it does not model: the stock
/// ray caster draws it then.
std::string ShaderFallbackReason(const ShaderSceneTraits& scene);

/// The warning a mapper gives, once per reason, when it falls back.
std::string ShaderFallbackWarning(const std::string& reason);

/// What GL normalises a texel of 8- and 16-bit integers by, which VTK uploads as such (k / 255
/// unsigned, k / 127 signed, k / 65535, k / 32767), or 0 for the types VTK uploads as float.
/// VTK 9.1 maps unsigned 8- and 16-bit texels to its table as if GL divided by 2^n (k / 256:
/// 0.4% of the range off; 1.5e-5 of it for 16 bits, measured 7e-4 against the CPU path on the
/// spike and 0.01 in optically thick uint16 cells); the shader maps every normalised type
/// itself, exactly, whatever a VTK version does (avr_texelMap).
double ShaderTexelUnit(ScalarType type);

/// What chooses the GLSL that is compiled (everything else is a uniform).
struct ShaderSwitches
{
  Method IntegrationMethod = Method::Coupled; // Riemann, Coupled or Decoupled
  ErrorControl Control = ErrorControl::Budget;
  RiemannPlacement Placement = RiemannPlacement::Midpoint;
  bool Nearest = false;
  bool ExactInterpolation = true;
  bool EvaluationOutput = false;
  bool WholeBounds = false; // the field is a brick of a larger dataset (Volume::SetWholeBounds)
  int PieceSearchSteps = 0; // ShaderTables::PieceSearchSteps
  bool SharpKnots = false;  // ShaderTables::SharpKnots > 0: the guard reads the blocks
  bool OnsetKnots = false;  // ShaderTables::OnsetKnots > 0: the guard looks past onset knots
  bool ColorKnots = false;  // ShaderTables::ColorKnots > 0: the guard looks past colour knots
};

/// The #define lines the GLSL files are compiled with.
std::string ShaderDefines(const ShaderSwitches& switches);

/// The GLSL declarations that go after VTK's //VTK::ComputeRayDirection::Dec: the defines,
/// the constants header and the shader files, the method's integrator only.
struct ShaderSources
{
  std::string Constants, Model, Riemann, Paper, Budget, RayCast;
};
std::string ShaderDeclarations(const ShaderSwitches& switches, const ShaderSources& sources);

/// The scene as the shader reads it. Table coordinates: VTK's tables span the data range.
struct ShaderTables
{
  glm::ivec3 Dimensions{ 0 }; // points per axis
  glm::ivec3 BlockCount{ 0 };
  // Per block, ShaderBlockTexels texels: min, max, slope bound, kind (AVR_BLOCK_*); the kink
  // bounds along x, y and z and the cross-difference bound (BlockRange).
  std::vector<float> Blocks;
  /// Per piece ShaderPieceTexels RGBA texels, PieceRows rows (the pieces, then rows of X =
  /// 1e30 that a search may read past the last), then per bin its first piece and the start
  /// of the piece 2^(PieceSearchSteps - 1) on, 2 * ShaderPieceTexels bins a row: TransferRows
  /// rows in all.
  std::vector<float> Transfer;
  int PieceCount = 0; // more than ShaderMaxPieces: the shader cannot take them
  int PieceRows = 0;
  int TransferRows = 0;
  int PieceBins = 1;
  float PieceBinMap[2] = { 1.0f, 0.0f }; // a scalar's bin: int(s * map[0] + map[1])
  /// The binary search from a bin's first piece: 2^PieceSearchSteps - 1 pieces on at most.
  int PieceSearchSteps = 0;
  int SharpKnots = 0;
  int OnsetKnots = 0;
  int ColorKnots = 0;
  float TexelMap[2] = { 0.0f, 0.0f };
  bool TexelsShifted = false; // the texels hold the scalars shifted (ShaderTexelsShifted)
  double UnitDistance = 1.0;
  double VoxelSize = 1.0;
  glm::dvec3 Origin{ 0.0 }; // the field's first point, in data coordinates
  glm::dvec3 Spacing{ 1.0 };
  // The whole dataset's box (the field's own where it is the whole), in index coordinates.
  glm::dvec3 WholeMin{ 0.0 };
  glm::dvec3 WholeMax{ 0.0 };
};

/// The camera in the volume's data coordinates, for where the shader's rays start.
struct ShaderView
{
  glm::dvec3 NearPoint{ 0.0 };
  glm::dvec3 Normal{ 0.0, 0.0, -1.0 }; // unit length, away from the camera
  double CapOffset = 0.0;              // from the near plane to VTK's cap (below)
  glm::dvec3 CapCorners[4];            // where the view frustum's edges cross the cap's plane
  glm::dmat4 DeviceToData{ 1.0 };      // from normalised device coordinates
};

/// VTK starts the rays of a camera inside the volume beyond its near plane: it clips the box
/// at a cap there, offset by 0.1% of the clipping range and at least 1,000 float epsilons
/// (world lengths, which it adds in data coordinates; 9.1 to 9.7).
constexpr double ShaderNearOffsetShare = 1e-3;
constexpr double ShaderNearOffsetMinimum = 1000.0 * 1.1920928955078125e-7;

/// The view of a camera at \p position looking at \p focalPoint with the clipping range
/// [near, far] and \p projection from world to normalised device coordinates
/// (vtkCamera::GetCompositeProjectionTransformMatrix for the renderer's aspect, -1, 1), in the
/// data coordinates of a volume placed by \p dataToWorld (vtkProp3D::GetMatrix).
ShaderView ViewInData(const glm::dvec3& position, const glm::dvec3& focalPoint, double near,
  double far, const glm::dmat4& projection, const glm::dmat4& dataToWorld);

/// How the vertex shader (avrProxy.glsl) moves the box VTK draws so that every ray the CPU path
/// integrates gets a fragment: the rasteriser drops pixels within its sub-pixel precision of
/// the box's outline, and the cap of a camera inside the volume misses the rays that leave
/// the box before it. The faces move out by Push (data lengths per axis) from Center; the cap
/// (the vertices within CapTolerance of the plane dot(CapNormal, x) = CapPlane) grows about
/// CapCenter by CapScale over the whole image, and its fragments draw every ray (avrMakeRay):
/// the faces' draw none there.
struct ShaderProxy
{
  glm::dvec3 Center{ 0.0 };
  glm::dvec3 Push{ 0.0 };
  bool Capped = false; // VTK draws a cap: the camera's near plane cuts the box
  glm::dvec3 CapNormal{ 0.0 };
  double CapPlane = 0.0;      // dot(CapNormal, x) on the cap
  double CapTolerance = -1.0; // negative: no vertex is on the cap
  glm::dvec3 CapCenter{ 0.0 };
  double CapScale = 1.0;
};
ShaderProxy MakeShaderProxy(const ShaderTables& tables, const ShaderView& view);

/// Each pixel's ray as the CPU path makes it (avr::IntegrateRow: through the pixel's centre,
/// from the near plane towards the far one), as affine functions of the pixel's normalised
/// device coordinates (x, y), which the fragment shader evaluates (avrMakeRay): a point of it,
/// Point + x PointX + y PointY in index coordinates, on the plane parallel to the near plane
/// through the box's centre (the near plane where the centre is not beyond it), and its
/// direction, Direction + x DirectionX + y DirectionY in data coordinates. Computed in double,
/// so that float rounds each ray once: VTK's ray set-up, interpolated over the box's faces, is
/// off by some 1e-4 voxels, which put a GL ray grazing a head's thin band 1.4e-3 off the CPU
/// path's (the exact integrals of rays 2e-5 voxels apart differ there by 3e-4).
struct ShaderPixelRays
{
  glm::dvec3 Point{ 0.0 }, PointX{ 0.0 }, PointY{ 0.0 };
  glm::dvec3 Direction{ 0.0 }, DirectionX{ 0.0 }, DirectionY{ 0.0 };
};
ShaderPixelRays MakeShaderPixelRays(const ShaderTables& tables, const ShaderView& view);

/// A replacement of one of VTK's template tags in its fragment or vertex shader (VTK's
/// vtkShaderProperty::Add{Fragment,Vertex}ShaderReplacement, the first only).
struct ShaderReplacement
{
  bool Vertex = false;
  std::string Tag;
  std::string Text;
};

/// What both mappers install on the volume's shader property, and clear by the same tags: in
/// the fragment shader the custom uniforms' declarations \p custom (ShaderCustomDeclarations),
/// the GLSL \p declarations after computeRayDirection() (so after computeOpacity and
/// computeColor: VTK's code for that tag stays first) and the integration in place of the
/// per-sample compositing inside the marching loop; in the vertex shader the proxy's code
/// \p proxy (avrProxy.glsl) after the custom uniforms, and, before VTK's vertex code, the
/// box's vertex moved (avrProxyVertex), which VTK's code then reads in place of its input.
std::vector<ShaderReplacement> ShaderReplacements(
  const std::string& declarations, const std::string& custom, const std::string& proxy);

/// Share of the box's extent each face moves out by (a thousandth: a sixtieth of a pixel where
/// the box spans 16, over the rasteriser's 1/256), and no more than this share of the box's
/// distance to the near plane (it must not reach it) or of VTK's cap offset (a face must stay
/// clear of the cap). It decides which pixels get a fragment, and nothing of their rays, which
/// are made from the pixels (ShaderPixelRays). Measured before they were: a ten-thousandth
/// also gave both random scenes whose outline pixels had no fragment theirs.
constexpr double ShaderProxyPush = 1e-3;
/// The cap grows to this many times what covers the image (room for float on its far-out
/// triangles); vertices and fragments count as on it within this share of the cap offset of its
/// plane, or float's resolution of the box's coordinates where that is larger.
constexpr double ShaderCapMargin = 2.0;
constexpr double ShaderCapToleranceShare = 1e-2;
constexpr double ShaderCapToleranceUlps = 16.0;

/// \p range is the data range VTK's tables span; \p shifted: the texels are uploaded shifted.
ShaderTables MakeShaderTables(
  const Scene& scene, const double range[2], double unitDistance, bool shifted);

/// A uniform's name and value (a scalar, a vector of 2 or 3, or an array of floats).
struct ShaderUniform
{
  std::string Name;
  bool Integer = false;
  std::vector<float> Values;
};

/// Every uniform the GLSL declares, for \p settings in world lengths, with the texture units
/// the block and transfer samplers are bound to. Both mappers set them as custom uniforms of
/// the volume's shader property, which VTK uploads on every frame, the one that builds the
/// program included.
std::vector<ShaderUniform> ShaderUniforms(const Settings& settings, const ShaderTables& tables,
  const ShaderView& view, int blockUnit, int transferUnit);

/// Whether \p name is one of the GLSL's uniforms (theirs all begin avr_): what a mapper removes
/// from the shader property when it falls back, and what VTK does not declare.
bool IsShaderUniform(const std::string& name);

/// What replaces VTK's //VTK::CustomUniforms::Dec: VTK's declarations of the shader property's
/// custom uniforms (vtkOpenGLUniforms::GetDeclarations), less ours, which the GLSL declares
/// itself (VTK would declare a sampler as an int).
std::string ShaderCustomDeclarations(const std::string& vtkDeclarations);
} // namespace avr

#endif
