// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// adaptivevolume._core: the VTK-free numerical core for Python, for the users of PyPI's VTK
// (which ships no C++ SDK to build the VTK module against). Numpy arrays in and out; the
// Python package (Python/adaptivevolume) reads VTK's objects into them.
#include "avrConstants.h"
#include "avrImage.h"
#include "avrIntegrator.h"
#include "avrMarschnerLobb.h"
#include "avrModel.h"
#include "avrPresets.h"
#include "avrShaderInputs.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#ifdef __linux__
#include <sched.h>
#endif

namespace py = pybind11;

namespace
{
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

glm::dvec3 Vec3(const std::vector<double>& v, const char* what)
{
  if (v.size() != 3)
  {
    throw std::invalid_argument(std::string(what) + " needs 3 values");
  }
  return { v[0], v[1], v[2] };
}

// Scalars in VTK's point order (x fastest), as numpy's (nz, ny, nx). A C-contiguous array of
// a type the core reads is read in place, and held; any other is copied into doubles once.
avr::Volume MakeVolume(py::array scalars, const std::vector<double>& origin,
  const std::vector<double>& spacing, bool nearest)
{
  if (scalars.ndim() != 3)
  {
    throw std::invalid_argument("scalars must be a 3D array (nz, ny, nx)");
  }
  avr::ScalarArray values;
  const char kind = scalars.dtype().kind();
  const bool known = (kind == 'f' || kind == 'i' || kind == 'u') &&
    avr::ScalarTypeOf(
      kind == 'f', kind != 'u', static_cast<size_t>(scalars.itemsize()), &values.Type);
  if (!(scalars.flags() & py::array::c_style) || !known)
  {
    scalars = Doubles::ensure(scalars);
    values.Type = avr::ScalarType::Float64;
  }
  values.Data = scalars.data();
  values.Count = static_cast<size_t>(scalars.size());
  // The array is released with the GIL, whichever thread lets the volume go.
  PyObject* held = scalars.inc_ref().ptr();
  values.Owner = std::shared_ptr<const void>(values.Data, [held](const void*) {
    py::gil_scoped_acquire acquire;
    Py_DECREF(held);
  });
  const glm::ivec3 dims(static_cast<int>(scalars.shape(2)), static_cast<int>(scalars.shape(1)),
    static_cast<int>(scalars.shape(0)));
  avr::Volume volume;
  std::string error;
  if (!volume.Set(
        dims, Vec3(origin, "origin"), Vec3(spacing, "spacing"), std::move(values), nearest, &error))
  {
    throw std::invalid_argument(error);
  }
  return volume;
}

// Nodes as rows (x, value...) of an (n, 2) opacity or (n, 4) colour array.
std::vector<avr::TransferFunction::Node> Nodes(Doubles nodes, int columns, const char* what)
{
  if (nodes.ndim() != 2 || nodes.shape(1) != columns)
  {
    throw std::invalid_argument(
      std::string(what) + " must be an (n, " + std::to_string(columns) + ") array");
  }
  std::vector<avr::TransferFunction::Node> out;
  for (py::ssize_t i = 0; i < nodes.shape(0); ++i)
  {
    glm::dvec3 value(nodes.at(i, 1));
    if (columns == 4)
    {
      value = { nodes.at(i, 1), nodes.at(i, 2), nodes.at(i, 3) };
    }
    out.push_back({ nodes.at(i, 0), value });
  }
  return out;
}

avr::TransferFunction MakeTransfer(
  Doubles opacity, bool clampOpacity, Doubles color, bool clampColor, double unitDistance)
{
  avr::TransferFunction transfer;
  std::string error;
  if (!transfer.Set(Nodes(opacity, 2, "opacity"), clampOpacity, Nodes(color, 4, "color"),
        clampColor, unitDistance, &error))
  {
    throw std::invalid_argument(error);
  }
  return transfer;
}

// A setting's value from Python: a number for a real, an integer for an enumeration or a
// count (a bool is neither here, though Python counts it as one), refused by name.
template<class V>
V SettingValue(const std::string& name, const py::handle& value)
{
  constexpr bool real = std::is_floating_point_v<V>;
  if (py::isinstance<py::bool_>(value) || !py::hasattr(value, real ? "__float__" : "__index__"))
  {
    throw std::invalid_argument(name + " must be " + (real ? "a number" : "an integer") + " (got " +
      std::string(py::repr(value)) + ")");
  }
  if constexpr (real)
  {
    return py::float_(value.attr("__float__")()).cast<double>();
  }
  else
  {
    int overflow = 0;
    const long long v =
      PyLong_AsLongLongAndOverflow(py::int_(value.attr("__index__")()).ptr(), &overflow);
    if (overflow != 0 || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    {
      throw std::invalid_argument(
        name + " is out of range (got " + std::string(py::repr(value)) + ")");
    }
    return static_cast<V>(v);
  }
}

// The settings by their VTK names (avr's table, AVR_SETTINGS), from a dictionary in voxel
// units, as the VTK classes take them, to the core's world lengths; a name the VTK classes do
// not have is refused.
// The settings in voxel units, as the VTK classes take them, to the core's world lengths.
avr::Settings MakeSettings(const py::dict& d, double voxel)
{
  avr::Settings s;
  for (const auto& item : d)
  {
    const std::string name = py::str(item.first);
    bool known = false;
#define AVR_READ(setting, member, kind)                                                            \
  if (name == #setting)                                                                            \
  {                                                                                                \
    s.member = SettingValue<decltype(s.member)>(name, item.second);                                \
    known = true;                                                                                  \
  }
    AVR_SETTINGS(AVR_READ)
    AVR_CPU_SETTINGS(AVR_READ)
#undef AVR_READ
    if (!known)
    {
      throw std::invalid_argument("unknown setting \"" + name + "\"");
    }
  }
  return avr::InWorldLengths(s, voxel);
}

// The defaults by their VTK names, the enumerations as ints.
py::dict Defaults()
{
  const avr::Settings s;
  py::dict d;
#define AVR_WRITE(setting, member, kind) d[#setting] = avr::AccessorValue(s.member);
  AVR_SETTINGS(AVR_WRITE)
  AVR_CPU_SETTINGS(AVR_WRITE)
#undef AVR_WRITE
  return d;
}

// A volume and its transfer functions in the core's form, and their index, kept between
// images.
struct ImageScene
{
  ImageScene(avr::Volume field, avr::TransferFunction transfer)
    : Field(std::move(field))
    , Transfer(std::move(transfer))
  {
    this->Index.Build(this->Field, this->Transfer);
  }
  avr::Volume Field;
  avr::TransferFunction Transfer;
  avr::SceneIndex Index;
};

// The threads to integrate with: \p requested if positive, else one per core this process
// may run on.
unsigned ThreadCount(int requested)
{
  if (requested > 0)
  {
    return static_cast<unsigned>(requested);
  }
#ifdef __linux__
  cpu_set_t cpus;
  if (sched_getaffinity(0, sizeof(cpus), &cpus) == 0)
  {
    return static_cast<unsigned>(std::max(1, CPU_COUNT(&cpus)));
  }
#endif
  return std::max(1u, std::thread::hardware_concurrency());
}

// One ray per pixel centre of a width x height image, rows shared among the threads. The
// calling thread waits without the GIL and looks for signals (Ctrl-C) every
// SignalCheckInterval: on one, the rows not yet begun are skipped and the signal's exception
// raised.
constexpr std::chrono::milliseconds SignalCheckInterval(50);

py::tuple IntegrateImage(const ImageScene& image, Doubles ndcToWorld, int width, int height,
  const py::dict& settings, int threads)
{
  if (ndcToWorld.ndim() != 2 || ndcToWorld.shape(0) != 4 || ndcToWorld.shape(1) != 4)
  {
    throw std::invalid_argument("ndc_to_world must be a 4 x 4 matrix");
  }
  const avr::Settings voxelUnits = MakeSettings(settings, 1.0);
  const std::string invalid = avr::Validate(voxelUnits);
  if (!invalid.empty())
  {
    throw std::invalid_argument(invalid);
  }
  const avr::Settings s = avr::InWorldLengths(voxelUnits, image.Field.GetVoxelSize());
  avr::ImageRays rays;
  rays.Width = width;
  rays.Height = height;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      rays.NdcToWorld[c][r] = ndcToWorld.at(r, c); // numpy rows, GLM columns
    }
  }
  const std::string unusable = avr::CheckRays(rays);
  if (!unusable.empty())
  {
    throw std::invalid_argument("Cannot render: " + unusable);
  }
  py::array_t<float> rgba({ height, width, 4 });
  py::array_t<int> evaluations({ height, width });
  float* colorOut = rgba.mutable_data();
  int* countOut = evaluations.mutable_data();
  const avr::Scene scene{ &image.Field, &image.Transfer, &image.Index };
  std::atomic<int> nextRow(0), running(0);
  std::atomic<bool> interrupted(false);
  std::atomic<long long> truncated(0);
  auto work = [&] {
    for (int row; !interrupted && (row = nextRow++) < height;)
    {
      truncated += avr::IntegrateRow(scene, s, rays, row, colorOut, countOut).TruncatedRays;
    }
    --running;
  };
  std::vector<std::thread> pool(ThreadCount(threads));
  running = static_cast<int>(pool.size());
  {
    py::gil_scoped_release release;
    for (std::thread& t : pool)
    {
      t = std::thread(work);
    }
    while (running > 0)
    {
      std::this_thread::sleep_for(SignalCheckInterval);
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0)
      {
        interrupted = true;
        break;
      }
    }
    for (std::thread& t : pool)
    {
      t.join();
    }
  }
  if (interrupted)
  {
    throw py::error_already_set();
  }
  return py::make_tuple(rgba, evaluations, truncated.load());
}

