#!/usr/bin/env bash
# The Python package on VTK from PyPI, rendering through OSMesa with no X server: for each VTK
# version in AVR_PYPI_VTK_VERSIONS, a venv (made once per machine, with Debian's python3 and
# that vtk wheel), the package's wheel built from this checkout and installed into it, and the
# Python tests run against the C++ tests' baselines. Called by Testing/run-tests.sh (after
# Module/setup.sh, which installs libosmesa6 and python3-venv).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
versions=${AVR_PYPI_VTK_VERSIONS:-9.5.2 9.7.2}
venvs=${AVR_PYPI_VENVS:-${XDG_CACHE_HOME:-$HOME/.cache}/adaptivevolume}
wheels="$root/build/pip-wheel"
temporary="$root/build/Testing/Temporary/pypi"
mkdir -p "$venvs" "$temporary"

rm -rf "$wheels"
for version in $versions; do
  venv="$venvs/vtk-$version"
  if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import vtk" 2>/dev/null; then
    echo "-- making $venv (vtk $version from PyPI, once per machine)"
    rm -rf "$venv"
    /usr/bin/python3 -m venv "$venv"
    "$venv/bin/pip" install -q "vtk==$version" numpy
  fi
  if [ ! -d "$wheels" ]; then
    echo "-- building the adaptivevolume wheel"
    "$venv/bin/pip" wheel -q --no-deps -w "$wheels" "$root"
  fi
  "$venv/bin/pip" install -q --no-deps --force-reinstall "$wheels"/adaptivevolume-*.whl
  osmesa=(env -u DISPLAY VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow
    VTK_TESTING_IMAGE_COMPARE_METHOD=LEGACY_VALID "$venv/bin/python")
  echo "-- TestAdaptiveVolumeMapper.py on vtk $version (OSMesa)"
  (cd "$temporary" && "${osmesa[@]}" "$root/Testing/Python/TestAdaptiveVolumeMapper.py" \
    "$root/Testing/Data/Baseline" "$temporary")
  echo "-- the README's examples on vtk $version (OSMesa)"
  rm -f "$temporary/volume.png" "$temporary/head.png"
  (cd "$temporary" && "${osmesa[@]}" "$root/Examples/Python/five_lines.py" &&
    "${osmesa[@]}" "$root/Examples/Python/render_volume.py" head.png)
  test -s "$temporary/volume.png" && test -s "$temporary/head.png"
done
echo "-- the Python package passed on vtk $versions (OSMesa)"
