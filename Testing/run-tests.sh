#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The README's test command: set up and build if needed, check the C++ style (.clang-format),
# then run the whole suite with CTest
# (rendering tests get an X server of their own: Xvfb, Mesa llvmpipe, stopped at the end), the
# core's unit tests under the sanitizers (Core/Testing/Sanitizers), the Python package's tests on
# VTK from PyPI through OSMesa (Python/Testing/run-pypi-tests.sh), then the ParaView plugin's
# (ParaView/Testing/run-paraview-tests.sh: pvbatch on 1 and 2 ranks, pvserver and pvpython).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../Module/setup.sh"
source "$avr_root/Module/xvfb.sh"
# The C++ style (.clang-format, VTK's), on every C++ file of the checkout.
(cd "$avr_root" && git ls-files '*.cxx' '*.h' | xargs clang-format --dry-run --Werror)
(cd "$avr_build" && ctest --output-on-failure -j2 "$@")
# The core's unit tests again under AddressSanitizer and UndefinedBehaviorSanitizer.
avr_sanitized="$avr_build/sanitizers"
[ -f "$avr_sanitized/CMakeCache.txt" ] ||
  cmake -S "$avr_root/Core/Testing/Sanitizers" -B "$avr_sanitized" -G Ninja >/dev/null
cmake --build "$avr_sanitized" -- -j2
(cd "$avr_sanitized" && ctest --output-on-failure)
bash "$avr_root/Python/Testing/run-pypi-tests.sh"
bash "$avr_root/ParaView/Testing/run-paraview-tests.sh"
