# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The benchmark's ParaView rows, the measuring side (Debian's VTK; run-benchmark-paraview.sh
runs it): each screenshot avr_paraview_benchmark.py saved against the CPU reference of the
whole volume, and a Markdown table of frame times and errors, per rank count, with the
coarsest Riemann step that keeps each tolerance (>= 99.9% of covered pixels within
eps + 1/255) beside the adaptive representation at that tolerance.

    python3 avr_paraview_report.py DIR PREFIX...   (PREFIX: ranks-N; the table on stdout)
"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "ParaView",
                                "Testing"))
import avr_pvreference  # noqa: E402
import avr_pvscene as scene  # noqa: E402

KEEPS = 0.999  # the share of covered pixels within eps + 1/255 that keeps eps


def within(directory, prefix, name, eps):
    error, covered, _ = avr_pvreference.errors(directory, os.path.join(
        directory, "%s-%s.png" % (prefix, name)))
    return (error[covered] <= eps + scene.QUANTUM).mean()


def report(directory, prefixes):
    lines = []
    for prefix in prefixes:
        with open(os.path.join(directory, prefix + ".json")) as f:
            seconds = json.load(f)
        lines += ["", "**%s** (s per frame; share of covered pixels within eps + 1/255)" % prefix,
                  "", "| configuration | s/frame | " + " | ".join(
                      "eps = %g" % eps for eps in scene.TOLERANCES) + " |",
                  "|---|---|" + "---|" * len(scene.TOLERANCES)]
        shares = {name: [within(directory, prefix, name, eps) for eps in scene.TOLERANCES]
                  for name in seconds}
        for name, s in seconds.items():
            lines.append("| %s | %.3f | %s |" % (name, s, " | ".join(
                "%.2f%%" % (100 * share) for share in shares[name])))
        for k, eps in enumerate(scene.TOLERANCES):
            adaptive = "adaptive-%g" % eps
            keeping = [n for n in seconds if n.startswith("riemann-") and shares[n][k] >= KEEPS]
            if keeping:
                best = min(keeping, key=lambda n: seconds[n])
                lines.append("")
                lines.append("eps = %g: adaptive %.3f s, the coarsest Riemann step keeping it "
                             "(%s) %.3f s: adaptive/Riemann %.2f; stock %.3f s (%.2f%% within)" % (
                                 eps, seconds[adaptive], best.split("-", 1)[1], seconds[best],
                                 seconds[adaptive] / seconds[best], seconds["stock"],
                                 100 * shares["stock"][k]))
            else:
                lines.append("")
                lines.append("eps = %g: no Riemann step tried keeps it" % eps)
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.stdout.write(report(sys.argv[1], sys.argv[2:]))
