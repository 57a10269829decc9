# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin in pvbatch (one rank): the representation offered for image data only, drawn by
the project's mapper, its defaults the mapper's own, a uniform changed without a shader
rebuild, and the inputs the integrator does not model drawn by the stock ray caster with the
reason, and a partitioned dataset drawn by nothing. Run as:

    pvbatch avr_pvchecks.py PLUGIN DIR   (DIR as avr_pvreference.py prepare makes)"""
import builtins
import os
import sys

from vtkmodules.vtkIOImage import vtkPNGReader
from paraview.simple import (LoadPlugin, ProgrammableSource, Render, Show, Sphere,
                             XMLImageDataReader)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import avr_pvrender  # noqa: E402
import avr_pvscene as scene  # noqa: E402

# The settings the panel shows, each with the information property that reads the mapper back.
SETTINGS = ("IntegrationMethod", "ErrorControl", "Tolerance", "InitialStep", "MinStep",
            "MaxStep", "RiemannStep", "RiemannPlacement", "MaxStepsPerRay")
FAILURES = []
PARTITIONED = """from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
wavelet = vtkRTAnalyticSource()
wavelet.Update()
self.GetOutput().SetPartition(0, wavelet.GetOutput())
"""


def check(ok, what):
    print("%s %s" % ("  ok  " if ok else "FAILED", what))
    if not ok:
        FAILURES.append(what)


def info(display, name):
    display.SMProxy.UpdatePropertyInformation()
    return display.SMProxy.GetProperty(name).GetElement(0)


def main(plugin, directory):
    LoadPlugin(plugin, remote=False, ns=globals())
    view = avr_pvrender.setup_view()
    sphere = Show(Sphere(), view)
    check("Adaptive Volume" not in sphere.Representation.Available,
          "'Adaptive Volume' is not offered for polygonal data")
    reader = XMLImageDataReader(FileName=[os.path.join(directory, "volume.vti")])
    display = avr_pvrender.show_adaptive(reader, view)
    check("Adaptive Volume" in display.Representation.Available,
          "'Adaptive Volume' is offered for image data")
    sphere.Visibility = 0
    Render(view)
    client = display.GetClientSideObject().GetActiveRepresentation()
    check(client.GetClassName() == "vtkAdaptiveVolumeRepresentation",
          "the client-side representation is %s" % client.GetClassName())
    check(info(display, "MapperClassName") == "vtkAdaptiveVolumeMapper",
          "its mapper is %s" % info(display, "MapperClassName"))
    check(info(display, "FallbackReason") == "", "it integrates (no fallback)")
    fresh = avr_pvrender.show_adaptive(XMLImageDataReader(FileName=[
        os.path.join(directory, "volume.vti")]), view)
    for name in SETTINGS:
        default = fresh.GetPropertyValue(name) if name not in (
            "IntegrationMethod", "ErrorControl", "RiemannPlacement") else \
            fresh.SMProxy.GetProperty(name).GetElement(0)
        check(default == info(fresh, name + "Info"),
              "%s: the panel's default %r is the mapper's %r" % (
                  name, default, info(fresh, name + "Info")))
    fresh.Visibility = 0

    Render(view)
    handle = info(display, "ShaderProgramHandle")
    display.Tolerance = 0.05
    Render(view)
    check(handle != 0 and info(display, "ShaderProgramHandle") == handle,
          "a new tolerance re-renders with the same shader program (%d)" % handle)
    check(abs(info(display, "ToleranceInfo") - 0.05) < 1e-12, "the tolerance reached the mapper")
    display.StepTuning = "Paper, GPU"
    Render(view)
    steps = [info(display, name + "Info") for name in ("InitialStep", "MinStep", "MaxStep")]
    check(steps == [0.5, 0.4, 4.0], "the paper's GPU tuning gives the mapper its steps %s" % steps)
    display.StepTuning = "Custom"
    Render(view)
    steps = [info(display, name + "Info") for name in ("InitialStep", "MinStep", "MaxStep")]
    check(steps == [display.GetPropertyValue(name) for name in (
        "InitialStep", "MinStep", "MaxStep")], "Custom gives it the panel's steps again %s" % steps)
    display.IntegrationMethod = "Decoupled"
    Render(view)
    check(info(display, "ShaderProgramHandle") != handle,
          "a new method compiles another program")
    display.Visibility = 0

    for name, association, reason in (
            ("cells.vti", "CELLS", "input that is not one component of point scalars"),
            ("vectors.vti", "POINTS", "input that is not one component of point scalars")):
        bad = avr_pvrender.show_adaptive(
            XMLImageDataReader(FileName=[os.path.join(directory, name)]), view)
        bad.ColorArrayName = [association, scene.ARRAY]
        Render(view)
        check(info(bad, "FallbackReason") == reason,
              "%s falls back to the stock ray caster: %r" % (name, info(bad, "FallbackReason")))
        bad.Visibility = 0

    # A partitioned dataset: ParaView's own warning (its image volume representation draws
    # those with its multi-block mapper only), an empty image, no crash.
    source = ProgrammableSource(OutputDataSetType="vtkPartitionedDataSet", Script=PARTITIONED)
    partitioned = Show(source, view)
    partitioned.SetRepresentationType("Adaptive Volume")
    partitioned.ColorArrayName = ["POINTS", "RTData"]
    path = os.path.join(directory, "partitioned.png")
    avr_pvrender.save(view, path)
    png = vtkPNGReader()
    png.SetFileName(path)
    png.Update()
    # builtins': LoadPlugin(ns=globals()) puts ParaView's array functions, max among them, here.
    brightest = builtins.max(png.GetOutput().GetPointData().GetScalars().GetRange(c)[1]
                             for c in range(3))
    check(brightest == 0, "a partitioned dataset draws nothing (brightest %g)" % brightest)


if __name__ == "__main__":
    main(*sys.argv[1:3])
    print("%d failed" % len(FAILURES))
    # An exception, not sys.exit: pvbatch returns 1 after sys.exit(0), and with a plugin
    # loaded crashes in its teardown.
    if FAILURES:
        raise RuntimeError("%d checks failed" % len(FAILURES))
