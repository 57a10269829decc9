#!/usr/bin/env bash
# The benchmark: set up and build if needed, then measure speed against error on both paths and
# the peers (on an X server of its own: Xvfb, Mesa llvmpipe). Arguments go to avr_benchmark.py:
#   bash Testing/Benchmarks/run-benchmark.sh [--quick] [--out DIR] [--readme README.md]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../../Module/setup.sh"
source "$avr_root/Module/xvfb.sh"
PYTHONPATH="$avr_build/lib/python3/dist-packages" \
  /usr/bin/python3 "$avr_root/Testing/Benchmarks/avr_benchmark.py" "$@"
