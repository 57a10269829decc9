#!/usr/bin/env bash
# The README's test command: set up and build if needed, then run the whole suite with CTest.
# Rendering tests get an X server of their own (Xvfb, Mesa llvmpipe), stopped at the end.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../Module/setup.sh"

display=""
for n in $(seq 90 140); do
  if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then display=":$n"; break; fi
done
[ -n "$display" ] || { echo "no free X display number for Xvfb" >&2; exit 1; }
Xvfb "$display" -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
trap 'kill "$xvfb_pid" 2>/dev/null; wait "$xvfb_pid" 2>/dev/null || true' EXIT
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X${display#:}" ] && break; sleep 0.1; done
export DISPLAY="$display"

cd "$avr_build"
ctest --output-on-failure -j2 "$@"
