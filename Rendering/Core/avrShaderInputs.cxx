#include "avrShaderInputs.h"

#include "avrConstants.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace avr
{
namespace
{
// What the shader reads as "no breakpoint" (after the last) and "no slope bound" (nearest
// reconstruction jumps).
constexpr float NoBreakpoint = 1e30f;
constexpr float NoSlopeBound = 1e30f;
} // namespace

//------------------------------------------------------------------------------
std::string ShaderDefines(const ShaderSwitches& s)
{
  std::ostringstream defines;
  defines << "\n#define AVR_BREAKPOINT_SLOTS " << ShaderBreakpointSlots << "\n"
          << "#define AVR_NO_SLOPE_BOUND " << NoSlopeBound << "\n"
          << "#define AVR_NEAREST " << (s.Nearest ? 1 : 0) << "\n"
          << "#define AVR_EXACT_TRILINEAR " << (s.ExactInterpolation ? 1 : 0) << "\n"
          << "#define AVR_OUTPUT_EVALUATIONS " << (s.EvaluationOutput ? 1 : 0) << "\n";
  if (s.IntegrationMethod != Method::Riemann)
  {
    defines << "#define AVR_PAPER " << (s.Control == ErrorControl::Paper ? 1 : 0) << "\n"
            << "#define AVR_COUPLED " << (s.IntegrationMethod == Method::Coupled ? 1 : 0) << "\n";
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
  const bool adaptive = switches.IntegrationMethod != Method::Riemann;
  return ShaderDefines(switches) + sources.Constants + "\n" + sources.Model + "\n" +
    (adaptive ? sources.Adaptive : sources.Riemann) + "\n" + sources.RayCast + "\n";
}

//------------------------------------------------------------------------------
ShaderTables MakeShaderTables(const Volume& field, const TransferFunction& transfer,
  const double range[2], double texelUnit, double unitDistance)
{
  ShaderTables t;
  const double span = range[1] > range[0] ? range[1] - range[0] : 1.0;
  auto toTable = [range, span](double s) {
    return static_cast<float>(std::max(-1e30, std::min(1e30, (s - range[0]) / span)));
  };
  t.Dimensions = field.GetDimensions();
  t.BlockCount = field.GetBlockCount();
  t.Blocks.reserve(4 * static_cast<size_t>(t.BlockCount.x) * t.BlockCount.y * t.BlockCount.z);
  for (int z = 0; z < t.BlockCount.z; ++z)
  {
    for (int y = 0; y < t.BlockCount.y; ++y)
    {
      for (int x = 0; x < t.BlockCount.x; ++x)
      {
        const BlockRange& b = field.GetBlock({ x, y, z });
        t.Blocks.push_back(toTable(b.MinScalar));
        t.Blocks.push_back(toTable(b.MaxScalar));
        t.Blocks.push_back(
          std::isfinite(b.MaxSlope) ? static_cast<float>(b.MaxSlope / span) : NoSlopeBound);
        t.Blocks.push_back(transfer.MaxOpacity(b.MinScalar, b.MaxScalar) > 0.0 ? 0.0f : 1.0f);
      }
    }
  }
  for (double b : transfer.GetBreakpoints())
  {
    t.Breakpoints.push_back(toTable(b));
  }
  t.BreakpointCount = static_cast<int>(t.Breakpoints.size());
  t.Breakpoints.resize(ShaderBreakpointSlots, NoBreakpoint); // padded, or cut (see the count)
  t.TexelMap[0] = static_cast<float>(texelUnit / span);
  t.TexelMap[1] = texelUnit != 0.0 ? static_cast<float>(-range[0] / span) : 0.0f;
  t.TauMax = -std::log1p(-AVR_ALPHA_MAX) / unitDistance;
  t.VoxelSize = field.GetVoxelSize();
  return t;
}

//------------------------------------------------------------------------------
std::vector<ShaderUniform> ShaderUniforms(const Settings& s, const ShaderTables& t)
{
  auto f = [](const char* name, std::vector<float> values) {
    return ShaderUniform{ name, false, std::move(values) };
  };
  return {
    f("avr_tolerance", { static_cast<float>(s.Tolerance) }),
    f("avr_initialStep", { static_cast<float>(s.InitialStep) }),
    f("avr_minStep", { static_cast<float>(s.MinStep) }),
    f("avr_maxStep", { static_cast<float>(s.MaxStep) }),
    f("avr_riemannStep", { static_cast<float>(s.RiemannStep) }),
    ShaderUniform{ "avr_maxStepsPerRay", true, { static_cast<float>(s.MaxStepsPerRay) } },
    f("avr_dimensions", { float(t.Dimensions.x), float(t.Dimensions.y), float(t.Dimensions.z) }),
    f("avr_texelMap", { t.TexelMap[0], t.TexelMap[1] }),
    f("avr_tauMax", { static_cast<float>(t.TauMax) }),
    f("avr_blockCount", { float(t.BlockCount.x), float(t.BlockCount.y), float(t.BlockCount.z) }),
    f("avr_breakpoints", t.Breakpoints),
  };
}
} // namespace avr
