// The emission-absorption model on the GPU: the GLSL side of Rendering/Core/avrModel.h.
// Pasted by vtkAdaptiveVolumeMapper into VTK's ray-cast fragment shader after VTK's own
// declarations (computeOpacity, computeColor, the in_* uniforms), with avrConstants.h and the
// mapper's own defines before it: the method switches, AVR_BREAKPOINT_SLOTS (the size of the
// breakpoint array: 64) and AVR_NO_SLOPE_BOUND (a block slope that bounds nothing: nearest
// reconstruction jumps).
//
// Scalars here are VTK's table coordinates (the texture value after in_volume_scale/bias:
// 0 and 1 are the ends of the data range the transfer-function tables span); lengths are
// dataset lengths, as the CPU path's world lengths; positions along a ray are t. GLSL has no
// namespaces: the core's avr::Ray is avrRay here, and so on (VTK 9.5 declares a Ray of its own).

// Loops over a fixed few items are written out by hand here and in the integrators:
// llvmpipe unrolls none and ends all of a shader's loops after 65535 iterations counted
// together, which per-node loops would spend in a few thousand steps.

// Float round-off of sums of halved steps, relative to the ray length (the C++ core's
// StepRoundOff, for single precision: some 16 units in the last place of t).
const float AVR_STEP_ROUND_OFF = 1e-6;


// Set by the mapper when VTK binds an already built program (vtkAdaptiveVolumeMapper::
// SetIntegratorUniforms). avr_uniformsFrame is the frame they were set for; avr_frame (a
// custom uniform of the volume's shader property, declared by VTK and uploaded on every
// frame) is the frame being drawn: where they differ the uniforms are stale and nothing is
// drawn (the mapper then draws the frame again).
uniform int avr_uniformsFrame;
uniform float avr_tolerance;
uniform float avr_initialStep; // h0, h_min, h_max, Riemann h: dataset lengths
uniform float avr_minStep;
uniform float avr_maxStep;
uniform float avr_riemannStep;
uniform int avr_maxStepsPerRay;
uniform vec3 avr_dimensions;   // points per axis
// Texel to table coordinate for 8-bit data (scale, bias), else (0, 0): VTK 9.1 reads an 8-bit
// texel k / 255 as k / 256 (0.4% of the range off); other types are right to 1e-5.
uniform vec2 avr_texelMap;
uniform float avr_tauMax;      // tau at AVR_ALPHA_MAX, per dataset length
// Min-max grid: per block of AVR_BLOCK_CELLS^3 cells, the scalar range, the bound on |grad s|
// along a unit dataset length (AVR_NO_SLOPE_BOUND if none), and 1 where the opacity is zero
// over the range.
uniform sampler3D avr_blocks;
uniform vec3 avr_blockCount;
uniform float avr_breakpoints[AVR_BREAKPOINT_SLOTS]; // sorted, table coordinates; 1e30 after

// A ray clipped to the volume and to the depth buffer, in index coordinates (point i at i).
struct avrRay
{
  vec3 IndexOrigin;
  vec3 IndexDirection; // per unit dataset length
  float T0;
  float T1;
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
};

// The ray of this fragment: the segment VTK's ray set-up leaves, from where the box, the near
// plane or a clipping plane lets it start (g_rayOrigin less VTK's jitter) to the volume's exit,
// the opaque geometry in the depth buffer or a clipping plane (g_rayTermination).
bool makeRay(out avrRay ray)
{
  // g_dirStep is one in_sampleDistance of dataset length, in texture coordinates; texel i
  // is centred at (i + 0.5) / N.
  vec3 texPerLength = g_dirStep / in_sampleDistance;
  float lengthSquared = dot(texPerLength, texPerLength);
  ray.IndexOrigin = ip_textureCoords.xyz * avr_dimensions - 0.5;
  ray.IndexDirection = texPerLength * avr_dimensions;
  // The grid's box; an axis with one point is a slab one spacing thick.
  vec3 lo = mix(vec3(0.0), vec3(-0.5), lessThan(avr_dimensions, vec3(1.5)));
  vec3 hi = max(avr_dimensions - 1.0, vec3(0.5));
  float t0 = dot(g_rayOrigin - g_rayJitter - ip_textureCoords.xyz, texPerLength) / lengthSquared;
  float t1 = dot(g_rayTermination - ip_textureCoords.xyz, texPerLength) / lengthSquared;
  t0 = max(t0, 0.0);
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
  ray.T0 = t0;
  ray.T1 = t1;
  return t1 > t0;
}

