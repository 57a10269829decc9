#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView example: the MRI head as "Adaptive Volume" beside ParaView's stock "Volume",
# rendered by pvbatch on RANKS ranks (default 1; 2 or more through MPI, each rank drawing its
# brick), into OUTPUT (default demo-output/paraview-head.png). Sets up and builds what it needs.
#   bash Examples/ParaView/run-head.sh [RANKS [OUTPUT]]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../../Module/setup.sh"
source "$avr_root/ParaView/setup.sh"
source "$avr_root/Module/xvfb.sh"
ranks=${1:-1}
output=${2:-$avr_root/demo-output/paraview-head.png}
scene="$avr_build/paraview-example"
mkdir -p "$(dirname "$output")"
[ -f "$scene/head-transfer.json" ] || # written last
  PYTHONPATH="$avr_build/lib/python3/dist-packages" /usr/bin/python3 \
    "$avr_root/Examples/ParaView/head_scene.py" "$scene"
mpi=()
((ranks > 1)) && mpi=(mpirun --allow-run-as-root --oversubscribe -np "$ranks")
PYTHONPATH="$avr_pv_pythonpath" "${mpi[@]}" pvbatch \
  "$avr_root/Examples/ParaView/head_side_by_side.py" "$avr_pv_plugin" "$scene" "$output"
echo "-- wrote $output"
