#!/usr/bin/env bash
# Quick regression of the validation suite (docs/validation/README.md): a coarse
# dry-bed and a coarse wet-bed dam break (cases/validation/regression_{dry,wet}.prm,
# seed tests 1 and 4 shrunk to a 3 m reservoir and gauges at 2, 3, 4 m) must
# reproduce the arrival times and eq. (10) celerities stored in
# validation_regression.json within its stated tolerances, and the wet bore's
# celerity (2 m -> 4 m) must be within 5 % of Stoker's. Mass must balance.
#
#   bash validation_regression.sh <path-to-tsunamix> <source-dir>
#   TSUNAMIX_UPDATE_REFERENCE=1 bash validation_regression.sh ...   # rewrite the stored values
#
# One OpenMP thread (reproducible sums; on a loaded machine also the fastest):
# about 30 s on one core.
set -u
exe=$1; src=$2
ref="$src/tests/cli/validation_regression.json"
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
export OMP_NUM_THREADS=1
fails=0
for c in dry wet; do
  if ! "$exe" run "$src/cases/validation/regression_$c.prm" -o "$w/$c" > "$w/$c.log" 2>&1; then
    echo "FAIL regression_$c.prm exited $? ($(tail -1 "$w/$c.log"))"; fails=$((fails+1))
  fi
done
[ $fails -eq 0 ] || exit 1
/usr/bin/python3 - "$w" "$ref" "${TSUNAMIX_UPDATE_REFERENCE:-0}" <<'PY'
import json, math, sys
work, ref_path, update = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
ref = json.load(open(ref_path))
tol = ref["tolerance"]
runs = {c: json.load(open("%s/%s/summary.json" % (work, c))) for c in ("dry", "wet")}
if update:
    for c, s in runs.items():
        ref[c]["arrival_times"] = s["arrival_times"]
        ref[c]["front_celerity"] = s["front_celerity"]
    json.dump(ref, open(ref_path, "w"), indent=2)
    print("updated %s" % ref_path)
fails = []
for c, s in runs.items():
    for gauge, t_ref in ref[c]["arrival_times"].items():
        t = s["arrival_times"].get(gauge)
        bound = tol["arrival_relative"] * t_ref + tol["arrival_absolute_s"]
        ok = t is not None and abs(t - t_ref) <= bound
        print("%s %-3s arrival   %8s s  stored %.4f s  (+-%.3f s)  %s" % (
            c, gauge, "%.4f" % t if t is not None else "none", t_ref, bound, "ok" if ok else "FAIL"))
        if not ok:
            fails.append("%s %s arrival" % (c, gauge))
    for gauge, u_ref in ref[c]["front_celerity"].items():
        u = s["front_celerity"].get(gauge)
        ok = u is not None and abs(u - u_ref) <= tol["celerity_relative"] * u_ref
        print("%s %-3s celerity  %8s m/s stored %.4f m/s (+-%.0f %%)  %s" % (
            c, gauge, "%.4f" % u if u is not None else "none", u_ref, 100 * tol["celerity_relative"],
            "ok" if ok else "FAIL"))
        if not ok:
            fails.append("%s %s celerity" % (c, gauge))
    m = s["mass"]
    imbalance = abs(m["final"] + m["outflow"] - m["inflow"] - m["initial"]) / m["initial"]
    if imbalance > 1e-10:
        fails.append("%s mass imbalance %.1e" % (c, imbalance))
# Stoker (1957) for d0 = 0.40 m, h0 = 0.05 m (docs/analytic.md): U = 1.93045 m/s.
U = ref["wet"]["stoker_celerity"]
u = runs["wet"]["front_celerity"].get("R4")
ok = u is not None and abs(u - U) <= tol["stoker_relative"] * U
print("wet R4  celerity vs Stoker U = %.4f m/s: %s (%+.1f %%, bound %.0f %%)  %s" % (
    U, "%.4f" % u if u else "none", 100 * (u - U) / U if u else math.nan, 100 * tol["stoker_relative"],
    "ok" if ok else "FAIL"))
if not ok:
    fails.append("wet bore vs Stoker")
# The dry front must lie below the ideal 2 c0 (it is a frictionless upper bound).
two_c0 = 2 * math.sqrt(9.81 * 0.40)
if not all(v is not None and 0 < v < two_c0 for v in runs["dry"]["front_celerity"].values()):
    fails.append("dry celerity outside (0, 2 c0 = %.3f)" % two_c0)
if fails:
    print("FAIL " + "; ".join(fails))
    sys.exit(1)
PY
