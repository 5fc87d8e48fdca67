#!/usr/bin/env bash
# Robust fronts and arrivals (docs/theory.md, "Probes") on the coarse dry-bed
# dam break of cases/validation/regression_dry.prm (16 particles over d0,
# isolated particles run ahead of the front):
#  - the first-crossing arrival (the seed's, docs/user_guide.md) and the sustained one (depth above
#    h0 + 1 cm for 0.1 s, summary.json sustained_arrival_times) agree within
#    3 % at every gauge;
#  - front.csv never falls back from its running maximum by more than 3 dx;
#  - gauges, front and both arrivals are the same on 1 and 3 ranks.
# Before the probe criterion: arrivals 10 % and 14 % apart, front back 0.32 m.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1
case_prm="$src/cases/validation/regression_dry.prm"
"$exe" run "$case_prm" -o np1 > np1.log 2>&1 || fail "1 rank exit $?"
mpirun --oversubscribe --allow-run-as-root -np 3 "$exe" run "$case_prm" -o np3 > np3.log 2>&1 ||
  fail "3 ranks exit $?"
for f in gauges.csv front.csv; do cmp -s np1/$f np3/$f || fail "3 ranks: $f differs from 1 rank"; done
/usr/bin/python3 - np1 np3 <<'PY' || fail "arrivals or front"
import json, sys
import numpy as np
s1, s3 = (json.load(open(d + "/summary.json")) for d in sys.argv[1:])
dx = 0.025
bad = []
for key in ("arrival_times", "sustained_arrival_times"):
    if s1[key] != s3[key]:
        bad.append("%s differ on 1 and 3 ranks: %s %s" % (key, s1[key], s3[key]))
for g, t1 in s1["arrival_times"].items():
    ts = s1["sustained_arrival_times"][g]
    ok = t1 is not None and ts is not None and abs(t1 - ts) <= 0.03 * ts
    print("%s first crossing %s s, sustained %s s %s" % (g, t1, ts, "ok" if ok else "FAIL"))
    if not ok:
        bad.append("%s: first %s vs sustained %s" % (g, t1, ts))
f = np.genfromtxt(sys.argv[1] + "/front.csv", delimiter=",", names=True)
back = np.maximum.accumulate(f["x_front"]) - f["x_front"]
print("front: at most %.4f m (%.1f dx) behind its running maximum" % (back.max(), back.max() / dx))
if back.max() > 3 * dx:
    bad.append("front back by %.3f m at t = %.2f s" % (back.max(), f["t"][np.argmax(back)]))
if f["x_front"][-1] < 4.0:
    bad.append("front %.3f m at the end, short of the last gauge" % f["x_front"][-1])
if bad:
    print("FAIL " + "; ".join(bad))
    sys.exit(1)
PY
echo "$fails failures"
[ $fails -eq 0 ]
