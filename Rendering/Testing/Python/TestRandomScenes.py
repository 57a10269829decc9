# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Random scenes through both paths against the CPU reference, for either variant of the package.

Each scene is drawn from its own seed (scene k of seed S is always the same): a grid of 2-20
points per axis with anisotropic spacing, scalars of any VTK type, transfer functions with
spikes, alpha = 1 bands, densely sampled curves or mostly nothing, linear or nearest
interpolation, parallel or perspective cameras, some inside the volume. For each, the CPU path
(coupled or decoupled, epsilon 0.01, 0.005 or 0.001) and the GL mapper (epsilon 0.01 or 0.005)
must give finite premultiplied pixels (0 <= rgb <= alpha <= 1) and keep epsilon (the GL path
epsilon + its float floor) on at least MIN_KEPT of the rays the reference covers.

    TestRandomScenes.py [--scenes N | --scene K | --cases S:K,... | --once-missed] [--seed S]
                        [--pixels P] [--no-gl] [--axis]

With --axis each scene is seen instead by a parallel camera down one of its axes (scene k: axis
k mod 3, from its far side where k is even), where s runs along the chord within cells and
bends only at cell faces.

The tests run a few dozen scenes and those that once missed; Testing/run-random-scenes.sh runs
a thousand.
"""
import argparse
import sys
import time

import numpy as np
from vtkmodules.vtkCommonCore import VTK_SIGNED_CHAR
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction, vtkRenderWindow,
                                         vtkRenderer, vtkVolume, vtkVolumeProperty)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factories)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

import adaptivevolume
from adaptivevolume import vtkAdaptiveVolumeMapper

MIN_KEPT = 0.999  # share of covered rays within epsilon, per scene
FLOAT_FLOOR = 2e-4  # the GL path's float arithmetic, as the C++ tests (avrMapperTestScene.h)
PREMULTIPLIED_SLACK = 1e-6  # float32 rounding of rgb against alpha
CPU_TOLERANCES = (0.01, 0.005, 0.001)
GL_TOLERANCES = (0.01, 0.005)
TYPES = (np.uint8, np.int8, np.uint16, np.int16, np.int32, np.float32, np.float64)
TRANSFER_KINDS = ("ramp", "spike", "opaque band", "sampled curve", "mostly empty")
# Scenes (seed, index) whose misses are known and not yet fixed: reported, not counted (README,
# Known limits). On the CPU path, long steps through sampled curves and a ramp whose estimates
# saw a sixth of their error, with no knot for the guard to charge. The Python variant cannot
# choose the texels VTK uploads.
KNOWN_MISSES = {
    (28, 580): "CPU: a sampled curve, a step's estimate short of its error: 1.02 eps",
    (33, 172): "CPU: a sampled curve, a step's estimate a sixth of its error: 1.63 eps",
    (33, 232): "CPU: a ramp, as (33, 172): 1.21 eps",
    (46, 395): "CPU: a sampled curve, no knot sharp, a long step whose s bends at cell faces "
               "between its samples: the estimates 9e-5 of optical depth, the error 0.01: 2.0 eps",
}
if not adaptivevolume.COMPILED:
    KNOWN_MISSES.update({
        (1, 912): "GL, Python variant: int8 scalars reaching -128, which GL's signed texels hold "
                  "as -127 (the mapper warns): 0.011 on 1 of 23 rays",
        (2, 604): "GL, Python variant: int8 scalars reaching -128, as (1, 912): 0.089 on 11 of "
                  "77 rays",
    })
# The same, seen along an axis (--axis): none now.
AXIS_KNOWN_MISSES = {}
# Scenes that missed epsilon once and are kept, fixed, as cases (--once-missed): s straying
# past colour knots unseen, rays entering an alpha = 1 band in one thick step, kinks of s
# near a step's start where tau changes fast, s nearly still at a knot far into a piece (the
# segment means' difference losing its digits), and a sampled curve whose long step's estimate
# saw a sixth of its error, which keeps epsilon since no doubling follows a refusal (the steps
# changed, not the estimate: (30, 41)), s bent at a cell face between two samples on a steep
# piece ((44, 597), (49, 97)); on the GL path, pixels that got no fragment (a ray
# grazing the box's outline or clipping its corner, cameras inside slabs two points thick whose
# rays leave the box before VTK's cap, an inside camera's corner pixel) and int8's -128 texel.
ONCE_MISSED = ((1, 212), (1, 344), (1, 943), (2, 167), (3, 62), (4, 525), (4, 638), (5, 473),
               (5, 557), (5, 945), (6, 356), (6, 485), (6, 952), (7, 691), (7, 844), (7, 872),
               (7, 904), (8, 182), (8, 295), (9, 216), (10, 376), (12, 965),
               (1, 426), (2, 256), (2, 718), (2, 862), (2, 971), (3, 123), (1, 912), (2, 604),
               (1, 111), (4, 510), (29, 494), (32, 133), (30, 41), (44, 597), (49, 97))
# Seen along an axis (--axis --once-missed): the straddle's charge's first cases, and a spike
# where s bent at a cell face between two samples on a steep piece, which the estimates do not
# see, now charged.
AXIS_ONCE_MISSED = ((1, 111), (4, 510), (8, 444), (1, 756))


def random_field(rng, dims):
    """A smooth field of a few random bumps over the grid, in [0, 1]."""
    axes = np.meshgrid(*[np.linspace(0.0, 1.0, n) for n in dims[::-1]], indexing="ij")
    field = np.zeros(dims[::-1])
    for _ in range(rng.integers(1, 5)):
        centre, width = rng.random(3), 0.15 + 0.6 * rng.random()
        field += rng.choice((-1.0, 1.0)) * np.exp(
            -sum((axes[2 - k] - centre[k]) ** 2 for k in range(3)) / width ** 2)
    low, high = field.min(), field.max()
    return (field - low) / (high - low) if high > low else np.full(field.shape, 0.5)


def make_image(rng):
    dims = [int(n) for n in rng.integers(2, 21, 3)]
    dtype = TYPES[rng.integers(len(TYPES))]
    if np.issubdtype(dtype, np.integer):
        info = np.iinfo(dtype)
        low, high = max(info.min, -30000), min(info.max, 30000)
        values = np.round(low + (high - low) * random_field(rng, dims)).astype(dtype)
    else:
        values = (1000.0 * (random_field(rng, dims) - 0.3)).astype(dtype)
    image = vtkImageData()
    image.SetDimensions(*dims)
    scale = 10.0 ** rng.uniform(-2.0, 2.0)
    image.SetSpacing(*(scale * 10.0 ** rng.uniform(-0.5, 0.5, 3)))
    image.SetOrigin(*(scale * rng.uniform(-10.0, 10.0, 3)))
    # numpy's int8 would be VTK_CHAR, which VTK's GPU ray caster refuses (its sign is the
    # platform's): signed char is the 8-bit signed type VTK renders.
    array = numpy_to_vtk(values.ravel(), deep=True,
                         array_type=VTK_SIGNED_CHAR if dtype == np.int8 else None)
    array.SetName("scalars")
    image.GetPointData().SetScalars(array)
    return image, np.dtype(dtype).name


def make_property(rng, low, high, voxel):
    """Transfer functions of one kind over [low, high], and their description."""
    kind = TRANSFER_KINDS[rng.integers(len(TRANSFER_KINDS))]
    opacity, color = vtkPiecewiseFunction(), vtkColorTransferFunction()
    span = high - low if high > low else 1.0
    at = lambda x: low + span * x  # noqa: E731
    if kind == "ramp":
        opacity.AddPoint(at(rng.uniform(0.0, 0.4)), 0.0)
        opacity.AddPoint(at(rng.uniform(0.6, 1.0)), rng.uniform(0.05, 1.0))
    elif kind == "spike":
        centre, half = rng.uniform(0.2, 0.8), rng.uniform(0.005, 0.03)
        opacity.AddPoint(at(centre - half), 0.0)
        opacity.AddPoint(at(centre), rng.uniform(0.3, 1.0))
        opacity.AddPoint(at(centre + half), 0.0)
    elif kind == "opaque band":
        start, width = rng.uniform(0.2, 0.7), rng.uniform(0.02, 0.2)
        opacity.AddPoint(at(start), 0.0)
        opacity.AddSegment(at(start + 0.01), 1.0, at(start + width), 1.0)
        opacity.AddPoint(at(start + width + 0.01), 0.0)
    elif kind == "sampled curve":
        xs = np.linspace(0.0, 1.0, int(rng.integers(32, 257)))
        phase = rng.uniform(0.0, 6.3)
        for x in xs:
            opacity.AddPoint(at(x), 0.4 * (0.5 + 0.5 * np.sin(phase + 4.0 * x)) * x)
    else:
        opacity.AddPoint(at(0.88), 0.0)
        opacity.AddPoint(at(1.0), rng.uniform(0.2, 1.0))
    for x in np.sort(rng.random(rng.integers(2, 7))):
        color.AddRGBPoint(at(x), *rng.random(3))
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    prop.SetScalarOpacityUnitDistance(voxel * 10.0 ** rng.uniform(-1.0, 1.0))
    nearest = rng.random() < 0.25
    if nearest:
        prop.SetInterpolationTypeToNearest()
    else:
        prop.SetInterpolationTypeToLinear()
    return prop, kind + (", nearest" if nearest else ", linear")


def make_camera(rng, image):
    bounds = image.GetBounds()
    centre = np.array([(bounds[2 * k] + bounds[2 * k + 1]) / 2 for k in range(3)])
    radius = 0.5 * np.linalg.norm([bounds[2 * k + 1] - bounds[2 * k] for k in range(3)])
    direction = rng.normal(size=3)
    direction /= np.linalg.norm(direction)
    camera = vtkCamera()
    inside = rng.random() < 0.2
    if inside:
        # A perspective camera at a point within the volume, looking across it.
        extent = np.array([bounds[2 * k + 1] - bounds[2 * k] for k in range(3)])
        position = centre + (rng.random(3) - 0.5) * 0.6 * extent
        camera.SetPosition(*position)
        camera.SetFocalPoint(*(position + radius * direction))
        camera.SetViewAngle(rng.uniform(40.0, 90.0))
    else:
        camera.SetFocalPoint(*centre)
        camera.SetPosition(*(centre + 3.0 * radius * direction))
        if rng.random() < 0.5:
            camera.ParallelProjectionOn()
            camera.SetParallelScale(radius * rng.uniform(0.6, 1.2))
        else:
            camera.SetViewAngle(rng.uniform(20.0, 45.0))
    up = np.cross(direction, rng.normal(size=3))
    camera.SetViewUp(*(up / np.linalg.norm(up)))
    camera.SetClippingRange(1e-3 * radius, 10.0 * radius)
    return camera, "inside" if inside else ("parallel" if camera.GetParallelProjection()
                                            else "perspective")


def axis_camera(image, index):
    """A parallel camera down axis index mod 3 of the image, from its far side where index is
    even."""
    bounds = image.GetBounds()
    centre = np.array([(bounds[2 * k] + bounds[2 * k + 1]) / 2 for k in range(3)])
    radius = 0.5 * np.linalg.norm([bounds[2 * k + 1] - bounds[2 * k] for k in range(3)])
    axis = index % 3
    direction = np.zeros(3)
    direction[axis] = 1.0 if index % 2 else -1.0
    up = np.zeros(3)
    up[(axis + 1) % 3] = 1.0
    camera = vtkCamera()
    camera.SetFocalPoint(*centre)
    camera.SetPosition(*(centre + 3.0 * radius * direction))
    camera.ParallelProjectionOn()
    camera.SetParallelScale(0.6 * radius)
    camera.SetViewUp(*up)
    camera.SetClippingRange(1e-3 * radius, 10.0 * radius)
    return camera, "parallel, along axis %d" % axis


def judge(rgba, reference, covered, tolerance):
    """(rays off the premultiplied invariant, share of covered rays within tolerance, max error)."""
    finite = np.isfinite(rgba).all(axis=1)
    rgb, alpha = rgba[:, :3], rgba[:, 3]
    premultiplied = finite & (rgb >= -PREMULTIPLIED_SLACK).all(axis=1) & \
        (rgb <= alpha[:, None] + PREMULTIPLIED_SLACK).all(axis=1) & \
        (alpha <= 1.0 + PREMULTIPLIED_SLACK)
    error = np.where(finite, np.abs(rgba - reference).max(axis=1), np.inf)
    kept = (error[covered] <= tolerance).mean() if covered.any() else 1.0
    return int((~premultiplied).sum()), float(kept), float(error[covered].max(initial=0.0))


class GLPath:
    """One render window for every scene; a new volume and mapper per scene."""

    def __init__(self, pixels):
        self.renderer = vtkRenderer()
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(pixels, pixels)
        self.window.AddRenderer(self.renderer)

    def render(self, image, prop, camera, method, tolerance):
        mapper = vtkAdaptiveVolumeMapper()
        mapper.SetInputData(image)
        mapper.SetIntegrationMethod(method)
        mapper.SetTolerance(tolerance)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        self.renderer.RemoveAllViewProps()
        self.renderer.AddVolume(volume)
        self.renderer.SetActiveCamera(camera)
        adaptivevolume.attach(volume)
        rgba, _, truncated = adaptivevolume.capture_float(self.renderer, mapper)
        return rgba, truncated, mapper.GetFallbackReason()


def run_scene(index, seed, pixels, gl, axis):
    """Failures of scene index of seed, as lines of text (none when it passes); seen along an
    axis where axis is true."""
    rng = np.random.default_rng([seed, index])
    image, type_name = make_image(rng)
    low, high = image.GetPointData().GetScalars().GetRange()
    prop, transfer = make_property(rng, low, high, min(image.GetSpacing()))
    # Drawn either way, so that the scene's other draws stay its own.
    camera, view = make_camera(rng, image)
    if axis:
        camera, view = axis_camera(image, index)
    method = int(rng.choice((vtkAdaptiveVolumeMapper.COUPLED, vtkAdaptiveVolumeMapper.DECOUPLED)))
    cpu_tolerance = float(rng.choice(CPU_TOLERANCES))
    gl_tolerance = float(rng.choice(GL_TOLERANCES))
    what = "scene %d (seed %d): %s %s, %s, %s camera, %s" % (
        index, seed, "x".join(map(str, image.GetDimensions())), type_name, transfer, view,
        "coupled" if method == vtkAdaptiveVolumeMapper.COUPLED else "decoupled")
    integrator = adaptivevolume.ImageIntegrator(image, prop)
    reference, _, _ = integrator.render(camera, pixels, pixels,
                                        IntegrationMethod=adaptivevolume.REFERENCE)
    covered = reference[:, 3] > 0.0
    failures = []
    rgba, _, truncated = integrator.render(camera, pixels, pixels, IntegrationMethod=method,
                                           Tolerance=cpu_tolerance)
    broken, kept, worst = judge(rgba, reference, covered, cpu_tolerance)
    if broken or kept < MIN_KEPT or truncated:
        failures.append("%s; CPU eps %g: %d rays off 0 <= rgb <= a <= 1, %.2f%% kept, max "
                        "error %.4f, %d truncated" % (what, cpu_tolerance, broken, 100 * kept,
                                                      worst, truncated))
    if gl is not None:
        rgba, truncated, fallback = gl.render(image, prop, camera, method, gl_tolerance)
        broken, kept, worst = judge(rgba, reference, covered, gl_tolerance + FLOAT_FLOOR)
        if broken or kept < MIN_KEPT or truncated or fallback:
            failures.append("%s; GL eps %g: %d rays off 0 <= rgb <= a <= 1, %.2f%% kept, max "
                            "error %.4f, %d truncated%s" % (
                                what, gl_tolerance, broken, 100 * kept, worst, truncated,
                                ", fell back: " + fallback if fallback else ""))
    return failures, int(covered.sum())


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenes", type=int, default=12, help="scenes 0 .. N - 1")
    parser.add_argument("--scene", type=int, help="this scene only (to look at one again)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--pixels", type=int, default=24)
    parser.add_argument("--cases", help="these scenes only, as seed:index pairs separated by "
                        "commas")
    parser.add_argument("--once-missed", action="store_true",
                        help="the scenes that once missed epsilon (ONCE_MISSED, with --axis "
                        "AXIS_ONCE_MISSED)")
    parser.add_argument("--no-gl", action="store_true", help="the CPU path only")
    parser.add_argument("--axis", action="store_true",
                        help="each scene seen along an axis (AXIS_KNOWN_MISSES apply)")
    args = parser.parse_args()
    known_misses = AXIS_KNOWN_MISSES if args.axis else KNOWN_MISSES
    gl = None if args.no_gl else GLPath(args.pixels)
    start = time.time()
    failed, known, rays = 0, 0, 0
    if args.once_missed:
        scenes = list(AXIS_ONCE_MISSED if args.axis else ONCE_MISSED)
    elif args.cases:
        scenes = [tuple(int(n) for n in case.split(":")) for case in args.cases.split(",")]
    else:
        indices = [args.scene] if args.scene is not None else range(args.scenes)
        scenes = [(args.seed, index) for index in indices]
    for seed, index in scenes:
        failures, covered = run_scene(index, seed, args.pixels, gl, args.axis)
        rays += covered
        miss = known_misses.get((seed, index))
        if miss is not None:
            known += 1
            print("KNOWN  scene %d (seed %d): %s; %s" % (
                index, seed, miss, "missed again" if failures else
                "not run (CPU path only)" if gl is None and miss.startswith("GL") else
                "now passes: take it off %s" % (
                    "AXIS_KNOWN_MISSES" if args.axis else "KNOWN_MISSES")))
            continue
        failed += 1 if failures else 0
        for line in failures:
            print("FAILED " + line)
        sys.stdout.flush()
    print("%d of %d random scenes (%s%s, %d covered rays, %s) passed in %.0f s, %d known "
          "misses apart" % (len(scenes) - failed - known, len(scenes),
                            "listed" if args.cases or args.once_missed else
                            "seed %d" % args.seed, ", along axes" if args.axis else "", rays,
                            "CPU path only" if gl is None else "CPU and GL paths",
                            time.time() - start, known))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
