#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The Python package on VTK from PyPI, rendering through OSMesa with no X server. For each VTK
# version in AVR_PYPI_VTK_VERSIONS: vtk and numpy installed once per machine (a venv in
# AVR_PYPI_VENVS, ~110-140 MB each), a fresh venv per run that sees them through a .pth file,
# the package's wheel built from this checkout and installed into it, then the Python tests
# against the C++ tests' baselines, the README's examples and the benchmark's quick mode.
# Called by Testing/run-tests.sh after Module/setup.sh (which installs libosmesa6, python3-venv
# and GLM).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
versions=${AVR_PYPI_VTK_VERSIONS:-9.5.2 9.7.2}
bases=${AVR_PYPI_VENVS:-${XDG_CACHE_HOME:-$HOME/.cache}/adaptivevolume}
work="$root/build/pypi"
temporary="$root/build/Testing/Temporary/pypi"
# The head the tests read: in the folder Module/setup.sh exports from the build's configuration.
head="${AdaptiveVolume_MRI_DIR:-}/ch2.nii.gz"
rm -rf "$work"
mkdir -p "$bases" "$work/wheel" "$temporary"

for version in $versions; do
  base="$bases/vtk-$version"
  if [ ! -x "$base/bin/python" ] || ! "$base/bin/python" -c "import vtk, numpy" 2>/dev/null; then
    echo "-- installing vtk $version from PyPI into $base (once per machine)"
    rm -rf "$base"
    /usr/bin/python3 -m venv "$base"
    "$base/bin/pip" install -q "vtk==$version" numpy
  fi
  if [ -z "$(ls "$work/wheel")" ]; then
    echo "-- building the adaptivevolume wheel"
    "$base/bin/pip" wheel -q --no-deps -w "$work/wheel" "$root"
  fi
  venv="$work/venv-$version"
  /usr/bin/python3 -m venv "$venv"
  base_site=$("$base/bin/python" -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
  site=$("$venv/bin/python" -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
  echo "$base_site" > "$site/vtk-from-base.pth"
  # Forced: a copy of the package in the shared base would otherwise count as installed.
  "$venv/bin/pip" install -q --no-deps --no-index --force-reinstall "$work"/wheel/adaptivevolume-*.whl

  osmesa=(env -u DISPLAY VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow
    VTK_TESTING_IMAGE_COMPARE_METHOD=LEGACY_VALID "$venv/bin/python")
  echo "-- TestAdaptiveVolumeMapper.py on vtk $version (OSMesa)"
  (cd "$temporary" && "${osmesa[@]}" "$root/Rendering/Testing/Python/TestAdaptiveVolumeMapper.py" \
    "$root/Rendering/Testing/Data/Baseline" "$temporary")
  echo "-- the README's examples on vtk $version (OSMesa)"
  rm -f "$temporary/volume.png" "$temporary/head.png"
  (cd "$temporary" && "${osmesa[@]}" "$root/Examples/Python/five_lines.py")
  test -s "$temporary/volume.png"
  if [ -f "$head" ]; then
    (cd "$temporary" && "${osmesa[@]}" "$root/Examples/Python/render_volume.py" head.png "$head")
    test -s "$temporary/head.png"
  else
    echo "skipped: render_volume.py (no $head; AdaptiveVolume_MRI_DIR names the heads' folder)"
  fi
  echo "-- random scenes on vtk $version (OSMesa)"
  "${osmesa[@]}" "$root/Rendering/Testing/Python/TestRandomScenes.py" --scenes 12 --seed "${version//./}"
  echo "-- the benchmark's quick mode on vtk $version (OSMesa)"
  (cd "$temporary" && "${osmesa[@]}" "$root/Testing/Benchmarks/TestBenchmarkQuick.py" \
    "$temporary/benchmark-$version")
done
echo "-- the Python package passed on vtk $versions (OSMesa)"
