# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The benchmark's quick mode, end to end: it writes every output, and the outputs agree with
each other and with what the methods are known to do. Timings are not checked.
Argument: a temporary directory."""
import csv
import json
import os
import sys
import unittest

from vtkmodules.vtkIOImage import vtkPNGReader

import avr_benchmark
import avr_benchmark_report as report

OUT = os.path.join(sys.argv[1], "benchmark-quick")
OURS = {"CPU": avr_benchmark.CPU_PATH, "GL": avr_benchmark.GL_PATH}
# The default adaptive method's row at epsilon = 0.005.
BUDGET = avr_benchmark.Config("Coupled", tolerance=0.005, control="budget", tuning="default").label


class TestBenchmarkQuick(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        assert avr_benchmark.main(["--quick", "--out", OUT]) == 0
        with open(os.path.join(OUT, "results.csv")) as f:
            cls.rows = list(csv.DictReader(f))
        with open(os.path.join(OUT, "convergence.csv")) as f:
            cls.convergence = list(csv.DictReader(f))
        cls.scenes = [s.name for s in avr_benchmark.default_scenes(True)]

    def find(self, scene, path, renderer, label):
        found = [r for r in self.rows if (r["scene"], r["path"], r["renderer"], r["label"])
                 == (scene, path, renderer, label)]
        self.assertEqual(len(found), 1, (scene, path, renderer, label))
        return found[0]

    def test_outputs_exist(self):
        names = ["results.csv", "results.json", "report.md", "convergence.csv", "cost.csv",
                 "sharpness.csv", "pareto.png", "convergence.png", "sharpness.png"] + [
                     "heatmaps-%s.png" % s for s in self.scenes]
        for name in names:
            path = os.path.join(OUT, name)
            self.assertTrue(os.path.getsize(path) > 0, path)
            if name.endswith(".png"):
                reader = vtkPNGReader()
                reader.SetFileName(path)
                reader.Update()
                width, height, _ = reader.GetOutput().GetDimensions()
                self.assertGreater(min(width, height), 100, name)

    def test_every_run_is_there_once(self):
        # The reference; 3 steps and 4 adaptive (2 methods, budget and paper), two paths; peers.
        bench_runs = 1 + 2 * (3 + 4) + 2 * 3
        self.assertEqual(len(self.rows), len(self.scenes) * bench_runs)
        with open(os.path.join(OUT, "results.json")) as f:
            saved = json.load(f)
        self.assertEqual(len(saved["runs"]), len(self.rows))
        self.assertTrue(saved["machine"]["quick"])
        self.assertNotEqual(saved["machine"]["renderer"], "unknown")

    def test_numbers_are_consistent(self):
        for r in self.rows:
            for key, value in r.items():
                if key.startswith("pct_above_"):
                    self.assertTrue(0.0 <= float(value) <= 100.0, (key, value))
            if r["method"] == "Reference":
                self.assertEqual(float(r["max_error_A"]), 0.0)
            if r["renderer"] in report.PEERS:
                self.assertEqual(r["evaluations_per_ray"], "")
            else:
                self.assertGreater(float(r["evaluations_per_ray"]), 0.0)
                self.assertEqual(int(r["truncated_rays"]), 0)
        for scene in self.scenes:
            for path in report.PATHS:
                base = self.find(scene, path, OURS[path], "Riemann h=0.1")
                self.assertAlmostEqual(float(base["ratio_to_riemann_0.1"]), 1.0)
            # Both paths integrate the same samples: equal Riemann cost, adaptive cost close.
            for label in ("Riemann h=0.5", BUDGET):
                cpu = float(self.find(scene, "CPU", OURS["CPU"], label)
                            ["evaluations_per_ray"])
                gl = float(self.find(scene, "GL", OURS["GL"], label)
                           ["evaluations_per_ray"])
                self.assertLess(abs(cpu - gl), 0.1 * cpu, (scene, label))
        with open(os.path.join(OUT, "report.md")) as f:
            text = f.read()
        for scene in self.scenes:
            self.assertIn("## %s:" % scene, text)
        rows = [line for line in text.splitlines() if line.startswith("| %s |" % BUDGET)]
        self.assertEqual(len(rows), 2 * len(self.scenes))  # a CPU and a GL table per scene

    def test_what_the_methods_do(self):
        # The spike: the budget control keeps epsilon on the CPU, the paper's does not.
        spike = self.scenes[1]
        budget = self.find(spike, "CPU", OURS["CPU"], BUDGET)
        paper = self.find(spike, "CPU", OURS["CPU"], "Coupled eps=0.005 paper (0.5, 0.1, 2)")
        worst = lambda r: max(float(r["pct_above_0.005_%s" % c]) for c in "RGBA")
        self.assertEqual(worst(budget), 0.0)
        self.assertGreater(worst(paper), 10.0)
        # Convergence orders on smooth data: midpoint 2, stock placement 1.
        series = report.series_of([dict(r, evaluations=float(r["evaluations"]),
                                        max_error=float(r["max_error"]))
                                   for r in self.convergence])
        smooth = [k for k in series if "smooth" in k[0]]
        slopes = {name: report.slope(series[(data, name)]) for data, name in smooth}
        print("slopes on smooth data:", slopes)
        self.assertTrue(-2.4 < slopes["Riemann midpoint"] < -1.7, slopes)
        self.assertTrue(-1.2 < slopes["Riemann stock"] < -0.8, slopes)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
