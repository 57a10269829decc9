#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Installs what the build needs (Debian packages; nothing when all are there), then configures
# (once) and builds (incrementally) into $AVR_BUILD_DIR (default: build/ in the checkout): the
# targets named in avr_targets if the sourcing script sets it, else everything.
# Sourced by Examples/run-demo.sh and Testing/run-tests.sh.
set -euo pipefail

avr_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
avr_build=${AVR_BUILD_DIR:-$avr_root/build}

# Debian 12: VTK 9.1 SDK and Python bindings, GLM, the build tools, and for the tests Xvfb with
# Mesa's software OpenGL, a real MRI head (mricron-data's ch2.nii.gz) and clang-format (14).
avr_packages=(cmake ninja-build g++ libvtk9-dev python3-vtk9 libglm-dev python3-numpy python3-matplotlib
  xvfb xauth libgl1-mesa-dri mricron-data libosmesa6 python3-venv clang-format)
avr_sudo=""
[ "$(id -u)" = 0 ] || avr_sudo=sudo
# Installs the Debian packages named that are not installed yet, passing apt-get the options
# that come first (ParaView/setup.sh calls it too).
avr_install() {
  local options=() missing=() p
  while [[ ${1-} == -* ]]; do
    options+=("$1")
    shift
  done
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "-- installing: ${missing[*]}"
    $avr_sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $avr_sudo apt-get install -y -qq "${options[@]}" "${missing[@]}" >/dev/null
  fi
}
avr_install "${avr_packages[@]}"

if [ ! -f "$avr_build/CMakeCache.txt" ]; then
  # Debian's VTK is wrapped for /usr/bin/python3, whatever python3 comes first on PATH.
  cmake -S "$avr_root" -B "$avr_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
fi
cmake --build "$avr_build" -- -j2 ${avr_targets:-}
# What the configure step found on the machine, for the scripts that run outside CTest (which
# passes it to its tests itself): the MRI heads' folder, empty where there is none.
AdaptiveVolume_MRI_DIR=$(sed -n 's/^AdaptiveVolume_MRI_DIR:PATH=//p' "$avr_build/CMakeCache.txt")
export AdaptiveVolume_MRI_DIR=${AdaptiveVolume_MRI_DIR%%*-NOTFOUND}
