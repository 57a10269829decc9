#!/usr/bin/env bash
# The long random-scene run: set up and build if needed, then a thousand random scenes through
# the CPU and GL paths against the reference (on an X server of its own). Arguments go to
# TestRandomScenes.py, after its defaults here:
#   bash Testing/run-random-scenes.sh [--scenes N] [--seed S] [--pixels P] [--no-gl]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../Module/setup.sh"
source "$avr_root/Module/xvfb.sh"
PYTHONPATH="$avr_build/lib/python3/dist-packages" \
  /usr/bin/python3 "$avr_root/Testing/Python/TestRandomScenes.py" --scenes 1000 "$@"
