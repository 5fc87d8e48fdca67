#!/usr/bin/env bash
# SWE: 1, 2 and 3 MPI ranks give bitwise the same gauges, discharge, front
# and mass (1D and 2D): rows are summed in support-point order, pairs are
# oriented by support point, and the mass and ledger are exact sums.
set -u
exe=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
cd "$w"
fails=0
run() { # dir np args...
  local dir=$1 np=$2; shift 2
  mpirun --oversubscribe -np "$np" "$exe" run "$@" -o "$dir" > "$dir.log" 2>&1 ||
    { echo "FAIL run $dir (np $np)"; tail -20 "$dir.log"; fails=$((fails+1)); }
}
compare() { # a b file tol
  python3 - "$1/$3" "$2/$3" "$4" <<'PY' || fails=$((fails+1))
import sys, csv
a = list(csv.reader(open(sys.argv[1]))); b = list(csv.reader(open(sys.argv[2]))); tol = float(sys.argv[3])
if a[0] != b[0] or len(a) != len(b):
    print("FAIL", sys.argv[1], sys.argv[2], "differ in header or length", len(a), len(b)); sys.exit(1)
worst = max(abs(float(x) - float(y)) for ra, rb in zip(a[1:], b[1:]) for x, y in zip(ra, rb))
print(("ok  " if worst <= tol else "FAIL"), sys.argv[1], "vs", sys.argv[2], "max |diff| = %.3e (tol %.0e)" % (worst, tol))
sys.exit(0 if worst <= tol else 1)
PY
}
one_d=(  "$src/cases/swe/stoker_1d.prm" -s "SWE/Cell size=0.02" -s "End time=3" -s "Output/Field interval=0" )
two_d=(  "$src/cases/swe/channel_2d.prm" -s "SWE/Cell size=0.1" -s "End time=1.5" -s "Dam break/Reservoir length=10" -s "Output/Field interval=0.5" )
for np in 1 2 3; do run d1_$np $np "${one_d[@]}"; run d2_$np $np "${two_d[@]}"; done
for np in 2 3; do
  for f in gauges.csv discharge.csv front.csv mass.csv; do
    for d in d1 d2; do
      if cmp -s ${d}_1/$f ${d}_$np/$f; then echo "ok   ${d}_1/$f == ${d}_$np/$f (bitwise)"
      else echo "FAIL ${d}_1/$f differs from ${d}_$np/$f"; compare ${d}_1 ${d}_$np $f 0; fails=$((fails+1)); fi
    done
  done
done
for d in d1_1 d1_2 d1_3 d2_1 d2_2 d2_3; do
  python3 - "$d/summary.json" <<'PY' || fails=$((fails+1))
import json, sys
s = json.load(open(sys.argv[1])); m = s["mass"]
imb = abs(m["final"] - (m["initial"] + m["inflow"] - m["outflow"])) / m["initial"]
ok = s["mode"] == "swe" and imb < 1e-12 and s["cells"] > 0
print(("ok  " if ok else "FAIL"), sys.argv[1], "ranks", s["mpi_ranks"], "cells", s["cells"], "mass imbalance %.2e" % imb)
sys.exit(0 if ok else 1)
PY
done
# 2D writes HDF5 + XDMF that ParaView opens
ls d2_2/fields/*.xdmf > /dev/null 2>&1 && ls d2_2/fields/*.h5 > /dev/null 2>&1 ||
  { echo "FAIL no XDMF/HDF5 in d2_2/fields"; fails=$((fails+1)); }
echo "$fails failures"
[ $fails -eq 0 ]
