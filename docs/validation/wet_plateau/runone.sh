#!/bin/bash
# usage: runone.sh NAME [tsunamix -s overrides...]; one run at a time, 1 thread
name=$1; shift
args=()
for s in "$@"; do args+=(-s "$s"); done
start=$(date +%s.%N)
OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE ${TSUNAMIX:-build/tsunamix} run ${PRM:-wet4.prm} -o runs/$name --overwrite "${args[@]}" > runs_$name.log 2>&1
rc=$?
end=$(date +%s.%N)
echo "$name rc=$rc wall=$(echo "$end - $start" | bc) args: $*" >> runs.txt
