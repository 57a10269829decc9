// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The emission-absorption model on the GPU: the GLSL side of Core/avrModel.h.
// Pasted by vtkAdaptiveVolumeMapper into VTK's ray-cast fragment shader after VTK's own
// declarations (the in_* uniforms), with avrConstants.h and the mapper's own defines before it:
// the method switches, AVR_PIECE_SEARCH_STEPS (the binary search over the transfer-function
// pieces from the first of a bin), AVR_PIECE_TEXELS (a piece's texels), AVR_NO_SLOPE_BOUND (a
// block slope that bounds nothing: nearest reconstruction jumps), AVR_SHARP_KNOTS (whether the
// transfer functions have sharp knots, for which alone the guard reads the blocks),
// AVR_ONSET_KNOTS and AVR_COLOR_KNOTS (whether they have onset or colour knots within the
// data's range, past which alone it looks); without any of the three the guard has nothing to
// look for.
//
// Scalars here are VTK's table coordinates (the texture value after in_volume_scale/bias:
// 0 and 1 are the ends of the data range); lengths are dataset lengths, as the CPU path's world
// lengths; positions along a ray are t. GLSL has no namespaces: the core's avr::Ray is avrRay
// here, and so on (VTK 9.5 declares a Ray of its own).
//
// Loops over a fixed few items are written out by hand here and in the integrators:
// llvmpipe unrolls none and ends all of a shader's loops after 65535 iterations counted
// together, which per-node loops would spend in a few thousand steps.
//
// What a step costs is the code it holds, taken or not: llvmpipe runs every branch of an if
// (masking the lanes that do not take it), and a GPU's SIMD group runs every branch one of its
// lanes takes. The integrators therefore find each piece once and reuse it, and write out
// each kind of work once per iteration; a loop runs again only while one of its lanes needs
// it.

// Whether the guard has a knot to look past (avr::SceneIndex).
#define AVR_KNOTS (AVR_SHARP_KNOTS || AVR_ONSET_KNOTS || AVR_COLOR_KNOTS)

// Float round-off of sums of halved steps, relative to the ray length (the C++ core's
// StepRoundOff, for single precision: some 16 units in the last place of t).
const float AVR_STEP_ROUND_OFF = 1e-6;
// Where the C++ has infinity.
const float AVR_INFINITY = 1e30;

// The uniforms (avr::ShaderUniforms): custom uniforms of the volume's shader property, which
// VTK uploads on every frame; declared here, since VTK would declare a sampler as an int.
uniform float avr_tolerance;
uniform float avr_initialStep; // h0, h_min, h_max, Riemann h: dataset lengths
uniform float avr_minStep;
uniform float avr_maxStep;
uniform float avr_riemannStep;
uniform int avr_maxStepsPerRay;
uniform vec3 avr_dimensions;   // points per axis
// Texel to table coordinate (scale, bias) for 8- and 16-bit integers, which GL normalises,
// else (0, 0): VTK 9.1 reads an unsigned texel k / 255 as k / 256 (0.4% of the range off;
// 1.5e-5 for 16 bits), avr::ShaderTexelUnit.
uniform vec2 avr_texelMap;
uniform float avr_unitDistance; // the scalar opacity unit distance u, a dataset length
// The pixel's ray, affine in its device coordinates (x, y) (avr::ShaderPixelRays): a point,
// avr_pixelPoint + x avr_pixelPointX + y avr_pixelPointY in index coordinates, and the
// direction, likewise, in data coordinates; avr_spacing takes data to index lengths.
uniform vec3 avr_pixelPoint;
uniform vec3 avr_pixelPointX;
uniform vec3 avr_pixelPointY;
uniform vec3 avr_pixelDirection;
uniform vec3 avr_pixelDirectionX;
uniform vec3 avr_pixelDirectionY;
uniform vec3 avr_spacing;
// The camera's near plane in index coordinates g: dot(avr_nearNormal, g) is avr_nearOffsets.x
// on it, .y on the cap VTK clips the box at where the plane cuts the box (avr_nearCapped),
// whose fragments lie within .z of it (avr::ShaderProxy).
uniform vec3 avr_nearNormal;
uniform vec3 avr_nearOffsets;
uniform int avr_nearCapped;
// With AVR_WHOLE_BOUNDS: the box of the whole dataset this volume is a brick of, in index
// coordinates (avr::Volume::SetWholeBounds).
uniform vec3 avr_wholeMin;
uniform vec3 avr_wholeMax;
// Min-max grid: per block of AVR_BLOCK_CELLS^3 cells, AVR_BLOCK_TEXELS texels side by side
// along x: the scalar range, the bound on |grad s| along a unit dataset length, and its kind
// (AVR_BLOCK_*); the bounds on the slope's jump at faces normal to x, y and z and on the cross
// differences (avr::BlockRange; AVR_NO_SLOPE_BOUND where a bound is none).
uniform sampler3D avr_blocks;
uniform vec3 avr_blockCount;
// The transfer functions' pieces, a row each (avr::TransferFunction::Piece, in table
// coordinates; rows past the last, at least one, hold X = 1e30 and the last's knot counts):
//   0: X, Alpha, Slope, Tau        1: Color, TauBefore      2: ColorSlope, EndTau
//   3: EmissionBefore, MaxTau      4: sharp, onset and colour knots through the piece, and the
//                                     last sharp knot at or below its start (SceneIndex)
//   5, 6, 7, 8: the sparse table of MaxTau, four levels a texel; 8.w: TauSlope.
// From row avr_binRow on, per bin of the equal bins of [0, 1] and the pieces' starts, its
// first piece and the start of the piece 2^(AVR_PIECE_SEARCH_STEPS - 1) on, two bins a texel,
// AVR_PIECE_TEXELS texels a row (avr::ShaderPieceBinsPerPiece). The bin of s is
// s * avr_pieceBins.x + avr_pieceBins.y, clamped to [0, avr_pieceBins.z].
uniform sampler2D avr_transfer;
uniform vec3 avr_pieceBins;
uniform int avr_binRow;

