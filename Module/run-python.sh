#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Runs a Python script against the built package, on an X server of its own: sets up and builds
# if needed (setup.sh), then Debian's interpreter with the build's package on its path.
#   bash Module/run-python.sh SCRIPT [ARGS...]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
source "$avr_root/Module/xvfb.sh"
PYTHONPATH="$avr_build/lib/python3/dist-packages" /usr/bin/python3 "$@"
