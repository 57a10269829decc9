# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Frame times against the transfer functions' node count, as colour maps bring them: on
Marschner-Lobb 64^3, a smooth opacity curve sampled at N nodes and a colour map of 256 (the
many-nodes case of TestAdaptiveVolumeMapperHardCases), median frame times and evaluations per
covered ray of Riemann h = 0.1 and the default budget control, on the GL and CPU paths.

    bash Module/run-python.sh Testing/Benchmarks/avr_nodes.py [--nodes 8,64,256,1024]
"""
import argparse
import math

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer,
                                         vtkVolume)
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

import avr_benchmark as bench
from adaptivevolume import vtkAdaptiveVolumeMapper

POINTS = 64
PIXELS = 64
COLOUR_NODES = 256
CONFIGS = (bench.Config("Riemann", step=0.1),
           bench.Config("Coupled", tolerance=0.005, control="budget", tuning="default"))


def sampled_property(data, nodes):
    """The smooth preset with its functions replaced by sampled curves."""
    low, high = data.GetPointData().GetScalars().GetRange()
    prop = bench.volume_property("MarschnerLobbSmooth", data)
    opacity = vtkPiecewiseFunction()
    for i in range(nodes):
        x = i / (nodes - 1)
        opacity.AddPoint(low + x * (high - low), 0.1 * x * (1.0 + math.sin(40.0 * x)))
    colour = vtkColorTransferFunction()
    for i in range(COLOUR_NODES):
        x = i / (COLOUR_NODES - 1)
        colour.AddRGBPoint(low + x * (high - low), x, abs(math.sin(7.0 * x)), 1.0 - x)
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colour)
    return prop


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--nodes", default="8,64,256,1024", help="opacity node counts")
    args = parser.parse_args()
    data = bench.marschner_lobb(POINTS)
    window = vtkRenderWindow()
    window.SetMultiSamples(0)
    window.SetSize(PIXELS, PIXELS)
    scene = bench.Scene("nodes", "", None, "", (30.0, 20.0, True), PIXELS)
    print("| opacity nodes | method | GL s | CPU s | evaluations per ray |")
    print("|---|---|---|---|---|")
    for nodes in [int(n) for n in args.nodes.split(",")]:
        prop = sampled_property(data, nodes)
        renderer = vtkRenderer()
        window.AddRenderer(renderer)
        probe = vtkVolume()  # sets the view from the bounds, then leaves
        probe.SetMapper(vtkOpenGLGPUVolumeRayCastMapper())
        probe.GetMapper().SetInputData(data)
        renderer.AddVolume(probe)
        bench.set_view(renderer, scene)
        renderer.RemoveVolume(probe)
        camera = renderer.GetActiveCamera()
        cpu = bench.ImageIntegrator(data, prop)
        mapper = vtkAdaptiveVolumeMapper()
        mapper.SetInputData(data)
        volume = bench.add_volume(renderer, mapper, prop)
        for config in CONFIGS:
            settings = bench.settings_of(config)
            bench.configure(mapper, settings)
            seconds, _ = bench.timed(window.Render)
            if mapper.GetFallbackReason():
                raise SystemExit("%d nodes: %s" % (nodes, mapper.GetFallbackReason()))
            (_, evaluations, _), cpu_seconds, _ = bench.timed_cpu(
                cpu, camera, PIXELS, PIXELS, settings)
            covered = evaluations > 0
            print("| %d | %s | %.4f | %.4f | %.1f |" % (nodes, config.label, seconds, cpu_seconds,
                                                       evaluations[covered].mean()), flush=True)
        renderer.RemoveVolume(volume)
        window.RemoveRenderer(renderer)


if __name__ == "__main__":
    main()
