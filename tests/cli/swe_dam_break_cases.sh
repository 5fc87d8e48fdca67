#!/usr/bin/env bash
# The six dam-break tests of cases/dam_break/ and of cases/vertical_release/
# run in SWE mode (1D, 2 cm cells):
# same output files as SPH mode (docs/user_guide.md, Output directory) and arrival times at the
# gauges US2..US7 within 2 % of the exact frictionless solution (Stoker for
# the wet bed, Ritter with the 1 cm threshold for the dry bed).
set -u
exe=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
cd "$w"
fails=0
# and the same six tests generated as in the flume (cases/vertical_release/:
# a critical inflow at x = 0 through the Inflow section): the same exact
# solution in x > 0
for case in "$src"/cases/dam_break/test*.prm "$src"/cases/vertical_release/test*.prm; do
  name=$(basename "$(dirname "$case")")_$(basename "$case" .prm)
  "$exe" run "$case" -o "$name" -s "Mode=swe" -s "Dimension=1" -s "SWE/Cell size=0.02" \
      -s "End time=8" -s "Output/Field interval=4" > "$name.log" 2>&1 ||
    { echo "FAIL $name: exit $?"; tail -20 "$name.log"; fails=$((fails+1)); continue; }
  for f in run.prm log.txt gauges.csv discharge.csv mass.csv front.csv summary.json profile.csv; do
    [ -s "$name/$f" ] || { echo "FAIL $name: no $f"; fails=$((fails+1)); }
  done
  ls "$name"/fields/*.xdmf > /dev/null 2>&1 || { echo "FAIL $name: no fields/*.xdmf"; fails=$((fails+1)); }
  python3 - "$name" <<'PY' || fails=$((fails+1))
import json, math, sys, re
name = sys.argv[1]
s = json.load(open(name + "/summary.json"))
prm = open(name + "/run.prm").read()
def get(key):
    return float(re.search(r"set " + key + r"\s*=\s*([-0-9.eE]+)", prm).group(1))
d0, h0 = get("Impoundment depth"), get("Still water depth")
g, thr = 9.81, 0.01
pos = dict(US2=10.10, US3=12.10, US4=13.10, US5=13.35, US6=13.60, US7=13.85)
if h0 > 0:  # Stoker: solve u2 + 2 sqrt(g h2) = 2 sqrt(g d0), U^2 = g h2 (h2+h0)/(2 h0), u2 = U (1 - h0/h2)
    lo, hi = h0, d0
    for _ in range(200):
        h2 = 0.5 * (lo + hi); U = math.sqrt(g * h2 * (h2 + h0) / (2 * h0)); u2 = U * (1 - h0 / h2)
        (lo, hi) = (h2, hi) if u2 + 2 * math.sqrt(g * h2) < 2 * math.sqrt(g * d0) else (lo, h2)
    exact = {k: x / U for k, x in pos.items()}
else:       # Ritter with the arrival threshold: x / (2 c0 - 3 sqrt(g thr))
    c0 = math.sqrt(g * d0)
    exact = {k: x / (2 * c0 - 3 * math.sqrt(g * thr)) for k, x in pos.items()}
worst = 0
for k, t in exact.items():
    if t > s["end_time"]: continue
    got = s["arrival_times"][k]
    if got is None: print("FAIL", name, k, "never arrived (exact %.3f s)" % t); sys.exit(1)
    worst = max(worst, abs(got / t - 1))
ok = worst < 0.02 and s["mode"] == "swe"
print(("ok  " if ok else "FAIL"), name, "d0 %.2f h0 %.2f: worst arrival-time error %.2f %%" % (d0, h0, 100 * worst))
sys.exit(0 if ok else 1)
PY
done
echo "$fails failures"
[ $fails -eq 0 ]