// A ray clipped to the volume and to the depth buffer, in index coordinates (point i at i).
struct avrRay
{
  vec3 IndexOrigin;
  vec3 IndexDirection; // per unit dataset length
  float T0;
  float T1;
  // The length the budget control spreads its error budget over: T1 - T0, or the ray's
  // length through the whole dataset when the volume is a brick of it.
  float BudgetLength;
};

struct avrSample
{
  float Scalar;
  float Tau;
  vec3 Color;
};

struct avrBlockRange
{
  float MinScalar;
  float MaxScalar;
  float MaxSlope;
  float Kind; // the largest AVR_BLOCK_* of the blocks (AVR_BLOCK_SHARP: one holds a sharp knot)
  vec3 MaxKink;  // the largest jump of ds/di at a face normal to axis i
  float MaxCross; // the largest cross difference
};

// Clips [t0, t1] of the ray to the box [lo, hi] (index coordinates); false if nothing is left.
bool avrClipToBox(vec3 lo, vec3 hi, avrRay ray, inout float t0, inout float t1)
{
  for (int k = 0; k < 3; ++k)
  {
    float d = ray.IndexDirection[k];
    if (d == 0.0)
    {
      if (ray.IndexOrigin[k] < lo[k] || ray.IndexOrigin[k] > hi[k])
      {
        return false;
      }
      continue;
    }
    float a = (lo[k] - ray.IndexOrigin[k]) / d;
    float b = (hi[k] - ray.IndexOrigin[k]) / d;
    t0 = max(t0, min(a, b));
    t1 = min(t1, max(a, b));
  }
  return t1 > t0;
}

// The point of this pixel's ray at window depth z, in data coordinates, through VTK's float
// matrices: enough to tell the cap's fragments by.
vec3 avrPixelPoint(float z)
{
  vec2 window = 2.0 * (gl_FragCoord.xy - in_windowLowerLeftCorner) * in_inverseWindowSize - 1.0;
  float depth = (2.0 * z - gl_DepthRange.near - gl_DepthRange.far) / gl_DepthRange.diff;
  vec4 p = in_inverseVolumeMatrix[0] * in_inverseModelViewMatrix * in_inverseProjectionMatrix *
    vec4(window, depth, 1.0);
  return p.xyz / p.w;
}

