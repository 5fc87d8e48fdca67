#!/bin/bash
# One coupled test-1 run of the interface-artefact study (docs/validation/interface_artefact.md).
# usage: run.sh NAME DX [extra -s settings...]   (x_i = -1.20 unless overridden; 7 s of flow)
# Gauges: one SWE station 0.1 m upstream of x_i, SPH stations between x_i and the dam, US1.
set -e
name=$1; dx=$2; shift 2
bin=${TSUNAMIX:-/work/iface_bin/tsunamix}
root=$(cd "$(dirname "$0")/../../.." && pwd)
xi=${XI:--1.20}
# gauges relative to x_i (m): SWE at -0.10; SPH at +2dx, +0.05, +0.10, +0.20, +0.30, +0.60, then fixed -0.30, 0.0, 0.30, 2.0
pos=$(/usr/bin/python3 -c "
xi=$xi; dx=$dx
p=[xi-0.10, xi+2*dx, xi+0.05, xi+0.10, xi+0.20, xi+0.30, xi+0.60, -0.30, 0.0, 0.30, 2.0]
print(', '.join('%.4f'%v for v in p))")
names="SWEm10, Xi2dx, Xi05, Xi10, Xi20, Xi30, Xi60, Xm030, Dam, X030, US1"
out=$root/out/ia/$name
mkdir -p "$out"
start=$(date +%s.%N)
OMP_NUM_THREADS=1 "$bin" run "$root/cases/multiscale/test1_dry_d040.prm" -o "$out" --overwrite \
  -s "End time=7" -s "SPH/Particle spacing=$dx" -s "SPH/Speed of sound=40" -s "SPH/Threads=1" \
  -s "Coupling/Interface position=$xi" \
  -s "Gauges/Names=$names" -s "Gauges/Positions=$pos" -s "Gauges/Velocity profile interval=0" \
  -s "Output/Field interval=1" -s "Output/Checkpoint interval=0" \
  "$@" > "$out.log" 2>&1
end=$(date +%s.%N)
/usr/bin/python3 -c "print('%.1f'%($end-$start))" > "$out/wall_seconds.txt"
echo "$name done in $(cat $out/wall_seconds.txt) s"
