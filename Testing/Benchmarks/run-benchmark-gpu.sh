#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The benchmark's GL rows on a machine with an NVIDIA GPU and no VTK, no network and few files
# to take along (the device tool: 64 MiB with the checkout). Three steps:
#
#   bash Testing/Benchmarks/run-benchmark-gpu.sh --prepare   # here: fills .gpu-bundle/
#   bash Testing/Benchmarks/run-benchmark-gpu.sh --check     # here: the bundle on Python 3.12
#                                                            #   through OSMesa, quick mode
#   bash Testing/Benchmarks/run-benchmark-gpu.sh --run OUT [benchmark options]   # there: EGL
#
# The bundle (ignored by git, some 55 MB) holds PyPI's vtk trimmed to the modules the package
# and the benchmark import (avr_trim_vtk.py), GLM's headers and Debian's GL loader packages (the
# device README's), and the two MRI heads. There the package's core is built with the machine's
# Python 3.12, pybind11, scikit-build-core and compiler, and the benchmark runs with --paths GL.
# With the device tool: run(command="bash Testing/Benchmarks/run-benchmark-gpu.sh --run $OUT",
# carry=[".gpu-bundle"]).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bundle="$root/.gpu-bundle"
vtk_version=${AVR_GPU_VTK_VERSION:-9.7.2}
work=${AVR_GPU_WORK:-/tmp/adaptivevolume-gpu}
# Debian's GL loaders: the NVIDIA driver brings the vendor library, not libglvnd's libEGL.
gl_packages="libegl1 libglvnd0 libopengl0 libgl1 libglx0 libgles2"

prepare() {
  # The heads' folder Module/setup.sh exports from the build's configuration.
  local heads=${AdaptiveVolume_MRI_DIR:?set it to the folder of the MRI heads, or source Module/setup.sh}
  rm -rf "$bundle"
  mkdir -p "$bundle/gl" "$bundle/heads" "$work/wheel"
  python3 -m pip download -q --no-deps --only-binary=:all: --python-version 3.12 \
    --implementation cp --platform manylinux2014_x86_64 -d "$work/wheel" "vtk==$vtk_version"
  python3 "$root/Testing/Benchmarks/avr_trim_vtk.py" "$work"/wheel/vtk-"$vtk_version"-*.whl \
    "$bundle/vtk.tar.xz"
  cp "$heads/ch2.nii.gz" "$heads/ch2better.nii.gz" "$bundle/heads/"
  (cd "$bundle" && apt-get download -q libglm-dev)
  (cd "$bundle/gl" && apt-get download -q $gl_packages)
  du -sh "$bundle"
}

# Unpacks VTK and GLM into $work and builds the package there with the given Python.
install() {
  local python=$1
  test -s "$bundle/vtk.tar.xz" || { echo "no bundle: run --prepare first" >&2; exit 1; }
  rm -rf "$work/site" "$work/glm"
  mkdir -p "$work/site" "$work/glm"
  tar -xJf "$bundle/vtk.tar.xz" -C "$work/site"
  dpkg -x "$bundle"/libglm-dev_*.deb "$work/glm"
  "$python" -m pip install -q --no-deps --no-build-isolation --no-index --target "$work/site" \
    -Ccmake.define.glm_DIR="$work/glm/usr/share/cmake/glm" "$root"
}

# The GL rows with the given Python and VTK render window class, headless.
benchmark() {
  local python=$1 window=$2
  shift 2
  env -u DISPLAY PYTHONPATH="$work/site" PYTHONUNBUFFERED=1 VTK_DEFAULT_OPENGL_WINDOW="$window" \
    AVR_BENCHMARK_COMMAND="bash Testing/Benchmarks/run-benchmark-gpu.sh ($window):" \
    "$python" "$root/Testing/Benchmarks/avr_benchmark.py" --paths GL --heads "$bundle/heads" "$@"
}

case "${1:-}" in
  --prepare)
    prepare
    ;;
  --check)
    python=${AVR_GPU_PYTHON:-python3.12}
    rm -rf "$work/venv"
    "$python" -m venv "$work/venv"
    "$work/venv/bin/pip" install -q numpy matplotlib scikit-build-core pybind11
    install "$work/venv/bin/python"
    benchmark "$work/venv/bin/python" vtkOSOpenGLRenderWindow --quick --out "$work/check"
    ;;
  --run)
    out=${2:?--run needs an output folder}
    shift 2
    for f in "$bundle"/gl/*.deb; do dpkg -x "$f" /; done
    ldconfig
    vendor=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
    if [ -f "$vendor" ]; then export __EGL_VENDOR_LIBRARY_FILENAMES=$vendor; fi
    nvidia-smi --query-gpu=name,driver_version --format=csv,noheader || true
    install python3
    mkdir -p "$out"
    benchmark python3 vtkEGLRenderWindow --out "$out" "$@" 2>&1 | tee "$out/benchmark.log"
    ;;
  *)
    sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