// The ray of this fragment's pixel, as the CPU path's: through the pixel's centre, made from
// uniforms computed in double (VTK's own, interpolated over the box's faces, is off by some
// 1e-4 voxels). It runs from where the near plane, the box or a clipping plane lets it start
// (g_rayOrigin less VTK's jitter, taken along it) to the volume's exit, the opaque geometry in
// the depth buffer or a clipping plane (g_rayTermination).
bool avrMakeRay(out avrRay ray)
{
  vec2 device = 2.0 * (gl_FragCoord.xy - in_windowLowerLeftCorner) * in_inverseWindowSize - 1.0;
  ray.IndexOrigin = avr_pixelPoint + device.x * avr_pixelPointX + device.y * avr_pixelPointY;
  ray.IndexDirection = normalize(avr_pixelDirection + device.x * avr_pixelDirectionX +
    device.y * avr_pixelDirectionY) / avr_spacing;
  // VTK's texture coordinates: texel i is centred at (i + 0.5) / N.
  float lengthSquared = dot(ray.IndexDirection, ray.IndexDirection);
  float t0 = dot((g_rayOrigin - g_rayJitter) * avr_dimensions - 0.5 - ray.IndexOrigin,
    ray.IndexDirection) / lengthSquared;
  float t1 = dot(g_rayTermination * avr_dimensions - 0.5 - ray.IndexOrigin, ray.IndexDirection) /
    lengthSquared;
  float towards = dot(avr_nearNormal, ray.IndexDirection);
  float tNear = -AVR_INFINITY;
  if (towards > 0.0)
  {
    tNear = (avr_nearOffsets.x - dot(avr_nearNormal, ray.IndexOrigin)) / towards;
  }
  if (avr_nearCapped != 0)
  {
    // A camera inside the volume: VTK's cap, grown by avrProxyVertex over the whole image,
    // draws every ray, from the near plane as the CPU path's; the faces beyond it draw none.
    vec4 fragment = ip_inverseTextureDataAdjusted * vec4(avrPixelPoint(gl_FragCoord.z), 1.0);
    if (abs(dot(avr_nearNormal, fragment.xyz * avr_dimensions - 0.5) - avr_nearOffsets.y) >
      avr_nearOffsets.z)
    {
      return false;
    }
    float tCap = (avr_nearOffsets.y - dot(avr_nearNormal, ray.IndexOrigin)) / towards;
    if ((t0 - tCap) * towards <= avr_nearOffsets.z)
    {
      t0 = tNear; // else a clipping plane starts it beyond the cap
    }
  }
  t0 = max(t0, tNear);
  // The grid's box; an axis with one point is a slab one spacing thick.
  vec3 lo = mix(vec3(0.0), vec3(-0.5), lessThan(avr_dimensions, vec3(1.5)));
  vec3 hi = max(avr_dimensions - 1.0, vec3(0.5));
  bool hit = avrClipToBox(lo, hi, ray, t0, t1);
  // The ray from where it enters the box (clamped to it against rounding), where the skip over
  // empty blocks starts in a block (from outside it, each of the 269 rays of the 0.5 mm head
  // that see nothing took 12 evaluations).
  ray.IndexOrigin = clamp(ray.IndexOrigin + t0 * ray.IndexDirection, lo, hi);
  tNear -= t0;
  ray.T0 = 0.0;
  ray.T1 = t1 - t0;
  ray.BudgetLength = ray.T1;
#if AVR_WHOLE_BOUNDS
  // From the near plane, where the CPU path's rays start, through the whole dataset's box.
  float w0 = tNear;
  float w1 = AVR_INFINITY;
  if (avrClipToBox(avr_wholeMin, avr_wholeMax, ray, w0, w1))
  {
    ray.BudgetLength = max(ray.BudgetLength, w1 - w0);
  }
#endif
  return hit;
}

vec3 avrIndexAt(avrRay ray, float t)
{
  return ray.IndexOrigin + t * ray.IndexDirection;
}

// A texel's value in table coordinates.
float avrTableCoordinate(float texel)
{
#if AVR_EXACT_TRILINEAR
  if (avr_texelMap.x != 0.0)
  {
    return texel * avr_texelMap.x + avr_texelMap.y;
  }
#endif
  return texel * in_volume_scale[0].r + in_volume_bias[0].r;
}

// The scalar at integer index i, in table coordinates.
float avrPointScalar(ivec3 i)
{
  return avrTableCoordinate(texelFetch(in_volume[0], i, 0).r);
}

