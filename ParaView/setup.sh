#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Sets up and builds the ParaView plugin next to the VTK module, on one machine (sourced after
# Module/setup.sh, which defines avr_root, avr_build and avr_install):
#
# - Debian's paraview, paraview-dev and MPI, which coexist with Debian's VTK 9.1 SDK;
# - python3-paraview, which conflicts with python3-vtk9 (and so with libvtk9-dev): it is not
#   installed but unpacked, once per machine, into a cache (AVR_PARAVIEW_CACHE, default
#   ~/.cache/adaptivevolume/paraview-VERSION). pvbatch, pvserver and the unpacked pvpython find
#   it through PYTHONPATH, and the build through a copy of ParaView's CMake package whose paths
#   to those files point there. Nothing under /usr changes but what apt installs.
# - the plugin, configured once and built incrementally into $avr_build/paraview.
#
# Sets avr_pv_pythonpath (the PYTHONPATH of pvbatch, pvserver and pvpython), avr_pv_pvpython
# (the command that runs the unpacked pvpython) and avr_pv_plugin (the plugin library).
set -euo pipefail

# Without paraview's recommendations: it recommends python3-paraview, whose install removes
# python3-vtk9 and libvtk9-dev (measured on a fresh Debian 12 machine: the test command then
# broke its own VTK, and Debian's Python crashed in the plugin's reference step).
avr_install --no-install-recommends paraview paraview-dev mpi-default-bin
avr_pv_version=$(dpkg-query -W -f='${Version}' paraview)
avr_pv_series=$(dpkg-query -W -f='${Version}' paraview | sed -E 's/^([0-9]+\.[0-9]+).*/\1/')
avr_pv_cache=${AVR_PARAVIEW_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/adaptivevolume/paraview-$avr_pv_version}
avr_pv_root="$avr_pv_cache/root"
avr_pv_cmake_in="/usr/lib/x86_64-linux-gnu/cmake/paraview-$avr_pv_series"
avr_pv_cmake="$avr_pv_cache/cmake/paraview-$avr_pv_series"

if [ ! -x "$avr_pv_root/usr/bin/pvpython" ] || [ ! -f "$avr_pv_cmake/paraview-config.cmake" ]; then
  echo "-- unpacking python3-paraview $avr_pv_version into $avr_pv_cache (once per machine)"
  rm -rf "$avr_pv_cache"
  mkdir -p "$avr_pv_cache/deb"
  (cd "$avr_pv_cache/deb" && apt-get download -qq "python3-paraview=$avr_pv_version" 2>/dev/null ||
    { $avr_sudo apt-get update -qq && apt-get download -qq "python3-paraview=$avr_pv_version"; })
  dpkg-deb -x "$avr_pv_cache"/deb/python3-paraview_*.deb "$avr_pv_root"
  rm -rf "$avr_pv_cache/deb"
  # pvpython puts the Python modules it finds beside libvtkCommonCore's prefix first on its
  # path: /usr's are Debian's VTK 9.1 (python3-vtk9). Seen through this link (and
  # LD_LIBRARY_PATH), its prefix is the unpacked copy.
  ln -s "/usr/lib/x86_64-linux-gnu/libvtkCommonCore-pv$avr_pv_series.so.1" \
    "$avr_pv_root/usr/lib/x86_64-linux-gnu/"
  # ParaView's CMake package, its prefix fixed at /usr and its paths into python3-paraview's
  # files (the Python modules, pvpython, the wrapping hierarchy) turned to the unpacked copy.
  mkdir -p "$(dirname "$avr_pv_cmake")"
  cp -r "$avr_pv_cmake_in" "$avr_pv_cmake"
  while IFS= read -r file; do
    dir=$(dirname "${file#"$avr_pv_cmake"}")
    sed -i \
      -e "s|get_filename_component(_IMPORT_PREFIX \"\${CMAKE_CURRENT_LIST_FILE}\" PATH)|set(_IMPORT_PREFIX \"$avr_pv_cmake_in$dir\")|" \
      -e "s|set(_vtk_module_import_prefix \"\${CMAKE_CURRENT_LIST_DIR}\")|set(_vtk_module_import_prefix \"$avr_pv_cmake_in$dir\")|" \
      -e "s|\${CMAKE_CURRENT_LIST_DIR}/\.\./|$avr_pv_cmake_in$dir/../|g" \
      -e "s|\${_IMPORT_PREFIX}/lib/python3/dist-packages|$avr_pv_root/usr/lib/python3/dist-packages|g" \
      -e "s|\${_IMPORT_PREFIX}/bin/pvpython|$avr_pv_root/usr/bin/pvpython|g" \
      -e "s|\${_vtk_module_import_prefix}/lib/x86_64-linux-gnu/vtk/hierarchy/ParaView|$avr_pv_root/usr/lib/x86_64-linux-gnu/vtk/hierarchy/ParaView|g" \
      "$file"
  done < <(find "$avr_pv_cmake" -name '*.cmake')
fi
avr_pv_pythonpath="$avr_pv_root/usr/lib/python3/dist-packages"
avr_pv_pvpython=(env LD_LIBRARY_PATH="$avr_pv_root/usr/lib/x86_64-linux-gnu" "$avr_pv_root/usr/bin/pvpython")

avr_pv_build="$avr_build/paraview"
if [ ! -f "$avr_pv_build/CMakeCache.txt" ]; then
  cmake -S "$avr_root/ParaView" -B "$avr_pv_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DParaView_DIR="$avr_pv_cmake" -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
fi
cmake --build "$avr_pv_build" -- -j2
avr_pv_plugin="$avr_pv_build/lib/paraview-plugins/AdaptiveVolume/AdaptiveVolume.so"