vec3 indexAt(avrRay ray, float t)
{
  return ray.IndexOrigin + t * ray.IndexDirection;
}

// A texel's value in table coordinates.
float tableCoordinate(float texel)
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
float pointScalar(ivec3 i)
{
  return tableCoordinate(texelFetch(in_volume[0], i, 0).r);
}

// The reconstructed scalar at continuous index coordinates (clamped to the grid), as
// avr::Volume::Sample. A NaN corner makes the cell NaN, i.e. transparent.
float sampleScalar(vec3 index)
{
  vec3 g = clamp(index, vec3(0.0), max(avr_dimensions - 1.0, vec3(0.0)));
#if AVR_NEAREST
  return pointScalar(ivec3(floor(g + 0.5)));
#elif AVR_EXACT_TRILINEAR
  ivec3 last = ivec3(avr_dimensions) - 1;
  ivec3 i0 = min(ivec3(g), max(last - 1, ivec3(0)));
  ivec3 i1 = min(i0 + 1, last);
  vec3 f = g - vec3(i0);
  float c00 = mix(pointScalar(ivec3(i0.x, i0.y, i0.z)), pointScalar(ivec3(i1.x, i0.y, i0.z)), f.x);
  float c10 = mix(pointScalar(ivec3(i0.x, i1.y, i0.z)), pointScalar(ivec3(i1.x, i1.y, i0.z)), f.x);
  float c01 = mix(pointScalar(ivec3(i0.x, i0.y, i1.z)), pointScalar(ivec3(i1.x, i0.y, i1.z)), f.x);
  float c11 = mix(pointScalar(ivec3(i0.x, i1.y, i1.z)), pointScalar(ivec3(i1.x, i1.y, i1.z)), f.x);
  return mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z);
#else
  // The texture unit's filtering, as the stock mapper: cheaper, with coarser weights (see
  // the mapper's header).
  return tableCoordinate(texture3D(in_volume[0], (g + 0.5) / avr_dimensions).r);
#endif
}

// tau from VTK's opacity table, which holds 1 - (1 - alpha)^(in_sampleDistance / u): the
// table's sample distance cancels. The series keeps small opacities exact in float.
float tauFromTable(float alphaTable)
{
  float a = clamp(alphaTable, 0.0, 1.0);
  float optical = a < 1e-3 ? a * (1.0 + a * (0.5 + a / 3.0)) : -log(max(1.0 - a, 1e-30));
  return min(optical / in_sampleDistance, avr_tauMax);
}

avrSample evaluate(avrRay ray, float t)
{
  avrSample s;
  s.Scalar = sampleScalar(indexAt(ray, t));
  if (isnan(s.Scalar))
  {
    s.Tau = 0.0;
    s.Color = vec3(0.0);
    return s;
  }
  vec4 scalar = vec4(s.Scalar);
  float alpha = computeOpacity(scalar);
  s.Tau = tauFromTable(alpha);
  s.Color = computeColor(scalar, alpha).rgb;
  return s;
}

// The block ahead of index point g along direction d: on a face, the one the ray enters.
ivec3 blockAt(vec3 g, vec3 d)
{
  vec3 c = g / float(AVR_BLOCK_CELLS);
  vec3 b = mix(floor(c), ceil(c) - 1.0, lessThan(d, vec3(0.0)));
  return ivec3(clamp(b, vec3(0.0), avr_blockCount - 1.0));
}