// The reconstructed scalar at continuous index coordinates (clamped to the grid), as
// avr::Volume::Sample. A NaN corner makes the cell NaN, i.e. transparent.
float avrSampleScalar(vec3 index)
{
  vec3 g = clamp(index, vec3(0.0), max(avr_dimensions - 1.0, vec3(0.0)));
#if AVR_NEAREST
  return avrPointScalar(ivec3(floor(g + 0.5)));
#elif AVR_EXACT_TRILINEAR
  ivec3 last = ivec3(avr_dimensions) - 1;
  ivec3 i0 = min(ivec3(g), max(last - 1, ivec3(0)));
  ivec3 i1 = min(i0 + 1, last);
  vec3 f = g - vec3(i0);
  float c00 = mix(avrPointScalar(ivec3(i0.x, i0.y, i0.z)), avrPointScalar(ivec3(i1.x, i0.y, i0.z)), f.x);
  float c10 = mix(avrPointScalar(ivec3(i0.x, i1.y, i0.z)), avrPointScalar(ivec3(i1.x, i1.y, i0.z)), f.x);
  float c01 = mix(avrPointScalar(ivec3(i0.x, i0.y, i1.z)), avrPointScalar(ivec3(i1.x, i0.y, i1.z)), f.x);
  float c11 = mix(avrPointScalar(ivec3(i0.x, i1.y, i1.z)), avrPointScalar(ivec3(i1.x, i1.y, i1.z)), f.x);
  return mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z);
#else
  // The texture unit's filtering, as the stock mapper: cheaper, with coarser weights (see
  // the mapper's header).
  return avrTableCoordinate(texture3D(in_volume[0], (g + 0.5) / avr_dimensions).r);
#endif
}

// --- the transfer functions' pieces (avr::TransferFunction) --------------------------------

vec4 avrPieceTexel(int piece, int column)
{
  return texelFetch(avr_transfer, ivec2(column, piece), 0);
}

// One halving of the search below: the piece grows by step where the next one starts <= s.
int avrSearchStep(int piece, int step, float s)
{
  return avrPieceTexel(piece + step, 0).x <= s ? piece + step : piece;
}

// The bin of s: its first piece, and the start of the piece its search's first halving
// compares with.
vec2 avrBin(float s)
{
  int bin = int(clamp(s * avr_pieceBins.x + avr_pieceBins.y, 0.0, avr_pieceBins.z));
  int texel = bin / 2;
  vec4 pair = texelFetch(avr_transfer,
    ivec2(texel % AVR_PIECE_TEXELS, avr_binRow + texel / AVR_PIECE_TEXELS), 0);
  return bin == 2 * texel ? pair.xy : pair.zw;
}

// The last piece whose start is <= s; the first piece reaches to -infinity. From the first
// piece of the bin of s, a binary search over the 2^AVR_PIECE_SEARCH_STEPS - 1 pieces on that
// reach the bin's last, written out, its first halving against the start the bin holds (one
// texel read in all where each bin's scalars reach two pieces at most: evenly spaced nodes).
// The C++ passes the pieces of nearby samples as hints that save its searches; here there is
// none, for lanes of a SIMD group run both sides of a choice (llvmpipe runs all of them) and a
// hint that holds would save nothing.
int avrPieceOf(float s)
{
  vec2 bin = avrBin(s);
  int piece = int(bin.x);
#if AVR_PIECE_SEARCH_STEPS > 0
  piece += bin.y <= s ? (1 << (AVR_PIECE_SEARCH_STEPS - 1)) : 0;
#endif
#if AVR_PIECE_SEARCH_STEPS > 11
  piece = avrSearchStep(piece, 1024, s);
#endif
#if AVR_PIECE_SEARCH_STEPS > 10
  piece = avrSearchStep(piece, 512, s);
#endif
#if AVR_PIECE_SEARCH_STEPS > 9
  piece = avrSearchStep(piece, 256, s);
#endif
#if AVR_PIECE_SEARCH_STEPS > 8
  piece = avrSearchStep(piece, 128, s);
#endif
#if AVR_PIECE_SEARCH_STEPS > 7
  piece = avrSearchStep(piece, 64, s);
#endif
#if AVR_PIECE_SEARCH_STEPS > 6
  piece = avrSearchStep(piece, 32, s);
#endif
#if AVR_PIECE_SEARCH_STEPS > 5
  piece = avrSearchStep(piece, 16, s);
#endif
#if AVR_PIECE_SEARCH_STEPS > 4
  piece = avrSearchStep(piece, 8, s);
#endif
#if AVR_PIECE_SEARCH_STEPS > 3
  piece = avrSearchStep(piece, 4, s);
#endif
#if AVR_PIECE_SEARCH_STEPS > 2
  piece = avrSearchStep(piece, 2, s);
#endif
#if AVR_PIECE_SEARCH_STEPS > 1
  piece = avrSearchStep(piece, 1, s);
#endif
  return piece;
}


