#!/usr/bin/env bash
# The README's main job: set up and build if needed, then render the embedded default dataset
# (Marschner-Lobb 64^3) with the CPU integrator; images and montage go to demo-output/.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../Module/setup.sh"
"$avr_build/bin/AdaptiveVolumeDemo" --out "${1:-$avr_root/demo-output}"
