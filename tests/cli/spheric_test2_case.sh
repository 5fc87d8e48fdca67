#!/usr/bin/env bash
# cases/structures/spheric_test2.prm (SPHERIC Test 2, 3D dam break hitting a
# box) runs as shipped, at a very coarse spacing for a few steps: its outputs
# have the eight box sensors P1..P8 and the four gauges H1..H4 (H4 in the
# reservoir starts at the water depth, H1..H3 dry), and
# scripts/validation/spheric_test2.py compares them with a record: a small
# synthetic one in the experiment's file format, whose peaks and arrivals it
# must find, one with the raw file's height columns in the wrong order, which
# it must refuse, and the real record of ../shared when it is there.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1
py=/usr/bin/python3
script="$src/scripts/validation/spheric_test2.py"
"$exe" run "$src/cases/structures/spheric_test2.prm" -o run -s "SPH/Particle spacing=0.1" \
  -s "End time=0.04" -s "Output/Field interval=0" -s "Output/Checkpoint interval=0" > run.log 2>&1 \
  || { rc=$?; cat run.log; fail "case run exit $rc"; }
head -1 run/pressures.csv | grep -qx "t,P1,P2,P3,P4,P5,P6,P7,P8" || fail "pressures.csv header: $(head -1 run/pressures.csv)"
head -1 run/gauges.csv | grep -qx "t,H1,H2,H3,H4" || fail "gauges.csv header: $(head -1 run/gauges.csv)"
head -1 run/forces.csv | grep -qx "t,box.Fx,box.Fy,box.Fz,box.Mx,box.My,box.Mz" || fail "forces.csv header"
$py - <<'PY' || fail "case outputs"
import csv, math
g = list(csv.DictReader(open("run/gauges.csv")))
p = list(csv.DictReader(open("run/pressures.csv")))
assert len(g) > 10 and len(p) == len(g), (len(g), len(p))
h4 = float(g[0]["H4"])
print("H4(0) = %.3f m (d0 = 0.55 m, dx = 0.1 m: 6 layers = 0.6 m)" % h4)
assert abs(h4 - 0.6) < 0.05, h4
assert all(float(g[0][k]) == 0.0 for k in ("H1", "H2", "H3")), g[0]
# no water reaches the box in 0.04 s (the front needs about 0.4 s)
assert all(math.isfinite(float(r[k])) and float(r[k]) == 0.0 for r in p for k in r if k != "t")
PY
# at the case's own spacing (0.04 m, set-up and one step) every probe reads
# the face it is on: P1-P4 the face to the water (-x), P5-P8 the top (+z);
# the nearest surface particle alone gave P1 the bottom's, P4 the top's and
# P8 the far face's normal (edge particles carry one face's normal)
"$exe" run "$src/cases/structures/spheric_test2.prm" -o normals -s "End time=0.002" \
  -s "Output/Field interval=0" -s "Output/Checkpoint interval=0" > normals.log 2>&1 \
  || { rc=$?; cat normals.log; fail "normals run exit $rc"; }
