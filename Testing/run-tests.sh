#!/usr/bin/env bash
# The README's test command: set up and build if needed, then run the whole suite with CTest
# (rendering tests get an X server of their own: Xvfb, Mesa llvmpipe, stopped at the end), then
# the Python package's tests on VTK from PyPI through OSMesa (Testing/Python/run-pypi-tests.sh).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../Module/setup.sh"
source "$avr_root/Module/xvfb.sh"
(cd "$avr_build" && ctest --output-on-failure -j2 "$@")
bash "$avr_root/Testing/Python/run-pypi-tests.sh"
