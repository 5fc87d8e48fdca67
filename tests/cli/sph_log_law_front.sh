#!/usr/bin/env bash
# The log-law wall model on a dry-bed dam break (docs/theory.md, Wall model): the short test-1
# case of the quick regression (cases/validation/regression_dry.prm, dx
# 2.5 cm) with free-slip and with the log-law at k_s = 2 um (smooth PVC),
# 1 mm and 5 mm. Checks that can fail:
#  - the front is coherent: first-crossing and sustained (held 0.1 s)
#    arrivals agree within 3 % at every gauge with the log-law (no-slip
#    misses this by 11-16 % here: isolated particles ahead of a thinning tip);
#  - the law acts: the log-law front slows monotonically as k_s grows
#    (free-slip is reported: the probes' main-body criterion delays its
#    thin one-layer tip, so its R2 -> R4 celerity is no upper bound here);
#  - the front is a friction front of the law's own size: the Darcy f for
#    which Chanson's friction front has the run's eq. (10) celerity R2 -> R4
#    lies within [0.5, 2] x the f the law gives a layer 2-10 cm deep at that
#    speed (the tip region), for each k_s;
#  - the force balance holds in the run: mass is conserved to round-off.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
case=( "$src/cases/validation/regression_dry.prm" -s "End time=2.2" )
"$exe" run "${case[@]}" -o free -s "SPH/Wall condition=free-slip" > free.log 2>&1 || fail "free-slip run"
for ks in 2e-6 1e-3 5e-3; do
  "$exe" run "${case[@]}" -o "ks$ks" -s "SPH/Wall condition=log-law" \
    -s "SPH/Equivalent sand roughness=$ks" > "ks$ks.log" 2>&1 || fail "log-law run k_s = $ks"
done
PYTHONPATH="$src/scripts" /usr/bin/python3 - "$w" <<'PY' || fail "checks"
import json, math, os, sys
from validation import measure as m, reference as r
w = sys.argv[1]
f_law = r.wall_law_friction_factor
bad = 0
def check(ok, text):
    global bad
    print(("ok   " if ok else "FAIL ") + text)
    bad += not ok
cel = {}
for name, ks in [("free", None), ("ks2e-6", 2e-6), ("ks1e-3", 1e-3), ("ks5e-3", 5e-3)]:
    D = m.RunData(os.path.join(w, name))
    first, sus = D.summary["arrival_times"], D.sustained_arrivals()
    c = 2.0 / (first["R4"] - first["R2"])
    cel[name] = c
    mass = D.summary["mass"]
    check(abs(mass["final"] + mass["outflow"] - mass["initial"]) <= 1e-12 * mass["initial"],
          "%s: mass conserved (%.3g)" % (name, mass["final"] + mass["outflow"] - mass["initial"]))
    if ks is None:
        continue
    worst = max(abs(sus[g] - first[g]) / first[g] for g in first)
    check(worst <= 0.03, "%s: first-crossing vs sustained arrivals within %.1f %% (<= 3 %%)" % (name, 100 * worst))
    f_eq = r.equivalent_friction(0.4, 2.0, 4.0, first["R2"], first["R4"], 0.01)
    lo, hi = f_law(c, 0.10, ks), f_law(c, 0.02, ks)
    check(f_eq is not None and 0.5 * lo <= f_eq <= 2 * hi,
          "%s: celerity %.3f m/s, equivalent f %s, the law's f %.4f-%.4f" % (name, c, f_eq, lo, hi))
check(cel["ks2e-6"] > cel["ks1e-3"] > cel["ks5e-3"],
      "celerity k_s 2 um %.3f > 1 mm %.3f > 5 mm %.3f (free-slip %.3f)" %
      (cel["ks2e-6"], cel["ks1e-3"], cel["ks5e-3"], cel["free"]))
sys.exit(bad)
PY
echo "$fails failures"
[ $fails -eq 0 ]