$py - <<'PY' || fail "probe face normals"
import json
pp = json.load(open("normals/summary.json"))["pressure_probes"]
want = {"P%d" % i: ([-1.0, 0.0, 0.0] if i <= 4 else [0.0, 0.0, 1.0]) for i in range(1, 9)}
bad = {k: pp[k]["face_normal"] for k in want if pp[k]["face_normal"] != want[k]}
print("probe face normals:", {k: v["face_normal"] for k, v in pp.items()})
assert not bad, bad
PY
# a synthetic record in the experiment's two files (1 ms steps, 0-0.5 s):
# P_i a triangle of 1000 i Pa at t = 0.01 i s; heights ramp up from t = 0.1 k
# (H_k, k = 1..3, at 1 m/s; H4 falls from 0.55 m at 0.5 m/s from t = 0.01);
# the raw file's height columns in the order H3, H2, H1, H4
mkdir -p syn/data/spheric_test2_kleefsman2005 bad/data/spheric_test2_kleefsman2005
$py - <<'PY' || fail "synthetic record"
import numpy as np
t = np.arange(0, 0.5, 0.001)
P = [np.maximum(0, 1000 * i * (1 - np.abs(t - 0.01 * i) / 0.005)) for i in range(1, 9)]
H = [np.maximum(0, t - 0.1 * k) for k in range(1, 4)] + [0.55 - 0.5 * np.maximum(0, t - 0.01)]
raw = np.column_stack([t] + P + [H[2], H[1], H[0], H[3]])
lev = np.column_stack([t] + H)
d = "syn/data/spheric_test2_kleefsman2005/"
np.savetxt(d + "exp_data_raw.dat", raw, header="Time (s) P1 (Pa) P2 P3 P4 P5 P6 P7 P8 H1 (m) H2 H3 H4", comments="")
np.savetxt(d + "water_level_H1-H4.dat", lev, delimiter="\t", header="Time (s)\tH1 (m)\tH2 (m)\tH3 (m)\tH4 (m)")
np.savetxt("bad/data/spheric_test2_kleefsman2005/exp_data_raw.dat", np.column_stack([t] + P + H),
           header="Time (s) P1 (Pa) P2 P3 P4 P5 P6 P7 P8 H1 (m) H2 H3 H4", comments="")
np.savetxt("bad/data/spheric_test2_kleefsman2005/water_level_H1-H4.dat", lev, delimiter="\t", header="t")
PY
$py "$script" run --shared syn --out cmp --filter 0 > cmp.log 2>&1 || { cat cmp.log; fail "script on the synthetic record"; }
[ -s cmp/spheric_test2.png ] && [ -s cmp/spheric_test2.md ] || fail "no figure or markdown"
$py - <<'PY' || fail "script's numbers on the synthetic record"
import json
r = json.load(open("cmp/spheric_test2.json"))
assert sorted(r["pressures"]) == ["P%d" % i for i in range(1, 9)], sorted(r["pressures"])
assert sorted(r["heights"]) == ["H1", "H2", "H3", "H4"], sorted(r["heights"])
t1 = r["t_range"][1]
assert abs(t1 - 0.04) < 1e-9, t1
for i in range(1, 5):  # peaks inside the run's 0.04 s
    p = r["pressures"]["P%d" % i]
    assert abs(p["peak_exp"] - 1000 * i) < 1e-6 and abs(p["t_peak_exp"] - 0.01 * i) < 1e-9, (i, p)
    assert p["peak_run"] == 0 and p["t_impact_run"] is None, p
h4 = r["heights"]["H4"]
assert abs(h4["t_arrival_exp"] - 0.03) < 1e-6, h4          # 0.55 - 0.5 (t - 0.01) = 0.54
assert r["heights"]["H1"]["t_arrival_exp"] is None          # rises from 0.1 s, after 0.04 s
assert r["heights"]["H1"]["rms_difference"] == 0.0
print("synthetic record: peaks, impact and arrival times as built")
PY
$py "$script" run --shared bad --out cmp_bad > bad.log 2>&1 && fail "accepted a raw file with H1..H4 in header order"
grep -q "column order" bad.log || { cat bad.log; fail "no column-order message"; }
real="$src/../shared/data/spheric_test2_kleefsman2005"
if [ -f "$real/exp_data_raw.dat" ]; then
  $py "$script" run --shared "$src/../shared" --out cmp_real > real.log 2>&1 || { cat real.log; fail "script on the real record"; }
  $py - <<'PY' || fail "real record"
import json
r = json.load(open("cmp_real/spheric_test2.json"))
print("real record, first 0.04 s: H4 exp %.3f m at %.3f s" % (r["heights"]["H4"]["max_exp"], r["heights"]["H4"]["t_max_exp"]))
assert 0.54 < r["heights"]["H4"]["max_exp"] < 0.56
PY
else
  echo "no $real: the real record's comparison skipped"
fi
echo "$fails failures"
[ $fails -eq 0 ]
