#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The benchmark: set up and build if needed, then measure speed against error on both paths and
# the peers (on an X server of its own: Xvfb, Mesa llvmpipe). Arguments go to avr_benchmark.py:
#   bash Testing/Benchmarks/run-benchmark.sh [--quick] [--out DIR] [--readme README.md]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bash "$root/Module/run-python.sh" "$root/Testing/Benchmarks/avr_benchmark.py" "$@"
