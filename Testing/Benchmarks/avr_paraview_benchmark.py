# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The benchmark's ParaView rows, pvbatch's side (run-benchmark-paraview.sh runs it, on 1 rank
and on 2 through MPI): the test scene (ParaView/Testing/avr_pvscene.py) at PIXELS^2 drawn as
"Adaptive Volume" (coupled, budget control) at each tolerance, by the same representation's
midpoint Riemann sum at each step, and by ParaView's stock "Volume" (its own sample distance);
each timed over FRAMES renders after one untimed, and saved once. Writes DIR/PREFIX-*.png and
DIR/PREFIX.json (seconds per frame by configuration); avr_paraview_report.py measures the
errors and writes the table.

    pvbatch avr_paraview_benchmark.py PLUGIN DIR PREFIX PIXELS FRAMES
"""
import json
import os
import sys
import time

from paraview.simple import LoadPlugin, Render, XMLImageDataReader

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "ParaView",
                                "Testing"))
import avr_pvrender  # noqa: E402
import avr_pvscene as scene  # noqa: E402

# The Riemann steps tried, in voxels (the report takes the coarsest that keeps each tolerance).
RIEMANN_STEPS = (2.0, 1.0, 0.5, 0.25, 0.1, 0.05)


def main(plugin, directory, prefix, pixels, frames):
    LoadPlugin(plugin, remote=False, ns=globals())
    view = avr_pvrender.setup_view((pixels, pixels))
    reader = XMLImageDataReader(FileName=[os.path.join(directory, "volume.vti")])
    display = avr_pvrender.show_adaptive(reader, view)
    avr_pvrender.set_camera(view)
    configs = [("adaptive-%g" % eps, {"Tolerance": eps}) for eps in scene.TOLERANCES]
    configs += [("riemann-%g" % h, {"IntegrationMethod": "Riemann", "RiemannStep": h})
                for h in RIEMANN_STEPS]
    configs += [("stock", None)]
    seconds = {}
    for name, settings in configs:
        if settings is None:
            display.SetRepresentationType("Volume")
        else:
            display.IntegrationMethod = "Coupled"
            for key, value in settings.items():
                setattr(display, key, value)
        Render(view)
        start = time.perf_counter()
        for _ in range(frames):
            view.StillRender()
        seconds[name] = (time.perf_counter() - start) / frames
        avr_pvrender.save(view, os.path.join(directory, "%s-%s.png" % (prefix, name)))
        print("%s: %.3f s per frame" % (name, seconds[name]), flush=True)
    with open(os.path.join(directory, prefix + ".json"), "w") as f:
        json.dump(seconds, f)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]))