// The transfer functions at s as the budget control reads them (avr::TransferFunction::Point):
// tau and C, and the integrals of tau and C tau from the start of the piece s lies in.
struct avrPoint
{
  float Scalar;
  float Tau;
  vec3 Color;
  int Piece; // < 0: s is NaN
  float Offset; // s - X of its piece
  float TauIntegral;
  vec3 EmissionIntegral;
};

// Along a piece 1 - alpha = (1 - Alpha)(1 - q x), x = (s - X) / y in [0, 1], q = Slope y /
// (1 - Alpha), so that tau = Tau - ln(1 - q x) / u: the point's tau and integrals.
avrPoint avrTransferAt(float s)
{
  avrPoint p = avrPoint(s, 0.0, vec3(0.0), -1, 0.0, 0.0, vec3(0.0));
  if (isnan(s))
  {
    return p; // non-finite data is transparent
  }
  p.Piece = avrPieceOf(s);
  vec4 head = avrPieceTexel(p.Piece, 0); // X, Alpha, Slope, Tau
  vec3 color = avrPieceTexel(p.Piece, 1).rgb;
  vec3 colorSlope = avrPieceTexel(p.Piece, 2).rgb;
  float y = s - head.x;
  p.Offset = y;
  p.Color = color + colorSlope * y;
  float q = head.z * y / (1.0 - head.y);
  float logTerm, mean, moment; // -ln(1 - q), int_0^1 -ln(1 - q x) dx, and with x dx
  if (abs(q) < AVR_SERIES_BELOW)
  {
    // sum q^n / n, q^n / (n (n + 1)), q^n / (n (n + 2)), n = 1..12, by Horner's rule.
    logTerm = q * (1.0 + q * (1.0 / 2.0 + q * (1.0 / 3.0 + q * (1.0 / 4.0 + q * (1.0 / 5.0 +
      q * (1.0 / 6.0 + q * (1.0 / 7.0 + q * (1.0 / 8.0 + q * (1.0 / 9.0 + q * (1.0 / 10.0 +
      q * (1.0 / 11.0 + q / 12.0)))))))))));
    mean = q * (1.0 / 2.0 + q * (1.0 / 6.0 + q * (1.0 / 12.0 + q * (1.0 / 20.0 + q * (1.0 / 30.0 +
      q * (1.0 / 42.0 + q * (1.0 / 56.0 + q * (1.0 / 72.0 + q * (1.0 / 90.0 + q * (1.0 / 110.0 +
      q * (1.0 / 132.0 + q / 156.0)))))))))));
    moment = q * (1.0 / 3.0 + q * (1.0 / 8.0 + q * (1.0 / 15.0 + q * (1.0 / 24.0 + q * (1.0 / 35.0 +
      q * (1.0 / 48.0 + q * (1.0 / 63.0 + q * (1.0 / 80.0 + q * (1.0 / 99.0 + q * (1.0 / 120.0 +
      q * (1.0 / 143.0 + q / 168.0)))))))))));
  }
  else
  {
    float r = 1.0 - q;
    logTerm = -log(r);
    mean = 1.0 - r * logTerm / q;
    moment = (0.75 - r * logTerm - r + 0.5 * r * r * logTerm + 0.25 * r * r) / (q * q);
  }
  if (head.z == 0.0)
  {
    logTerm = mean = moment = 0.0;
  }
  p.Tau = head.w + logTerm / avr_unitDistance;
  p.TauIntegral = y * (head.w + mean / avr_unitDistance);
  p.EmissionIntegral =
    color * p.TauIntegral + colorSlope * (y * y * (0.5 * head.w + moment / avr_unitDistance));
  return p;
}