// What the shader needs of one scene, kept between frames.
struct ShaderScene
{
  avr::ShaderTables Tables;
};
} // namespace

PYBIND11_MODULE(_core, m)
{
  m.doc() = "The VTK-free core of adaptivevolume: integration, shader inputs, test data.";

  m.def("defaults", &Defaults,
    "The integrators' defaults (lengths in voxel units), as the VTK classes have them.");
  m.def(
    "settings",
    [] {
      py::list out;
      for (const avr::SettingInfo& info : avr::SettingTable)
      {
        out.append(py::make_tuple(
          info.Name, avr::SettingKindNames[static_cast<int>(info.Kind)], info.CpuOnly));
      }
      return out;
    },
    "(name, kind, CPU path only) of every setting, in the VTK classes' order.");
  // The paper's (InitialStep, MinStep, MaxStep) in voxel units, for its PAPER control.
  auto steps = [](const avr::StepTuning& t) {
    return py::make_tuple(t.InitialStep, t.MinStep, t.MaxStep);
  };
  m.attr("PAPER_CPU_STEPS") = steps(avr::PaperCpuTuning);
  m.attr("PAPER_GPU_STEPS") = steps(avr::PaperGpuTuning);
  m.def("method_name", [](int v) { return avr::ValueName(static_cast<avr::Method>(v)); });
  m.def(
    "error_control_name", [](int v) { return avr::ValueName(static_cast<avr::ErrorControl>(v)); });
  m.def(
    "placement_name", [](int v) { return avr::ValueName(static_cast<avr::RiemannPlacement>(v)); });
  m.def(
    "compare",
    [](Doubles image, Doubles reference, double tolerance, const py::object& covered,
      const py::object& evaluations) {
      const py::ssize_t n = image.ndim() == 2 ? image.shape(0) : -1;
      if (n < 0 || image.shape(1) != 4 || reference.ndim() != 2 || reference.shape(0) != n ||
        reference.shape(1) != 4)
      {
        throw std::invalid_argument("compare needs two (pixels, 4) arrays of the same size");
      }
      auto perPixel = [n](const py::object& o, const char* what) {
        Doubles a = o.is_none() ? Doubles() : Doubles(o);
        if (!o.is_none() && (a.ndim() != 1 || a.shape(0) != n))
        {
          throw std::invalid_argument(std::string(what) + " needs one value per pixel");
        }
        return a;
      };
      const Doubles mask = perPixel(covered, "covered");
      const Doubles cost = perPixel(evaluations, "evaluations");
      const double* p = image.data();
      const double* q = reference.data();
      const avr::ImageError e = avr::CompareImages(
        n, tolerance,
        [p, q](std::int64_t i, double a[4], double b[4]) {
          std::copy(p + 4 * i, p + 4 * i + 4, a);
          std::copy(q + 4 * i, q + 4 * i + 4, b);
        },
        [&mask, &covered](std::int64_t i, const double a[4], const double b[4]) {
          return covered.is_none() ? avr::EitherHasAlpha(a, b) : mask.data()[i] != 0.0;
        },
        [&cost, &evaluations](
          std::int64_t i) { return evaluations.is_none() ? 0.0 : cost.data()[i]; });
      auto four = [](const double* v) { return std::vector<double>(v, v + 4); };
      py::dict out;
      out["covered"] = e.Covered;
      out["above"] = four(e.FractionAbove);
      out["max"] = four(e.MaxError);
      out["mean"] = four(e.MeanError);
      out["within"] = e.FractionWithin;
      out["mean_evaluations"] = e.MeanEvaluations;
      return out;
    },
    py::arg("image"), py::arg("reference"), py::arg("tolerance"), py::arg("covered") = py::none(),
    py::arg("evaluations") = py::none(),
    "The error of an RGBA image (pixels, 4) against a reference, as "
    "vtkAdaptiveVolumeImageComparison measures it (avr::CompareImages).");
  m.def(
    "validate", [](const py::dict& settings) { return avr::Validate(MakeSettings(settings, 1.0)); },
    "Empty when the settings are usable, else the message that says what is wrong with them.");
  m.attr("NO_INPUT_MESSAGE") = avr::NoInputMessage;
  m.def(
    "input_problem",
    [](bool empty, bool hasScalars, int components, const std::string& scalarsName, bool oriented) {
      return avr::InputProblem({ empty, hasScalars, components, scalarsName, oriented });
    },
    py::arg("empty"), py::arg("has_scalars"), py::arg("components"), py::arg("scalars_name"),
    py::arg("oriented"), "Empty when the core can read such an input, else the error to report.");
  m.def("node_bends", &avr::NodeBends, py::arg("midpoint"), py::arg("sharpness"),
    "Whether a VTK node's midpoint and sharpness bend the segment after it.");
  m.def("transfer_reading_warning", &avr::TransferReadingWarning, py::arg("nodes_bend"),
    py::arg("color_space_not_rgb"),
    "What reading VTK's transfer functions into the core loses (empty when nothing).");
  // The enumerations' values, as the VTK classes' constants.
  m.attr("RIEMANN") = static_cast<int>(avr::Method::Riemann);
  m.attr("COUPLED") = static_cast<int>(avr::Method::Coupled);
  m.attr("DECOUPLED") = static_cast<int>(avr::Method::Decoupled);
  m.attr("REFERENCE") = static_cast<int>(avr::Method::Reference);
  m.attr("BUDGET") = static_cast<int>(avr::ErrorControl::Budget);
  m.attr("PAPER") = static_cast<int>(avr::ErrorControl::Paper);
  m.attr("MIDPOINT") = static_cast<int>(avr::RiemannPlacement::Midpoint);
  m.attr("STOCK") = static_cast<int>(avr::RiemannPlacement::Stock);
  m.attr("ALPHA_MAX") = AVR_ALPHA_MAX;
  m.attr("MAX_PIECES") = avr::ShaderMaxPieces;
  m.attr("MIN_TOLERANCE") = avr::ShaderMinTolerance;
  m.attr("PIECE_TEXELS") = avr::ShaderPieceTexels;
  m.attr("BLOCK_TEXELS") = avr::ShaderBlockTexels;

  py::class_<ImageScene>(m, "ImageScene",
    "A volume (scalars (nz, ny, nx) in VTK's point order) and its piecewise-linear transfer "
    "functions (opacity rows (x, alpha), colour rows (x, r, g, b)) in the core's form.")
    .def(py::init([](py::array scalars, const std::vector<double>& origin,
                    const std::vector<double>& spacing, bool nearest, Doubles opacity,
                    bool clampOpacity, Doubles color, bool clampColor, double unitDistance) {
      return ImageScene(MakeVolume(scalars, origin, spacing, nearest),
        MakeTransfer(opacity, clampOpacity, color, clampColor, unitDistance));
    }),
      py::arg("scalars"), py::arg("origin"), py::arg("spacing"), py::arg("nearest"),
      py::arg("opacity"), py::arg("clamp_opacity"), py::arg("color"), py::arg("clamp_color"),
      py::arg("unit_distance"))
    .def_property_readonly(
      "warning", [](const ImageScene& s) { return s.Transfer.GetWarning(); },
      "What the core changed of the transfer functions (nodes outside [0, 1]), else empty.")
    .def("integrate", &IntegrateImage, py::arg("ndc_to_world"), py::arg("width"), py::arg("height"),
      py::arg("settings"), py::arg("threads") = 0,
      "Integrates one ray per pixel centre of a width x height image as a vtkRenderer places "
      "them; returns (rgba (h, w, 4) float32 premultiplied, evaluations (h, w), truncated "
      "rays). threads: how many to use (0: one per core the process may run "
      "on). Ctrl-C interrupts it.");

  py::class_<ShaderScene>(m, "ShaderScene",
    "The block grid, transfer-function pieces and texel mapping the GLSL integrator reads.")
    .def(
      py::init([](const ImageScene& image, const std::vector<double>& range, double unitDistance) {
        if (range.size() != 2)
        {
          throw std::invalid_argument("range needs 2 values");
        }
        return ShaderScene{ avr::MakeShaderTables(
          avr::Scene{ &image.Field, &image.Transfer, &image.Index }, range.data(), unitDistance,
          false) }; // VTK uploads what the Python variant is given
      }),
      py::arg("scene"), py::arg("range"), py::arg("unit_distance"))
    .def_property_readonly("block_count",
      [](const ShaderScene& s) {
        const glm::ivec3& b = s.Tables.BlockCount;
        return py::make_tuple(b.x, b.y, b.z);
      })
    .def_property_readonly("blocks",
      [](const ShaderScene& s) {
        const glm::ivec3& b = s.Tables.BlockCount;
        py::array_t<float> out({ b.z, b.y, avr::ShaderBlockTexels * b.x, 4 });
        std::copy(s.Tables.Blocks.begin(), s.Tables.Blocks.end(), out.mutable_data());
        return out;
      })
    .def_property_readonly("transfer",
      [](const ShaderScene& s) {
        const int rows = s.Tables.TransferRows;
        py::array_t<float> out({ rows, avr::ShaderPieceTexels, 4 });
        std::copy(s.Tables.Transfer.begin(), s.Tables.Transfer.end(), out.mutable_data());
        return out;
      })
    .def_property_readonly("piece_count", [](const ShaderScene& s) { return s.Tables.PieceCount; })
    .def_property_readonly(
      "piece_search_steps", [](const ShaderScene& s) { return s.Tables.PieceSearchSteps; })
    .def_property_readonly(
      "sharp_knots", [](const ShaderScene& s) { return s.Tables.SharpKnots > 0; })
    .def_property_readonly(
      "onset_knots", [](const ShaderScene& s) { return s.Tables.OnsetKnots > 0; })
    .def_property_readonly(
      "color_knots", [](const ShaderScene& s) { return s.Tables.ColorKnots > 0; })
    .def_property_readonly("voxel_size", [](const ShaderScene& s) { return s.Tables.VoxelSize; })
    .def(
      "uniforms",
      [](const ShaderScene& s, const py::dict& settings, const std::vector<double>& position,
        const std::vector<double>& focalPoint, const std::vector<double>& clippingRange,
        Doubles projection, Doubles dataToWorld, int blockUnit, int transferUnit) {
        auto matrix = [](Doubles m, const char* name) {
          if (m.ndim() != 2 || m.shape(0) != 4 || m.shape(1) != 4)
          {
            throw std::invalid_argument(std::string(name) + " needs 4 x 4 values");
          }
          glm::dmat4 out;
          for (int r = 0; r < 4; ++r)
          {
            for (int c = 0; c < 4; ++c)
            {
              out[c][r] = m.at(r, c); // numpy rows, GLM columns
            }
          }
          return out;
        };
        if (clippingRange.size() != 2)
        {
          throw std::invalid_argument("clipping_range needs 2 values");
        }
        const avr::ShaderView view = avr::ViewInData(Vec3(position, "position"),
          Vec3(focalPoint, "focal_point"), clippingRange[0], clippingRange[1],
          matrix(projection, "projection"), matrix(dataToWorld, "data_to_world"));
        py::list out;
        for (const avr::ShaderUniform& u : avr::ShaderUniforms(
               MakeSettings(settings, s.Tables.VoxelSize), s.Tables, view, blockUnit, transferUnit))
        {
          out.append(py::make_tuple(u.Name, u.Integer, u.Values));
        }
        return out;
      },
      py::arg("settings"), py::arg("position"), py::arg("focal_point"), py::arg("clipping_range"),
      py::arg("projection"), py::arg("data_to_world"), py::arg("block_unit"),
      py::arg("transfer_unit"),
      "(name, integer, values) of every uniform the GLSL declares, for settings in voxel units, "
      "a camera (position, focal point, clipping range, its 4 x 4 matrix from world to device "
      "coordinates) viewing a volume placed by "
      "data_to_world (its 4 x 4 matrix) and the texture units of the two samplers.");

  m.def(
    "shader_precision_warning",
    [](const ImageScene& scene, const std::vector<double>& range) {
      if (range.size() != 2)
      {
        throw std::invalid_argument("range needs 2 values");
      }
      return avr::ShaderPrecisionWarning(scene.Field, range.data(), false);
    },
    py::arg("scene"), py::arg("range"),
    "Empty where float positions and GL's texels resolve the volume (range: its scalars'), "
    "else a warning.");
  m.def("shader_tolerance_warning", &avr::ShaderToleranceWarning, py::arg("tolerance"),
    "Empty where the GLSL integrates at this tolerance, else what it does instead.");

  m.def(
    "shader_fallback_reason",
    [](const py::kwargs& given) {
      using Traits = avr::ShaderSceneTraits;
      const std::pair<const char*, bool Traits::*> flags[] = { { "image_data", &Traits::ImageData },
        { "composite_blend", &Traits::CompositeBlend },
        { "one_component_points", &Traits::OneComponentPoints }, { "shade", &Traits::Shade },
        { "transfer_function_2d", &Traits::TransferFunction2D },
        { "gradient_opacity", &Traits::GradientOpacity }, { "cropping", &Traits::Cropping },
        { "mask", &Traits::Mask }, { "oriented", &Traits::Oriented },
        { "single_slice", &Traits::SingleSliceUnsupported },
        { "unreadable", &Traits::Unreadable } };
      Traits traits;
      for (const auto& item : given)
      {
        const std::string name = py::str(item.first);
        if (name == "piece_count")
        {
          traits.PieceCount = item.second.cast<int>();
          continue;
        }
        const auto* flag = std::find_if(
          std::begin(flags), std::end(flags), [&name](const auto& f) { return name == f.first; });
        if (flag == std::end(flags))
        {
          throw std::invalid_argument("unknown scene trait \"" + name + "\"");
        }
        traits.*(flag->second) = item.second.cast<bool>();
      }
      return avr::ShaderFallbackReason(traits);
    },
    "Empty where the GLSL integrator draws such a scene (avr::ShaderSceneTraits, by "
    "snake_case keywords, the defaults for those not given), else what it does not model "
    "(avr::ShaderFallbackReason).");
  m.def("shader_fallback_warning", &avr::ShaderFallbackWarning, py::arg("reason"),
    "The warning a mapper gives when it falls back to the stock ray caster.");
  m.def("is_shader_uniform", &avr::IsShaderUniform, py::arg("name"),
    "Whether a custom uniform of the shader property is one of the GLSL's own.");
  m.def(
    "shader_replacements",
    [](const std::string& declarations, const std::string& custom, const std::string& proxy) {
      py::list out;
      for (const avr::ShaderReplacement& r : avr::ShaderReplacements(declarations, custom, proxy))
      {
        out.append(py::make_tuple(r.Vertex, r.Tag, r.Text));
      }
      return out;
    },
    py::arg("declarations"), py::arg("custom"), py::arg("proxy"),
    "(vertex, tag, text) of each of VTK's template tags the mappers replace "
    "(avr::ShaderReplacements).");
  m.def("shader_custom_declarations", &avr::ShaderCustomDeclarations, py::arg("vtk_declarations"),
    "What replaces //VTK::CustomUniforms::Dec: VTK's declarations less the GLSL's own.");

  m.def(
    "shader_declarations",
    [](int method, int control, int placement, bool nearest, bool exact, bool evaluations,
      int pieceSearchSteps, bool sharpKnots, bool onsetKnots, bool colorKnots,
      const py::dict& sources) {
      avr::ShaderSwitches s;
      s.PieceSearchSteps = pieceSearchSteps;
      s.SharpKnots = sharpKnots;
      s.OnsetKnots = onsetKnots;
      s.ColorKnots = colorKnots;
      s.IntegrationMethod = static_cast<avr::Method>(method);
      s.Control = static_cast<avr::ErrorControl>(control);
      s.Placement = static_cast<avr::RiemannPlacement>(placement);
      s.Nearest = nearest;
      s.ExactInterpolation = exact;
      s.EvaluationOutput = evaluations;
      auto text = [&sources](const char* key) { return sources[key].cast<std::string>(); };
      return avr::ShaderDeclarations(s,
        { text("constants"), text("model"), text("riemann"), text("paper"), text("budget"),
          text("raycast") });
    },
    "The GLSL declarations for these switches from the shader files' texts.");

  m.def(
    "marschner_lobb",
    [](int size, double frequency, double alpha) {
      if (size < 2)
      {
        throw std::invalid_argument("size must be at least 2");
      }
      py::array_t<float> out({ size, size, size });
      float* v = out.mutable_data();
      for (int k = 0; k < size; ++k)
      {
        for (int j = 0; j < size; ++j)
        {
          for (int i = 0; i < size; ++i)
          {
            *v++ = static_cast<float>(avr::MarschnerLobb(-1.0 + 2.0 * i / (size - 1),
              -1.0 + 2.0 * j / (size - 1), -1.0 + 2.0 * k / (size - 1), frequency, alpha));
          }
        }
      }
      return out;
    },
    py::arg("size"), py::arg("frequency") = 6.0, py::arg("alpha") = 0.25,
    "The Marschner-Lobb signal on size^3 points over [-1, 1]^3, as vtkMarschnerLobbSource.");

  m.def(
    "presets",
    [] {
      py::list out;
      for (const avr::Preset& p : avr::GetPresets())
      {
        py::list opacity, color;
        for (const avr::OpacityNode& n : p.Opacity)
        {
          opacity.append(py::make_tuple(n.X, n.Alpha));
        }
        for (const avr::ColorNode& n : p.Color)
        {
          color.append(py::make_tuple(n.X, n.R, n.G, n.B));
        }
        out.append(py::dict(py::arg("name") = p.Name, py::arg("description") = p.Description,
          py::arg("opacity") = opacity, py::arg("color") = color,
          py::arg("unit_distance") = avr::PresetUnitDistance));
      }
      return out;
    },
    "The named transfer-function presets over [0, 1], as vtkAdaptiveVolumePresets has them.");
}
