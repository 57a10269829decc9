#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The README's main job: set up and build if needed, then render the embedded default dataset
# (Marschner-Lobb 64^3) with the GPU mapper beside the CPU reference (on an X server of its
# own: Xvfb, Mesa llvmpipe); images and montage go to demo-output/.
set -euo pipefail
avr_targets=AdaptiveVolumeDemo # only what it runs, not the test suite
source "$(dirname "${BASH_SOURCE[0]}")/../Module/setup.sh"
source "$avr_root/Module/xvfb.sh"
"$avr_build/bin/AdaptiveVolumeDemo" --out "${1:-$avr_root/demo-output}"
