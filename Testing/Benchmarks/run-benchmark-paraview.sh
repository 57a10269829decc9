#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The benchmark's ParaView rows: frame time and error of the "Adaptive Volume" representation
# against its own Riemann sum at each step and ParaView's stock "Volume", on 1 rank and on 2
# (MPI), in one run; the table goes to Testing/Benchmarks/Results/paraview.md (or OUTPUT).
#   bash Testing/Benchmarks/run-benchmark-paraview.sh [PIXELS [FRAMES [OUTPUT]]]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../../Module/setup.sh"
source "$avr_root/ParaView/setup.sh"
source "$avr_root/Module/xvfb.sh"
pixels=${1:-256}
frames=${2:-5}
output=${3:-$avr_root/Testing/Benchmarks/Results/paraview.md}
work="$avr_build/Testing/Temporary/paraview-benchmark"
rm -rf "$work"
mkdir -p "$work"
PYTHONPATH="$avr_build/lib/python3/dist-packages" /usr/bin/python3 \
  "$avr_root/ParaView/Testing/avr_pvreference.py" prepare "$work" "$pixels"
benchmark=("$avr_root/Testing/Benchmarks/avr_paraview_benchmark.py" "$avr_pv_plugin" "$work")
PYTHONPATH="$avr_pv_pythonpath" pvbatch "${benchmark[@]}" ranks-1 "$pixels" "$frames"
PYTHONPATH="$avr_pv_pythonpath" mpirun --allow-run-as-root --oversubscribe -np 2 pvbatch \
  "${benchmark[@]}" ranks-2 "$pixels" "$frames"
{
  echo "# ParaView rows ($(date -u +%Y-%m-%d), $(nproc) cores, Mesa llvmpipe through Xvfb)"
  echo
  echo "Marschner-Lobb 64^3 (ParaView/Testing/avr_pvscene.py) at ${pixels}^2, $frames frames each;"
  echo "\`bash Testing/Benchmarks/run-benchmark-paraview.sh $pixels $frames\`."
  PYTHONPATH="$avr_build/lib/python3/dist-packages" /usr/bin/python3 \
    "$avr_root/Testing/Benchmarks/avr_paraview_report.py" "$work" ranks-1 ranks-2
} > "$output.tmp"
mv "$output.tmp" "$output"
cat "$output"