// The colour at the scalar s of the piece piece (past its ends too: its line).
vec3 avrColorOnPiece(int piece, float s)
{
  return avrPieceTexel(piece, 1).rgb +
    avrPieceTexel(piece, 2).rgb * (s - avrPieceTexel(piece, 0).x);
}

// The means of tau and C tau over a run within one piece from tau and C at its ends: the
// trapezoid rule in s, corrected by its leading error term (Euler-Maclaurin, -ds (f'(q) -
// f'(p)) / 12: where 1 - alpha runs linearly, ds tau' is u dtau^2 at either end to first order,
// with dtau = tau(q) - tau(p)), which is not small where tau curves fast, towards AVR_ALPHA_MAX.
void avrTrapezoidMeans(
  float tauP, vec3 colorP, float tauQ, vec3 colorQ, out float tau, out vec3 emission)
{
  float u = avr_unitDistance;
  float dTau = tauQ - tauP;
  tau = 0.5 * (tauP + tauQ) - u * dTau * dTau / 12.0;
  emission = 0.5 * (tauP * colorP + tauQ * colorQ) -
    (2.0 * dTau * (colorQ - colorP) + 0.5 * u * dTau * dTau * (colorP + colorQ)) / 12.0;
}

// The means of tau and of C tau over the scalars from p to q: what a segment of a ray along
// which s runs linearly from p to q absorbs and emits per unit length.
void avrSegmentMeans(avrPoint p, avrPoint q, out float tau, out vec3 emission)
{
  if (p.Piece < 0 || q.Piece < 0)
  {
    // Undefined data at an end: the segment is transparent.
    tau = 0.0;
    emission = vec3(0.0);
    return;
  }
  float ds = q.Scalar - p.Scalar;
  // The integrals grow with the offsets into the pieces: where a run is within
  // AVR_MEANS_FALLBACK of them, their difference would lose the digits the quotient divides
  // by, and the trapezoid rule in s takes the run instead (avrTrapezoidMeans).
  if (p.Piece == q.Piece)
  {
    if (abs(ds) <= AVR_MEANS_FALLBACK * max(abs(p.Offset), abs(q.Offset)))
    {
      avrTrapezoidMeans(p.Tau, p.Color, q.Tau, q.Color, tau, emission);
    }
    else
    {
      tau = (q.TauIntegral - p.TauIntegral) / ds;
      emission = (q.EmissionIntegral - p.EmissionIntegral) / ds;
    }
    tau = max(tau, 0.0);
    emission = max(emission, vec3(0.0));
    return;
  }
  // Across knots, which the trapezoid cannot see: the rest of the lower end's piece, the
  // pieces between whole, and the higher end's from its start. The rest is its piece's
  // integral less the lower end's, which loses the digits the offset has over the rest: where
  // the rest is within AVR_MEANS_FALLBACK of the offset, the trapezoid rule takes it.
  avrPoint lo = ds > 0.0 ? p : q;
  avrPoint hi = ds > 0.0 ? q : p;
  float nextX = avrPieceTexel(lo.Piece + 1, 0).x;
  vec4 loBefore = vec4(avrPieceTexel(lo.Piece, 3).rgb, avrPieceTexel(lo.Piece, 1).a);
  vec4 nextBefore = vec4(avrPieceTexel(lo.Piece + 1, 3).rgb, avrPieceTexel(lo.Piece + 1, 1).a);
  float rest = nextX - lo.Scalar;
  float restTau;
  vec3 restEmission;
  if (rest <= AVR_MEANS_FALLBACK * abs(lo.Offset))
  {
    avrTrapezoidMeans(lo.Tau, lo.Color, avrPieceTexel(lo.Piece, 2).a, // EndTau
      avrColorOnPiece(lo.Piece, nextX), restTau, restEmission);
    restTau *= rest;
    restEmission *= rest;
  }
  else
  {
    restTau = nextBefore.a - loBefore.a - lo.TauIntegral;
    restEmission = nextBefore.rgb - loBefore.rgb - lo.EmissionIntegral;
  }
  vec4 lastBefore = vec4(avrPieceTexel(hi.Piece, 3).rgb, avrPieceTexel(hi.Piece, 1).a);
  tau = max((restTau + (lastBefore.a - nextBefore.a) + hi.TauIntegral) / abs(ds), 0.0);
  emission = max(
    (restEmission + (lastBefore.rgb - nextBefore.rgb) + hi.EmissionIntegral) / abs(ds),
    vec3(0.0));
}

