#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The long random-scene run: set up and build if needed, then a thousand random scenes through
# the CPU and GL paths against the reference (on an X server of its own). Arguments go to
# TestRandomScenes.py, after its count here:
#   bash Testing/run-random-scenes.sh [--scenes N] [--seed S] [--pixels P] [--no-gl] [--axis]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/Module/run-python.sh" "$root/Rendering/Testing/Python/TestRandomScenes.py" --scenes 1000 "$@"
