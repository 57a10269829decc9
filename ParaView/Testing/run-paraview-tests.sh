#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin's tests, on an X server of their own (Debian's ParaView renders through X
# only): sets up and builds the VTK module and the plugin if needed, then
#   - the CPU reference of the scene (avr_pvreference.py, on Debian's VTK);
#   - the plugin's checks in pvbatch (avr_pvchecks.py);
#   - the scene drawn by pvbatch on 1 rank and on 2 (MPI), and by a 2-rank pvserver for a
#     pvpython client on localhost (avr_pvrender.py);
#   - a pvserver without the plugin: not offered to a client that has it (avr_pvmissing.py);
#   - each image against the reference at each tolerance (>= 99.9% of covered pixels within
#     eps + 1/255), and the client's image against the 2-rank pvbatch one (within 1/255).
# Called by Testing/run-tests.sh; runs alone too.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../../Module/setup.sh"
source "$avr_root/ParaView/setup.sh"
source "$avr_root/Module/xvfb.sh"
here="$avr_root/ParaView/Testing"
work="$avr_build/Testing/Temporary/paraview"
rm -rf "$work"
mkdir -p "$work"
debian() { PYTHONPATH="$avr_build/lib/python3/dist-packages" /usr/bin/python3 "$@"; }
paraview() { PYTHONPATH="$avr_pv_pythonpath" "$@"; }
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)
render=("$here/avr_pvrender.py" "$avr_pv_plugin" "$work")

debian "$here/avr_pvreference.py" prepare "$work"
echo "-- pvbatch: the plugin's checks"
paraview pvbatch "$here/avr_pvchecks.py" "$avr_pv_plugin" "$work"
echo "-- pvbatch, 1 rank"
paraview pvbatch "${render[@]}" "$work/pvbatch-1" --ranks 1
echo "-- pvbatch, 2 ranks (MPI)"
paraview "${mpi[@]}" pvbatch "${render[@]}" "$work/pvbatch-2" --ranks 2

# start_server LOG [LAUNCHER...]: a pvserver on a free localhost port (in $port, its pid in
# $server), once it accepts connections; it stops when its client leaves.
server=""
trap 'kill "$server" 2>/dev/null || true; avr_stop_xvfb' EXIT
start_server() {
  local log=$1
  shift
  port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')
  paraview "$@" pvserver --force-offscreen-rendering --server-port="$port" > "$log" 2>&1 &
  server=$!
  for _ in $(seq 300); do
    grep -q "Accepting connection" "$log" && return
    sleep 0.1
  done
}
echo "-- pvserver, 2 ranks (MPI), and a pvpython client on localhost"
start_server "$work/pvserver.log" "${mpi[@]}"
paraview "${avr_pv_pvpython[@]}" "${render[@]}" "$work/pvserver-2" --connect "$port" --ranks 2
wait "$server"
echo "-- pvserver without the plugin, a pvpython client with it"
start_server "$work/pvserver-missing.log"
paraview "${avr_pv_pvpython[@]}" "$here/avr_pvmissing.py" "$avr_pv_plugin" "$port"
wait "$server"

failed=0
for eps in 0.01 0.005; do
  for image in pvbatch-1 pvbatch-2 pvserver-2; do
    debian "$here/avr_pvreference.py" compare "$work" "$eps" "$work/$image-$eps.png" || failed=1
  done
  debian "$here/avr_pvreference.py" same "$work/pvbatch-2-$eps.png" "$work/pvserver-2-$eps.png" ||
    failed=1
done
exit "$failed"
