# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Speed against error: the benchmark that reproduces the paper's tables for this project's paths
and for the peers a user would pick instead.

For each scene (dataset, transfer-function preset, view, image size) it renders the reference
(the CPU path's certified integrator) and then, on the CPU path (the numerical core:
vtkAdaptiveVolumeIntegrator, or its Python extension on PyPI's VTK) and the GL path
(vtkAdaptiveVolumeMapper, read back as float):

- Riemann h in RIEMANN_STEPS, from 4 voxels down to 0.025: the "oracle" step of an epsilon is
  the coarsest of them that keeps it, which a user could find only by trying them all;
- Coupled and Decoupled, epsilon in TOLERANCES: under the budget control (ours, the default) at
  the default steps, and under the paper control (the method as published) at both of the
  paper's step tunings;

and the peers at the same h: vtkOpenGLGPUVolumeRayCastMapper (GL) and
vtkFixedPointVolumeRayCastMapper (CPU). Every image is compared with the reference: per channel
the percentage of covered rays whose error exceeds each epsilon, max and mean error, and the
integrand evaluations per ray where the method reports them. Times are medians of several
renders after a warm-up, and ratios to Riemann h = 0.1 on the same path, measured in the same
run. Then a convergence study (error against evaluations per ray), the growth of the cost
with the volume size, the image size and epsilon, and the cost against the sharpness of the
transfer function (a spike swept from half the scalar range down to 0.2% of it, on a head and
on Marschner-Lobb). avr_benchmark_report.py writes the results.

    run-benchmark.sh [--quick] [--out DIR] [--readme README.md] [--scenes ...] [--paths ...]

It uses only the adaptivevolume package's API common to both of its variants, so it runs on
Debian's VTK with the compiled module and on PyPI's VTK with the Python class (OSMesa, or EGL
on a GPU machine).
"""
import argparse
import itertools
import os
import platform
import statistics
import sys
import time
from dataclasses import dataclass, field
from typing import Callable, Dict, Optional, Tuple

import numpy as np
# Modules by name, not the vtk facade: the GPU run brings a VTK trimmed to these.
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkVersion
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkNIFTIImageReader
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkVolumeProperty
from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL overrides of the render window)

import adaptivevolume
from adaptivevolume import ImageIntegrator, capture_float, vtkAdaptiveVolumeMapper

import avr_benchmark_report as report

# The fixed steps, voxels: the paper's (0.5 to 0.1) and the coarser and finer steps around them
# that the oracle step of an epsilon may be.
RIEMANN_STEPS = (4.0, 3.0, 2.0, 1.5, 1.0, 0.75, 0.5, 0.4, 0.3, 0.2, 0.1, 0.05, 0.025)
TOLERANCES = (0.01, 0.005, 0.001)
# (h0, h_min, h_max) in voxels: the paper's CPU setting and its GPU tuning, under the paper
# control (the core's, through the package); the budget control runs at the classes' defaults
# ("default", set below).
TUNINGS = dict(adaptivevolume.PAPER_STEPS)
PAPER_TUNINGS = tuple(TUNINGS)
BASELINE_STEP = 0.1  # every time is also a ratio to Riemann at this step on the same path
# The paper's tables judge every row at one epsilon; fixed-step rows here are judged at this one.
TABLE_TOLERANCE = 0.005
# A method "keeps" epsilon where at most this fraction of covered rays exceeds it in any channel.
KEPT_FRACTION = 0.001
# The integrators stop a ray where T < Tolerance / 4: fixed-step rows run at the smallest
# epsilon of the table, so that the light they leave behind is within every epsilon.
FIXED_STEP_TOLERANCE = min(TOLERANCES)

# The MRI heads: file names in the folder --heads names, by default the one the build's CMake
# cache variable of this name found (Debian's mricron-data), which Module/setup.sh exports.
HEAD_FOLDER_VARIABLE = "AdaptiveVolume_MRI_DIR"
head_folder = os.environ.get(HEAD_FOLDER_VARIABLE, "")
HEAD = "ch2.nii.gz"
HEAD_FINE = "ch2better.nii.gz"
# The sharpness study: half-widths of a spike of opacity at the middle of the range, as
# fractions of the range, at this epsilon.
SHARPNESS_WIDTHS = {False: (0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002), True: (0.2, 0.01)}
SHARPNESS_TOLERANCE = 0.005
SHARPNESS_PEAK = 0.6

PATHS = ("CPU", "GL")
# The GL mapper's settings by their VTK names, and their defaults (the class's own).
MAPPER_SETTINGS = adaptivevolume.SETTINGS
METHODS = {"Riemann": vtkAdaptiveVolumeMapper.RIEMANN, "Coupled": vtkAdaptiveVolumeMapper.COUPLED,
           "Decoupled": vtkAdaptiveVolumeMapper.DECOUPLED, "Reference": adaptivevolume.REFERENCE}
CONTROLS = {"budget": vtkAdaptiveVolumeMapper.BUDGET, "paper": vtkAdaptiveVolumeMapper.PAPER}

# Renders are timed after one untimed warm-up until they have taken TIMED_S together (at least
# MIN_FRAMES, at most MAX_FRAMES of them), and their median kept: with five frames, renders of
# a few milliseconds moved 2.5 times between two runs of the same code.
TIMED_S = 0.3
MIN_FRAMES = 3
MAX_FRAMES = 300


# --- scenes ------------------------------------------------------------------------------------


marschner_lobb = adaptivevolume.marschner_lobb


def nifti(name):
    path = os.path.join(head_folder, name)
    if not os.path.exists(path):
        raise SystemExit("missing %s: install Debian's mricron-data (Module/setup.sh does), or "
                         "name the folder that holds it with --heads or %s"
                         % (path, HEAD_FOLDER_VARIABLE))
    reader = vtkNIFTIImageReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def ramp(size):
    """A linear field s = x + y/2 + z/4 on size^3 points: trilinear interpolation is exact, so
    with a linear transfer function the integrand is smooth along every ray."""
    image = vtkImageData()
    image.SetDimensions(size, size, size)
    z, y, x = np.mgrid[0:size, 0:size, 0:size].astype(np.float64)
    values = numpy_to_vtk((x + 0.5 * y + 0.25 * z).ravel(), deep=True)
    values.SetName("ramp")
    image.GetPointData().SetScalars(values)
    return image


@dataclass
class Scene:
    name: str
    what: str
    data: Callable[[], vtkImageData]
    preset: str
    view: Tuple[float, float, bool]  # azimuth, elevation (degrees) from the front, parallel
    pixels: int
    side: bool = False  # heads: seen from the left, the face in profile


def default_scenes(quick):
    if quick:
        return [
            Scene("MarschnerLobb24", "Marschner-Lobb 24^3, smooth", lambda: marschner_lobb(24),
                  "MarschnerLobbSmooth", (30.0, 20.0, True), 24),
            Scene("Spike24", "Marschner-Lobb 24^3, opacity spike", lambda: marschner_lobb(24),
                  "MarschnerLobbSpike", (30.0, 20.0, True), 24),
        ]
    return [
        Scene("MarschnerLobb128", "Marschner-Lobb 128^3, smooth ramp",
              lambda: marschner_lobb(128), "MarschnerLobbSmooth", (30.0, 20.0, True), 64),
        Scene("ch2", "MRI head ch2 (181x217x181, uint8, 1 mm)", lambda: nifti(HEAD),
              "MRIHead", (0.0, 0.0, True), 48, side=True),
        Scene("ch2better", "MRI head ch2better (301x370x316, uint8, 0.5 mm)",
              lambda: nifti(HEAD_FINE), "MRIHead", (0.0, 0.0, True), 48, side=True),
        Scene("ch2Band", "MRI head ch2, a thin band of opacity on skin and fat",
              lambda: nifti(HEAD), "MRIHeadBand", (0.0, 0.0, True), 48, side=True),
        Scene("ch2betterBand", "MRI head ch2better, a thin band of opacity on skin and fat",
              lambda: nifti(HEAD_FINE), "MRIHeadBand", (0.0, 0.0, True), 48, side=True),
        Scene("Spike", "Marschner-Lobb 64^3, opacity spike of half-width 1%",
              lambda: marschner_lobb(64), "MarschnerLobbSpike", (30.0, 20.0, True), 64),
        Scene("OpaqueBand", "Marschner-Lobb 64^3, alpha = 1 band",
              lambda: marschner_lobb(64), "OpaqueBand", (30.0, 20.0, True), 64),
        Scene("MostlyEmpty", "Marschner-Lobb 64^3, opacity above 0.88 only",
              lambda: marschner_lobb(64), "MostlyEmpty", (30.0, 20.0, True), 64),
    ]


def volume_property(preset, data):
    low, high = data.GetPointData().GetScalars().GetRange()
    prop = vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    adaptivevolume.apply_preset(preset, prop, low, high)
    return prop


def set_view(renderer, scene):
    camera = renderer.GetActiveCamera()
    if scene.side:
        camera.SetViewUp(0.0, 0.0, 1.0)
        camera.SetPosition(-1.0, 0.0, 0.0)
        camera.SetFocalPoint(0.0, 0.0, 0.0)
    else:
        camera.SetViewUp(0.0, 1.0, 0.0)
        camera.SetPosition(0.0, 0.0, 1.0)
        camera.SetFocalPoint(0.0, 0.0, 0.0)
    azimuth, elevation, parallel = scene.view
    camera.SetParallelProjection(parallel)
    renderer.ResetCamera()
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    renderer.ResetCamera()
    renderer.ResetCameraClippingRange()


# --- configurations ----------------------------------------------------------------------------


@dataclass
class Config:
    method: str  # Reference, Riemann, Coupled, Decoupled
    step: Optional[float] = None  # Riemann h, voxels
    tolerance: Optional[float] = None
    control: Optional[str] = None  # paper, budget
    tuning: Optional[str] = None  # a key of TUNINGS

    @property
    def label(self):
        if self.method == "Reference":
            return "Reference"
        if self.method == "Riemann":
            return "Riemann h=%g" % self.step
        h0, hmin, hmax = TUNINGS[self.tuning]
        return "%s eps=%g %s (%g, %g, %g)" % (self.method, self.tolerance, self.control, h0,
                                             hmin, hmax)


def fixed_step_configs(steps):
    return [Config("Riemann", step=h) for h in steps]


def adaptive_configs(tolerances, tunings):
    """The budget control at the default steps, the paper control at the paper's tunings;
    ordered so that the GL mapper recompiles only when method or control change."""
    configs = []
    for method in ("Coupled", "Decoupled"):
        configs += [Config(method, tolerance=eps, control="budget", tuning="default")
                    for eps in tolerances]
        configs += [Config(method, tolerance=eps, control="paper", tuning=tuning)
                    for tuning in tunings for eps in tolerances]
    return configs


def settings_of(config):
    """A config as the integrators' settings by their VTK names."""
    settings = {"IntegrationMethod": METHODS[config.method]}
    if config.method == "Riemann":
        settings.update(RiemannStep=config.step, Tolerance=FIXED_STEP_TOLERANCE)
    elif config.method != "Reference":
        h0, hmin, hmax = TUNINGS[config.tuning]
        settings.update(ErrorControl=CONTROLS[config.control], InitialStep=h0, MinStep=hmin,
                        MaxStep=hmax, Tolerance=config.tolerance)
    return settings


def configure(mapper, settings):
    """The GL mapper with these settings and its defaults for the others, the steps widened
    first so that no intermediate state is invalid."""
    values = dict(MAPPER_DEFAULTS, **settings)
    mapper.SetMinStep(min(values["MinStep"], mapper.GetMinStep()))
    mapper.SetMaxStep(max(values["MaxStep"], mapper.GetMaxStep()))
    for name in MAPPER_SETTINGS:
        getattr(mapper, "Set" + name)(values[name])


MAPPER_DEFAULTS = {name: getattr(vtkAdaptiveVolumeMapper(), "Get" + name)()
                   for name in MAPPER_SETTINGS}
TUNINGS["default"] = tuple(MAPPER_DEFAULTS[name] for name in ("InitialStep", "MinStep", "MaxStep"))


# --- measuring ---------------------------------------------------------------------------------


def timed(render):
    """Median seconds of several calls of render() after one untimed call, and their number."""
    render()
    seconds = []
    while len(seconds) < MIN_FRAMES or (sum(seconds) < TIMED_S and len(seconds) < MAX_FRAMES):
        start = time.perf_counter()
        render()
        seconds.append(time.perf_counter() - start)
    return statistics.median(seconds), len(seconds)


@dataclass
class Run:
    scene: str
    path: str  # CPU, GL
    renderer: str  # the class that drew it
    config: Config
    seconds: float
    frames: int
    rgba: np.ndarray  # pixels x 4, premultiplied
    evaluations: Optional[float] = None  # mean per covered ray
    truncated: int = 0
    errors: Dict[str, object] = field(default_factory=dict)


def compare(run, reference, covered):
    """Fills run.errors: per epsilon and channel the fraction of covered rays above it, and per
    channel the max and mean error, against the reference."""
    results = {eps: adaptivevolume.compare(run.rgba, reference, eps, covered)
               for eps in TOLERANCES}
    first = results[TOLERANCES[0]]
    run.errors = {"covered": first["covered"],
                  "above": {eps: r["above"] for eps, r in results.items()},
                  "max": first["max"], "mean": first["mean"]}


class Progress:
    """A one-line progress bar on stderr (a line per step where stderr is not a terminal)."""

    def __init__(self, total):
        self.total, self.done, self.start = total, 0, time.perf_counter()
        self.tty = sys.stderr.isatty()

    def step(self, what):
        self.done += 1
        width = 30
        filled = int(width * self.done / max(self.total, 1))
        line = "[%s%s] %d/%d %5.0f s  %s" % ("#" * filled, "." * (width - filled), self.done,
                                            self.total, time.perf_counter() - self.start, what)
        if self.tty:
            sys.stderr.write("\r" + line[:118].ljust(118))
            if self.done == self.total:
                sys.stderr.write("\n")
        else:
            sys.stderr.write(line + "\n")
        sys.stderr.flush()


# What drew a run, as the tables name it.
CPU_PATH = "vtkAdaptiveVolumeIntegrator" if adaptivevolume.COMPILED else "adaptivevolume._core"
GL_PATH = "vtkAdaptiveVolumeMapper"
PEERS = ((vtkOpenGLGPUVolumeRayCastMapper, "GL"), (vtkFixedPointVolumeRayCastMapper, "CPU"))


def add_volume(renderer, mapper, prop):
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    adaptivevolume.attach(volume)
    renderer.AddVolume(volume)
    return volume


def timed_cpu(integrator, camera, width, height, settings):
    """The CPU path's image of these settings, and its median time."""
    out = {}

    def render():
        out["image"] = integrator.render(camera, width, height, **settings)

    seconds, frames = timed(render)
    return out["image"], seconds, frames


class Bench:
    """One render window for the whole run (Xlib may abort on a second one), a renderer per
    scene, and one volume per mapper so that the adaptive mapper's GLSL, installed on its
    volume's shader property, reaches no other mapper."""

    def __init__(self, steps, tolerances, tunings, paths):
        self.steps, self.tolerances, self.tunings, self.paths = steps, tolerances, tunings, paths
        self.window = vtkRenderWindow()
        self.window.SetMultiSamples(0)
        self.window.SetSize(16, 16)
        self.window.Render()
        self.renderer_string = report.renderer_string(self.window)

    def runs_per_scene(self):
        per_path = len(self.steps) + len(adaptive_configs(self.tolerances, self.tunings))
        return 1 + len(self.paths) * (per_path + len(self.steps))  # the reference, each path

    def scene(self, scene, progress):
        data = scene.data()
        prop = volume_property(scene.preset, data)
        spacing = min(data.GetSpacing())
        renderer = vtkRenderer()
        renderer.SetBackground(0.0, 0.0, 0.0)
        self.window.SetSize(scene.pixels, scene.pixels)
        self.window.AddRenderer(renderer)
        probe = vtkVolume()  # sets the view from the bounds, then leaves
        probe.SetMapper(vtkOpenGLGPUVolumeRayCastMapper())
        probe.GetMapper().SetInputData(data)
        renderer.AddVolume(probe)
        set_view(renderer, scene)
        renderer.RemoveVolume(probe)
        camera = renderer.GetActiveCamera()
        width = height = scene.pixels
        cpu = ImageIntegrator(data, prop)

        def cpu_run(config):
            (rgba, evaluations, truncated), seconds, frames = timed_cpu(
                cpu, camera, width, height, settings_of(config))
            run = Run(scene.name, "CPU", CPU_PATH, config, seconds, frames, rgba)
            run.evaluations = float(evaluations[covered].mean()) if covered.any() else 0.0
            run.truncated = int(truncated)
            return run

        # The reference first: the covered rays are those it reports evaluations for.
        (reference_rgba, counted, _), _, _ = timed_cpu(cpu, camera, width, height,
                                                       settings_of(Config("Reference")))
        covered = counted > 0
        reference = cpu_run(Config("Reference"))
        runs = [reference]
        progress.step("%s: reference" % scene.name)

        fixed = fixed_step_configs(self.steps)
        adaptive = adaptive_configs(self.tolerances, self.tunings)
        if "CPU" in self.paths:
            for config in fixed + adaptive:
                runs.append(cpu_run(config))
                progress.step("%s: CPU %s" % (scene.name, config.label))

        if "GL" in self.paths:
            # Our GL mapper, a program at a time: its colour images and times first, then its
            # evaluation counts (EvaluationOutput recompiles: switched once per program).
            mapper = vtkAdaptiveVolumeMapper()
            mapper.SetInputData(data)
            volume = add_volume(renderer, mapper, prop)
            programs = [fixed] + [list(group) for _, group in itertools.groupby(
                adaptive, key=lambda c: (c.method, c.control))]
            for program in programs:
                batch = []
                for config in program:
                    configure(mapper, settings_of(config))
                    seconds, frames = timed(self.window.Render)
                    batch.append(Run(scene.name, "GL", GL_PATH, config, seconds, frames,
                                     capture_float(renderer)[0]))
                    progress.step("%s: GL %s" % (scene.name, config.label))
                mapper.EvaluationOutputOn()
                for run in batch:
                    configure(mapper, settings_of(run.config))
                    counts = capture_float(renderer)[0]
                    run.evaluations = float(counts[covered, 0].mean()) if covered.any() else 0.0
                    run.truncated = int((counts[:, 2] < 0).sum())
                mapper.EvaluationOutputOff()
                runs += batch
            renderer.RemoveVolume(volume)

        # The peers at the same steps, in world units.
        for peer_class, path in PEERS:
            if path not in self.paths:
                continue
            name = peer_class.__name__
            peer = peer_class()
            peer.SetInputData(data)
            peer.AutoAdjustSampleDistancesOff()
            peer.LockSampleDistanceToInputSpacingOff()
            peer.SetImageSampleDistance(1.0)
            volume = add_volume(renderer, peer, prop)
            for config in fixed:
                peer.SetSampleDistance(config.step * spacing)
                seconds, frames = timed(self.window.Render)
                runs.append(Run(scene.name, path, name, config, seconds, frames,
                                capture_float(renderer)[0]))
                progress.step("%s: %s %s" % (scene.name, name, config.label))
            renderer.RemoveVolume(volume)
            renderer.ReleaseGraphicsResources(self.window)

        for run in runs:
            compare(run, reference.rgba, covered)
        images = {"width": width, "height": height, "reference": reference.rgba}
        self.window.RemoveRenderer(renderer)
        return runs, images


# --- convergence and cost ----------------------------------------------------------------------


# The convergence study's series: fixed steps (voxels) and tolerances.
CONVERGENCE = {
    False: {"points": 33, "pixels": 32,
            "riemann": (4.0, 2.83, 2.0, 1.41, 1.0, 0.71, 0.5, 0.35, 0.25, 0.125, 0.0625),
            "simpson": (4.0, 2.83, 2.0, 1.41, 1.0, 0.71, 0.5, 0.35, 0.25),
            "tolerances": (1e-2, 1e-3, 1e-4, 1e-5, 1e-6)},
    True: {"points": 17, "pixels": 12, "riemann": (4.0, 2.0, 1.0), "simpson": (4.0, 2.0, 1.0),
           "tolerances": (1e-2, 1e-3)},
}
# The adaptive series' steps there: h_max well above the scenes' so that epsilon, not h_max,
# sets the step on smooth data.
CONVERGENCE_TUNING = (0.5, 0.1, 16.0)  # the budget control caps it at AVR_SAMPLE_CELLS
# Fixed-step series there stop rays only where T < this / 4: no termination error to speak of.
CONVERGENCE_FIXED_TOLERANCE = 1e-9
# The reference there: well below the float32 resolution of the images.
CONVERGENCE_REFERENCE_TOLERANCE = 1e-10


def convergence_count(quick):
    plan = CONVERGENCE[quick]
    return 2 * (2 * len(plan["riemann"]) + len(plan["simpson"]) + len(plan["tolerances"]))


def convergence(quick, progress):
    """Error against evaluations per ray on the CPU path, for the midpoint and stock Riemann
    sums, fixed-step Simpson (the coupled method with h0 = h_min = h_max under the paper control,
    which accepts every step at h_min) and adaptive coupled (budget), on smooth data (a linear
    field: trilinear interpolation is exact) and on trilinear data (Marschner-Lobb)."""
    plan = CONVERGENCE[quick]
    points, pixels = plan["points"], plan["pixels"]
    riemann, simpson, tolerances = plan["riemann"], plan["simpson"], plan["tolerances"]
    datasets = [("linear field %d^3 (smooth)" % points, ramp(points)),
                ("Marschner-Lobb %d^3 (trilinear)" % points, marschner_lobb(points))]
    rows = []
    for name, data in datasets:
        prop = volume_property("MarschnerLobbSmooth", data)
        # A unit distance of a tenth of the volume: rays absorb a fair share of their light.
        prop.SetScalarOpacityUnitDistance(points / 10.0)
        renderer = vtkRenderer()
        volume = vtkVolume()
        volume.SetMapper(vtkOpenGLGPUVolumeRayCastMapper())
        volume.GetMapper().SetInputData(data)
        renderer.AddVolume(volume)
        set_view(renderer, Scene("", "", None, "", (30.0, 20.0, True), pixels))
        cpu = ImageIntegrator(data, prop)
        camera = renderer.GetActiveCamera()
        reference, counted, _ = cpu.render(camera, pixels, pixels,
                                           IntegrationMethod=adaptivevolume.REFERENCE,
                                           ReferenceTolerance=CONVERGENCE_REFERENCE_TOLERANCE)
        covered = counted > 0

        def measure(series, parameter, **settings):
            rgba, evaluations, _ = cpu.render(camera, pixels, pixels, **settings)
            error = np.abs(rgba - reference)[covered].max(axis=1)
            rows.append({"data": name, "series": series, "parameter": parameter,
                         "evaluations": float(evaluations[covered].mean()),
                         "mean_error": float(error.mean()), "max_error": float(error.max())})
            progress.step("convergence: %s %s %g" % (name, series, parameter))

        for placement in ("Midpoint", "Stock"):
            for h in riemann:
                measure("Riemann " + placement.lower(), h, IntegrationMethod=METHODS["Riemann"],
                        RiemannPlacement=getattr(vtkAdaptiveVolumeMapper, placement.upper()),
                        RiemannStep=h, Tolerance=CONVERGENCE_FIXED_TOLERANCE)
        for h in simpson:
            measure("Simpson fixed step", h, IntegrationMethod=METHODS["Coupled"],
                    ErrorControl=CONTROLS["paper"], InitialStep=h, MinStep=h, MaxStep=h,
                    Tolerance=CONVERGENCE_FIXED_TOLERANCE)
        h0, hmin, hmax = CONVERGENCE_TUNING
        for eps in tolerances:
            measure("Coupled budget", eps, IntegrationMethod=METHODS["Coupled"],
                    ErrorControl=CONTROLS["budget"], InitialStep=h0, MinStep=hmin, MaxStep=hmax,
                    Tolerance=eps)
    return rows


# The cost study: volume sizes at a fixed image size, image sizes at a fixed volume size.
COST = {False: {"volumes": (64, 128, 256), "images": (32, 64, 128), "volume": 128, "image": 64},
        True: {"volumes": (16, 24, 32), "images": (16, 24, 32), "volume": 24, "image": 24}}
COST_CONFIGS = (Config("Riemann", step=0.5),
                Config("Coupled", tolerance=0.005, control="budget", tuning="default"))


def cost_cases(quick):
    """(volume points, image pixels): the volumes at the fixed image, the images at the fixed
    volume, the shared case once."""
    plan = COST[quick]
    return list(dict.fromkeys([(n, plan["image"]) for n in plan["volumes"]]
                              + [(plan["volume"], p) for p in plan["images"]]))


def cost_growth(quick, bench, progress):
    """Time and evaluations per ray of Riemann h = 0.5 and coupled (budget) epsilon = 0.005 on
    each path, against the volume size (image fixed) and the image size (volume fixed)."""
    rows = []
    for points, pixels in cost_cases(quick):
        scene = Scene("cost", "", lambda: marschner_lobb(points), "MarschnerLobbSmooth",
                      (30.0, 20.0, True), pixels)
        data = scene.data()
        prop = volume_property(scene.preset, data)
        renderer = vtkRenderer()
        bench.window.SetSize(pixels, pixels)
        bench.window.AddRenderer(renderer)
        mapper = vtkAdaptiveVolumeMapper()
        mapper.SetInputData(data)
        add_volume(renderer, mapper, prop)
        set_view(renderer, scene)
        camera = renderer.GetActiveCamera()
        cpu = ImageIntegrator(data, prop)
        _, counted, _ = cpu.render(camera, pixels, pixels, IntegrationMethod=METHODS["Riemann"])
        covered = counted > 0
        for config in COST_CONFIGS:
            row = {"volume": points, "pixels": pixels, "method": config.label}
            if "CPU" in bench.paths:
                (_, evaluations, _), seconds, _ = timed_cpu(cpu, camera, pixels, pixels,
                                                            settings_of(config))
                row.update(cpu_seconds=seconds,
                           cpu_evaluations=float(evaluations[covered].mean()))
            if "GL" in bench.paths:
                configure(mapper, settings_of(config))
                seconds, _ = timed(bench.window.Render)
                counts = capture_float(renderer, mapper)[1]
                row.update(gl_seconds=seconds, gl_evaluations=float(counts[covered].mean()))
            rows.append(row)
            progress.step("cost: %d^3, %d^2, %s" % (points, pixels, config.label))
        renderer.ReleaseGraphicsResources(bench.window)
        bench.window.RemoveRenderer(renderer)
    return rows


# --- sharpness ---------------------------------------------------------------------------------


def spike_property(data, width):
    """An opacity spike of half-width `width` (a fraction of the data range) at its middle, the
    presets' colour ramp."""
    prop = volume_property("MarschnerLobbSmooth", data)
    low, high = data.GetPointData().GetScalars().GetRange()
    opacity = prop.GetScalarOpacity()
    opacity.RemoveAllPoints()
    for x, a in ((0.0, 0.0), (0.5 - width, 0.0), (0.5, SHARPNESS_PEAK), (0.5 + width, 0.0),
                 (1.0, 0.0)):
        opacity.AddPoint(low + x * (high - low), a)
    return prop


def sharpness_count(quick):
    return 2 * len(SHARPNESS_WIDTHS[quick])


def sharpness(quick, steps, progress):
    """CPU path, epsilon = SHARPNESS_TOLERANCE: for a spike of each width, on the head and on
    Marschner-Lobb, the oracle Riemann step (the coarsest of `steps` keeping epsilon) against
    the default adaptive method, time and evaluations."""
    datasets = [("MarschnerLobb64", lambda: marschner_lobb(64), False, 48),
                ("ch2", lambda: nifti(HEAD), True, 40)]
    if quick:
        datasets = [("MarschnerLobb24", lambda: marschner_lobb(24), False, 16)]
    rows = []
    for name, make, side, pixels in datasets:
        data = make()
        renderer = vtkRenderer()
        probe = vtkVolume()
        probe.SetMapper(vtkOpenGLGPUVolumeRayCastMapper())
        probe.GetMapper().SetInputData(data)
        renderer.AddVolume(probe)
        view = (0.0, 0.0, True) if side else (30.0, 20.0, True)
        set_view(renderer, Scene("", "", None, "", view, pixels, side=side))
        camera = renderer.GetActiveCamera()
        for width in SHARPNESS_WIDTHS[quick]:
            cpu = ImageIntegrator(data, spike_property(data, width))
            reference, counted, _ = cpu.render(camera, pixels, pixels,
                                               **settings_of(Config("Reference")))
            covered = counted > 0

            def measure(config):
                (rgba, evaluations, _), seconds, _ = timed_cpu(cpu, camera, pixels, pixels,
                                                               settings_of(config))
                above = adaptivevolume.compare(rgba, reference, SHARPNESS_TOLERANCE, covered)
                return (max(above["above"]), seconds,
                        float(evaluations[covered].mean()) if covered.any() else 0.0)

            oracle = None
            for h in sorted(steps, reverse=True):
                above, seconds, evaluations = measure(Config("Riemann", step=h))
                if above <= KEPT_FRACTION:
                    oracle = (h, seconds, evaluations)
                    break
            finest = measure(Config("Riemann", step=min(steps)))
            above, seconds, evaluations = measure(Config("Coupled", tolerance=SHARPNESS_TOLERANCE,
                                                         control="budget", tuning="default"))
            rows.append({"data": name, "width": width, "adaptive_above": above,
                         "adaptive_seconds": seconds, "adaptive_evaluations": evaluations,
                         "oracle_step": oracle[0] if oracle else None,
                         "oracle_seconds": oracle[1] if oracle else None,
                         "oracle_evaluations": oracle[2] if oracle else None,
                         "finest_seconds": finest[1], "finest_evaluations": finest[2]})
            progress.step("sharpness: %s, half-width %g" % (name, width))
    return rows


# --- main --------------------------------------------------------------------------------------


def main(argv=None):
    global head_folder
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true",
                        help="tiny scenes and a subset of the methods (under a minute): a check "
                             "that the benchmark works, not a measurement")
    parser.add_argument("--out", default="benchmark-output", help="output folder")
    parser.add_argument("--readme", help="also write the results section into this README")
    parser.add_argument("--scenes", nargs="+", metavar="NAME",
                        help="only these scenes (default: all of the mode's)")
    parser.add_argument("--paths", nargs="+", choices=PATHS, default=list(PATHS),
                        help="the paths to measure, each with its peer (default: both; the "
                             "reference is rendered in any case)")
    parser.add_argument("--heads", default=head_folder, metavar="DIR",
                        help="the folder with %s and %s (default: $%s, %r)"
                             % (HEAD, HEAD_FINE, HEAD_FOLDER_VARIABLE, head_folder))
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    head_folder = args.heads

    if args.quick:
        steps, tolerances, tunings = (2.0, 0.5, BASELINE_STEP), (0.005,), ("cpu",)
    else:
        steps, tolerances, tunings = RIEMANN_STEPS, TOLERANCES, PAPER_TUNINGS
    bench = Bench(steps, tolerances, tunings, args.paths)
    scenes = default_scenes(args.quick)
    if args.scenes:
        unknown = set(args.scenes) - {s.name for s in scenes}
        if unknown:
            parser.error("unknown scenes %s; known: %s" % (", ".join(sorted(unknown)),
                                                           ", ".join(s.name for s in scenes)))
        scenes = [s for s in scenes if s.name in args.scenes]
    started = time.strftime("%Y-%m-%d %H:%M %Z")
    wall = time.perf_counter()
    measure_convergence = "CPU" in args.paths
    progress = Progress(len(scenes) * bench.runs_per_scene()
                        + (convergence_count(args.quick) + sharpness_count(args.quick)
                           if measure_convergence else 0)
                        + len(cost_cases(args.quick)) * len(COST_CONFIGS))

    runs, images = [], {}
    for scene in scenes:
        scene_runs, scene_images = bench.scene(scene, progress)
        runs += scene_runs
        images[scene.name] = (scene, scene_images, scene_runs)
    convergence_rows = convergence(args.quick, progress) if measure_convergence else []
    sharpness_rows = sharpness(args.quick, steps, progress) if measure_convergence else []
    cost_rows = cost_growth(args.quick, bench, progress)

    machine = {
        "date": started,
        # The command that ran this, as the wrapper that called it says (run-benchmark-gpu.sh).
        "command": " ".join([os.environ.get("AVR_BENCHMARK_COMMAND",
                                            "bash Testing/Benchmarks/run-benchmark.sh")] + list(
            sys.argv[1:] if argv is None else argv)),
        "cpu": report.cpu_name(),
        "cores": os.cpu_count(),
        "system": "%s %s" % (platform.system(), platform.release()),
        "vtk": vtkVersion.GetVTKVersion(),
        "renderer": bench.renderer_string,
        "seconds": time.perf_counter() - wall,
        "quick": args.quick,
        "variant": "compiled" if adaptivevolume.COMPILED else "Python (PyPI's VTK)",
        "paths": args.paths,
    }
    report.write_all(args.out, machine, runs, images, convergence_rows, cost_rows, sharpness_rows,
                     tolerances=TOLERANCES, table_tolerance=TABLE_TOLERANCE,
                     kept_fraction=KEPT_FRACTION, baseline_step=BASELINE_STEP,
                     sharpness_tolerance=SHARPNESS_TOLERANCE, readme=args.readme)
    print("wrote %s (%.0f s)" % (args.out, machine["seconds"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
