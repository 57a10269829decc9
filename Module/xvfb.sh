#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Sourced by the scripts that render: starts an X server of their own (Xvfb, Mesa's llvmpipe)
# on a free display, exports DISPLAY, and stops the server when the script exits. Debian's
# VTK 9.1 has no OSMesa or EGL window, so rendering needs one.
avr_display=""
for n in $(seq 90 140); do
  if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then avr_display=":$n"; break; fi
done
[ -n "$avr_display" ] || { echo "no free X display number for Xvfb" >&2; exit 1; }
# -noreset: by default the server resets when its last client leaves, and a connection made
# meanwhile fails (one in a few hundred; pvbatch under MPI opens and closes one at start-up).
Xvfb "$avr_display" -screen 0 1280x1024x24 -nolisten tcp -noreset >/dev/null 2>&1 &
avr_xvfb_pid=$!
# A script that sets its own EXIT trap calls this from it.
avr_stop_xvfb() { kill "$avr_xvfb_pid" 2>/dev/null; wait "$avr_xvfb_pid" 2>/dev/null || true; }
trap avr_stop_xvfb EXIT
# Ready when its socket accepts a connection (the socket file alone may precede that).
for _ in $(seq 100); do
  /usr/bin/python3 -c "import socket, sys; socket.socket(socket.AF_UNIX).connect(sys.argv[1])" \
    "/tmp/.X11-unix/X${avr_display#:}" 2>/dev/null && break
  sleep 0.1
done
export DISPLAY="$avr_display"
