#!/usr/bin/env bash
# Coupled coastal run (cases/coastal/bp4_coupled.prm: NTHMP BP4, the 1D SWE
# over 65 m of sea, the 2D SPH over the beach from x_i = -5 m), here with
# 2 cm particles (12 over the inlet's depth) to 19 s, past the maximum
# run-up. Checks: the run-up comes from the SPH (x > x_i) and lies within
# 25 % below the law R/d = 2.831 sqrt(cot beta) (H/d)^(5/4) (measured
# -21 %: the swash is 4 particles high; the 1 cm run and the series are in
# bench/results/bp4_coupled.md); the wave that crosses the interface: the
# crest at x = -2 m (in the SPH) within 10 % of the SWE alone's
# (bp4_solitary_runup.prm; measured +1.1 %) and at x = -10 m (in the SWE,
# where the beach's reflection adds to it) within 5 % (+2.1 %); the
# counted-once mass imbalance below 1e-3 of the initial mass, the SPH's
# own ledger exact, water through the inlet both ways. A short run on 1 rank
# against 2 ranks and one stopped on 1 rank and resumed on 3: gauges.csv,
# runup.csv and mass.csv bitwise.
set -u
source "$2/tests/tools/cli_common.sh"
case=$src/cases/coastal/bp4_coupled.prm
args=( -s "SPH/Particle spacing=0.02" -s "Output/Field interval=0" )
"$exe" run "$case" "${args[@]}" -s "End time=19" -o cpl > cpl.log 2>&1 || { echo "FAIL coupled run"; tail cpl.log; exit 1; }
"$exe" run "$src/cases/coastal/bp4_solitary_runup.prm" -s "End time=19" -s "Output/Field interval=0" -o swe > swe.log 2>&1 ||
  { echo "FAIL SWE run"; tail swe.log; exit 1; }
python3 - <<'PY' || fails=$((fails+1))
import csv, json, math
law = 2.831 * math.sqrt(19.85) * 0.0185 ** 1.25
s = json.load(open("cpl/summary.json"))
R, xR = s["runup"]["max"], s["runup"]["x_max"]
ok = xR > -5.0 and -0.25 < R / law - 1 < 0.0
print(("ok  " if ok else "FAIL"), "run-up %.5f m at x = %.3f m, t = %.2f s: %+.1f %% of the law's %.5f m (want -25 %% to 0)"
      % (R, xR, s["runup"]["t_max"], 100 * (R / law - 1), law))
a = list(csv.DictReader(open("cpl/gauges.csv"))); b = list(csv.DictReader(open("swe/gauges.csv")))
ok2 = True
for name, depth, tol in (("near_shore", 2 / 19.85, 0.10), ("mid_slope", 10 / 19.85, 0.05)):
    pa = max(float(r[name]) for r in a) - depth; pb = max(float(r[name]) for r in b) - depth
    good = abs(pa / pb - 1) < tol
    ok2 = ok2 and good
    print(("ok  " if good else "FAIL"), "crest at %s: coupled %.2f mm, SWE alone %.2f mm (%+.1f %%, within %g %%)"
          % (name, 1e3 * pa, 1e3 * pb, 100 * (pa / pb - 1), 100 * tol))
c = s["coupling"]
imb = c["counted_once"]["relative_imbalance"]
ok3 = abs(imb) < 1e-3 and c["sph"]["residual"] == 0 and c["sph"]["particles_created"] > 0
print(("ok  " if ok3 else "FAIL"), "ledger: counted-once imbalance %.1e of the initial, SPH residual %g, %d particles born at the inlet, net %.2f kg/m in"
      % (imb, c["sph"]["residual"], c["sph"]["particles_created"], c["sph"]["inlet_net_inflow"]))
raise SystemExit(0 if ok and ok2 and ok3 else 1)
PY
ranks_and_resume "$case" 500 "gauges.csv runup.csv mass.csv" "${args[@]}" -s "End time=1"
# a sampling interval edited in run.prm between the stop and the resume is
# refused (before, the loop stepped back in time to the next sample)
"$exe" run "$case" "${args[@]}" -s "End time=1" -o edit --stop-after 300 > edit.log 2>&1
sed -i 's/^\( *set Field interval *=\).*$/\1 0.01/' edit/run.prm
expect2 "interval edited before --resume" "Output/Field interval in .*run.prm differs" run --resume edit/checkpoint
echo "$fails failures"
[ $fails -eq 0 ]