// tau on a piece at s (alpha linear, clamped).
float avrTauOnPiece(int piece, float s)
{
  vec4 head = avrPieceTexel(piece, 0);
  float alpha = clamp(head.y + head.z * (s - head.x), 0.0, AVR_ALPHA_MAX);
  return -log(1.0 - alpha) / avr_unitDistance;
}

// The largest MaxTau of 2^level pieces from piece on (the sparse table).
float avrMaxTauRun(int piece, int level)
{
  return avrPieceTexel(piece, 5 + level / 4)[level - 4 * (level / 4)];
}

// The largest tau over [lo, hi] (lo <= hi, of the pieces first and last): at an end, at a
// knot between, or the largest MaxTau of the pieces wholly inside.
float avrMaxTau(float lo, float hi, int first, int last)
{
  float m = max(avrTauOnPiece(first, lo), avrTauOnPiece(last, hi));
  if (last > first)
  {
    m = max(m, max(avrPieceTexel(first, 2).a, avrPieceTexel(last, 0).w));
  }
  if (last > first + 1)
  {
    // Two runs of 2^level pieces cover first + 1 .. last - 1.
    int count = last - first - 1;
    int level = int(floor(log2(float(count)) + 1e-4));
    m = max(m, max(avrMaxTauRun(first + 1, level), avrMaxTauRun(last - (1 << level), level)));
  }
  return m;
}

#if !AVR_EXACT_TRILINEAR
// tau from VTK's opacity table, which holds 1 - (1 - alpha)^(in_sampleDistance / u): the
// table's sample distance cancels. The series keeps small opacities exact in float.
float avrTauFromTable(float alphaTable)
{
  float a = clamp(alphaTable, 0.0, 1.0);
  float optical = a < 1e-3 ? a * (1.0 + a * (0.5 + a / 3.0)) : -log(max(1.0 - a, 1e-30));
  return min(optical / in_sampleDistance, -log(1.0 - AVR_ALPHA_MAX) / avr_unitDistance);
}
#endif

// What one evaluation of the integrand gives (avr::Scene::Evaluate): the scalar, its
// extinction and colour, from the pieces; with ExactInterpolation off from VTK's tables, as
// the stock mapper reads them.
avrSample avrEvaluate(avrRay ray, float t)
{
  float scalar = avrSampleScalar(avrIndexAt(ray, t));
#if AVR_EXACT_TRILINEAR
  avrPoint p = avrTransferAt(scalar);
  return avrSample(p.Scalar, p.Tau, p.Color);
#else
  if (isnan(scalar))
  {
    return avrSample(scalar, 0.0, vec3(0.0));
  }
  float alpha = computeOpacity(vec4(scalar));
  return avrSample(scalar, avrTauFromTable(alpha), computeColor(vec4(scalar), alpha).rgb);
#endif
}

// --- the min-max grid ----------------------------------------------------------------------

// The block ahead of index point g along direction d: on a face, the one the ray enters.
ivec3 avrBlockAt(vec3 g, vec3 d)
{
  vec3 c = g / float(AVR_BLOCK_CELLS);
  vec3 b = mix(floor(c), ceil(c) - 1.0, lessThan(d, vec3(0.0)));
  return ivec3(clamp(b, vec3(0.0), avr_blockCount - 1.0));
}

// Texel column of block b.
vec4 avrBlockTexel(ivec3 b, int column)
{
  return texelFetch(avr_blocks, ivec3(AVR_BLOCK_TEXELS * b.x + column, b.y, b.z), 0);
}

// Adds block b0 + offset (clamped to b1) to the blocks r.
void avrUnionBlock(inout avrBlockRange r, ivec3 b0, ivec3 b1, ivec3 offset)
{
  ivec3 at = min(b0 + offset, b1);
  vec4 b = avrBlockTexel(at, 0);
  vec4 bends = avrBlockTexel(at, 1);
  r.MinScalar = min(r.MinScalar, b.x);
  r.MaxScalar = max(r.MaxScalar, b.y);
  r.MaxSlope = max(r.MaxSlope, b.z);
  r.Kind = max(r.Kind, b.w);
  r.MaxKink = max(r.MaxKink, bends.xyz);
  r.MaxCross = max(r.MaxCross, bends.w);
}

