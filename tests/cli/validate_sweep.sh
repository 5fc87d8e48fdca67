#!/usr/bin/env bash
# scripts/validate --sweep (docs/user_guide.md, The validation suite): one run per value and test,
# keyed by parameter and value, with the value as the last override; a
# malformed sweep or an unknown test exits 2; the report writer turns
# finished runs into sweeps/<parameter>.md with one row per run and a figure.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
v=( /usr/bin/python3 "$src/scripts/validate" --report "$w/rep" --out "$w/runs" )
"${v[@]}" --sweep "SPH/Smagorinsky constant=0.1,0.17,0.25" --sweep-tests 1,regression_wet --list > list.log 2>&1 ||
  fail "--list: $(tail -2 list.log)"
n=$(grep -c "^sweep-" list.log)
[ "$n" -eq 6 ] && echo "ok   6 runs listed" || fail "expected 6 runs, got $n"
grep "^sweep-t1-sph-smagorinsky-constant-0-25 " list.log | grep -q "'SPH/Smagorinsky constant=0.25'$" &&
  echo "ok   the value is the run's last override" || fail "the override: $(grep t1 list.log | head -1)"
for bad in "SPH/Smagorinsky constant" "SPH/Smagorinsky constant=0.1" "=1,2"; do
  "${v[@]}" --sweep "$bad" --list > bad.log 2>&1; rc=$?
  [ $rc -eq 2 ] && echo "ok   '$bad' refused (exit 2)" || fail "'$bad': exit $rc"
done
"${v[@]}" --sweep "SPH/Smagorinsky constant=0.1,0.2" --sweep-tests 9 --list > bad.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "unknown test" bad.log && echo "ok   unknown test refused (exit 2)" || fail "test 9: exit $rc"
# the writer on fabricated finished runs (no solver run): one row per run
PYTHONPATH="$src/scripts" /usr/bin/python3 - "$w" <<'PY' || fail "writer"
import json, os, sys
from validation import measure, plan, sweep
w = sys.argv[1]
runs = sweep.runs("SPH/Smagorinsky constant", ["0.1", "0.2"], ["regression_dry"], plan.RESOLUTIONS["coarse"])
data = {}
for k, run in enumerate(runs):
    d = os.path.join(w, "runs", run.key); os.makedirs(d)
    arr = {"R2": 0.7, "R3": 1.05 + 0.05 * k, "R4": 1.4 + 0.1 * k}
    json.dump({"status": "ok"}, open(os.path.join(d, "validate.json"), "w"))
    json.dump({"arrival_times": arr, "sustained_arrival_times": arr, "version": "test"},
              open(os.path.join(d, "summary.json"), "w"))
    with open(os.path.join(d, "run.prm"), "w") as f:
        f.write("subsection Dam break\n  set Impoundment depth = 0.4\nend\n"
                "subsection Gauges\n  set Names = R2, R3, R4\n  set Positions = 2.0, 3.0, 4.0\nend\n")
    with open(os.path.join(d, "gauges.csv"), "w") as f:
        f.write("t,R2,R3,R4\n")
        for i in range(300):
            t = 0.01 * i
            f.write("%g,%g,%g,%g\n" % (t, *[0.05 if t >= a else 0.0 for a in arr.values()]))
    data[run.key] = measure.RunData(d, run)
path = sweep.write("SPH/Smagorinsky constant", ["0.1", "0.2"], ["regression_dry"], data,
                   os.path.join(w, "rep"), "test")
text = open(path).read()
rows = [l for l in text.splitlines() if l.startswith("| regression_dry |")]
assert len(rows) == 2, text
c0, c1 = (float(r.split("|")[4]) for r in rows)
assert abs(c0 - 2.0 / 0.7) < 1e-3 and abs(c1 - 2.0 / 0.8) < 1e-3, (c0, c1)  # %.4g in the table
assert os.path.isfile(path[:-3] + ".png")
print("ok   sweeps/sph-smagorinsky-constant.md: 2 rows, celerities %.3f %.3f, figure" % (c0, c1))
PY
echo "$fails failures"
[ $fails -eq 0 ]