// Adds block b0 + offset (clamped to b1) to the range r.
void unionBlock(inout avrBlockRange r, ivec3 b0, ivec3 b1, ivec3 offset)
{
  vec4 b = texelFetch(avr_blocks, min(b0 + offset, b1), 0);
  r.MinScalar = min(r.MinScalar, b.x);
  r.MaxScalar = max(r.MaxScalar, b.y);
  r.MaxSlope = max(r.MaxSlope, b.z);
}

// Union of the ranges of the blocks overlapping the index-space box [lo, hi]. Unlike the C++
// (any box), at most two blocks per axis, written out: a wider box gets the range that bounds
// nothing (the guard then halves the step).
avrBlockRange getRange(vec3 lo, vec3 hi)
{
  ivec3 last = ivec3(avr_blockCount) - 1;
  ivec3 b0 = clamp(ivec3(floor(lo / float(AVR_BLOCK_CELLS))), ivec3(0), last);
  ivec3 b1 = clamp(ivec3(floor(hi / float(AVR_BLOCK_CELLS))), ivec3(0), last);
  if (any(greaterThan(b1 - b0, ivec3(1))))
  {
    return avrBlockRange(-1e30, 1e30, AVR_NO_SLOPE_BOUND);
  }
  avrBlockRange r = avrBlockRange(1e30, -1e30, 0.0);
  unionBlock(r, b0, b1, ivec3(0, 0, 0));
  unionBlock(r, b0, b1, ivec3(1, 0, 0));
  unionBlock(r, b0, b1, ivec3(0, 1, 0));
  unionBlock(r, b0, b1, ivec3(1, 1, 0));
  unionBlock(r, b0, b1, ivec3(0, 0, 1));
  unionBlock(r, b0, b1, ivec3(1, 0, 1));
  unionBlock(r, b0, b1, ivec3(0, 1, 1));
  unionBlock(r, b0, b1, ivec3(1, 1, 1));
  return r;
}

// One halving of the binary search below: count grows by step if the breakpoint there is
// below x (or equal to it, with orEqual).
int searchStep(int count, int step, float x, bool orEqual)
{
  float b = avr_breakpoints[count + step - 1];
  return (b < x || (orEqual && b == x)) ? count + step : count;
}

// How many breakpoints are <= x (orEqual) or < x, by binary search over the 64 sorted slots
// (unused ones hold 1e30): six halvings.
int countBreakpointsBelow(float x, bool orEqual)
{
  int count = searchStep(0, AVR_BREAKPOINT_SLOTS >> 1, x, orEqual);
  count = searchStep(count, AVR_BREAKPOINT_SLOTS >> 2, x, orEqual);
  count = searchStep(count, AVR_BREAKPOINT_SLOTS >> 3, x, orEqual);
  count = searchStep(count, AVR_BREAKPOINT_SLOTS >> 4, x, orEqual);
  count = searchStep(count, AVR_BREAKPOINT_SLOTS >> 5, x, orEqual);
  return searchStep(count, AVR_BREAKPOINT_SLOTS >> 6, x, orEqual);
}

// The smallest breakpoint above x (1e30 if none) and the largest below it (-1e30 if none).
float breakpointAbove(float x)
{
  return avr_breakpoints[countBreakpointsBelow(x, true)];
}

float breakpointBelow(float x)
{
  int count = countBreakpointsBelow(x, false);
  return count > 0 ? avr_breakpoints[count - 1] : -1e30;
}

// True if a breakpoint lies in the open interval (lo, hi).
bool hasBreakpointIn(float lo, float hi)
{
  return breakpointAbove(lo) < hi;
}

// True if a breakpoint lies in (lo, hi) but outside [seenLo, seenHi].
bool hasUnseenBreakpoint(float lo, float hi, float seenLo, float seenHi)
{
  return hasBreakpointIn(lo, min(seenLo, hi)) || hasBreakpointIn(max(seenHi, lo), hi);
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