// How far s along a line may leave the chord between two of its points (avrLineDeviation): the
// bend's share within cells and the kinks' at the cell faces (avr::ChordDeviation).
struct avrChordDeviation
{
  float Bend;
  float Kinks;
};

// The bound on |s - chord| anywhere along it.
float avrDeviationPeak(avrChordDeviation deviation)
{
  return deviation.Bend + deviation.Kinks;
}

// The bound on its mean over the chord.
float avrDeviationMean(avrChordDeviation deviation)
{
  return AVR_BEND_MEAN * deviation.Bend + AVR_KINK_MEAN * deviation.Kinks;
}

// How far s may lie from the chord between the index points from and to, a distance d apart
// along the index-space direction (per unit of d), within the blocks (avr::Volume::
// LineDeviation): the chord's bend over its length plus a quarter of the slope's jump at each
// cell face it crosses; AVR_INFINITY where the blocks bound nothing.
avrChordDeviation avrLineDeviation(avrBlockRange blocks, vec3 direction, vec3 from, vec3 to, float d)
{
  vec3 w = abs(direction);
  vec3 faces = abs(floor(to) - floor(from));
  bool unbent = blocks.MaxCross < AVR_NO_SLOPE_BOUND;
  bool unkinked = !any(greaterThan(faces * step(AVR_NO_SLOPE_BOUND, blocks.MaxKink), vec3(0.0)));
  return avrChordDeviation(
    unbent ? 2.0 * blocks.MaxCross * (w.x * w.y + w.x * w.z + w.y * w.z) * d * d / 8.0 : AVR_INFINITY,
    unkinked ? dot(faces * blocks.MaxKink, w) * d / 4.0 : AVR_INFINITY);
}

// The blocks the index-space box [lo, hi] overlaps: at most two per axis, written out, a wider
// box bounding nothing (as the C++'s stepBlocks).
avrBlockRange avrStepBlocks(vec3 lo, vec3 hi)
{
  ivec3 b0 = ivec3(floor(lo / float(AVR_BLOCK_CELLS)));
  ivec3 b1 = ivec3(floor(hi / float(AVR_BLOCK_CELLS)));
  if (any(greaterThan(b1 - b0, ivec3(1))))
  {
    return avrBlockRange(-1e30, 1e30, AVR_NO_SLOPE_BOUND, float(AVR_BLOCK_SHARP),
      vec3(AVR_NO_SLOPE_BOUND), AVR_NO_SLOPE_BOUND);
  }
  ivec3 last = ivec3(avr_blockCount) - 1;
  b0 = clamp(b0, ivec3(0), last);
  b1 = clamp(b1, ivec3(0), last);
  avrBlockRange r = avrBlockRange(1e30, -1e30, 0.0, float(AVR_BLOCK_PLAIN), vec3(0.0), 0.0);
  avrUnionBlock(r, b0, b1, ivec3(0, 0, 0));
  avrUnionBlock(r, b0, b1, ivec3(1, 0, 0));
  avrUnionBlock(r, b0, b1, ivec3(0, 1, 0));
  avrUnionBlock(r, b0, b1, ivec3(1, 1, 0));
  avrUnionBlock(r, b0, b1, ivec3(0, 0, 1));
  avrUnionBlock(r, b0, b1, ivec3(1, 0, 1));
  avrUnionBlock(r, b0, b1, ivec3(0, 1, 1));
  avrUnionBlock(r, b0, b1, ivec3(1, 1, 1));
  return r;
}

// What an integrator returns, as avr::RayResult.
struct avrRayResult
{
  vec4 Rgba;           // premultiplied colour, alpha = 1 - T(t1)
  float ErrorEstimate; // the integrator's own bound on the error of any channel
  int Evaluations;     // integrand evaluations (scalar sample + transfer functions)
  int Steps;           // steps tried, accepted or not
  int Rejections;      // steps refused by the error test or the guard
  bool Truncated;      // stopped at avr_maxStepsPerRay
};
