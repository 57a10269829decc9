# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The scene of the ParaView tests, read by ParaView's Python (pvbatch, pvpython) and by
Debian's (the CPU reference): plain numbers only.

Marschner-Lobb 64^3 seen obliquely in parallel projection, mostly along z: ParaView splits image
data among ranks into z slabs, so most rays cross the brick boundary.
"""
SIZE = 64
PIXELS = (96, 96)
CENTER = (0.5 * (SIZE - 1),) * 3
POSITION = (CENTER[0] + 60.0, CENTER[1] + 25.0, CENTER[2] + 120.0)
VIEW_UP = (0.0, 1.0, 0.0)
PARALLEL_SCALE = 0.62 * SIZE
# The transfer functions (scalar, opacity) and (scalar, r, g, b), in RGB, and the unit distance.
OPACITY = ((0.0, 0.0), (0.35, 0.0), (0.55, 0.6), (0.7, 0.15), (1.0, 0.9))
COLOR = ((0.0, 0.1, 0.2, 0.9), (0.5, 0.9, 0.8, 0.2), (1.0, 0.9, 0.1, 0.1))
UNIT_DISTANCE = 4.0
TOLERANCES = (0.01, 0.005)
# 8-bit screenshots: a pixel may be off by one level besides the tolerance.
QUANTUM = 1.0 / 255.0
ARRAY = "MarschnerLobb"
# Where ParaView splits the z extent between two ranks (measured: point extents 0..31, 31..63).
SEAM = (SIZE - 1) // 2
