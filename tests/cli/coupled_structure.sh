#!/usr/bin/env bash
# A structure in coupled mode (docs/user_guide.md, Structures): the test-1 surge on a
# 0.4 m x 0.2 m block 2 m downstream of the dam, dx = 0.04 m, 2 s. The
# coupled run (SWE reservoir, SPH from x_i = -1.2 m) against the SPH-only run
# with an 8 m reservoir (the negative wave reaches 4.0 m upstream in 2 s).
# Checks that can fail:
#  - both write forces.csv / pressures.csv with the same columns, and the
#    design checks;
#  - the load arrives at the same time (first Fx > 10 N/m, within 0.03 s),
#    the filtered peak Fx agrees within 10 %, the mean Fx and the face
#    pressure over 1.5-2 s within 5 % and 8 % (measured +3.2, -1.6, -4.9 %);
#  - the coupled forces are bitwise the same on 1 and 2 ranks;
#  - a structure in the overlap, or upstream of the SPH, exits 2.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1
blk=( -s "Structures/Files=$src/meshes/block_0.4x0.2.xz" -s "Structures/Names=block"
      -s "Structures/Offsets=2.0 0" -s "Structures/Pressure probes=face: 2.0 0.04; top: 2.2 0.2"
      -s "End time=2.0" -s "Output/Field interval=0" -s "SPH/Particle spacing=0.04" )
cpl=( "$src/cases/multiscale/test1_dry_d040.prm" -s "Coupling/Overlap width=0.4" )
"$exe" run "$src/cases/structures/block_test1_dry_d040.prm" -o sph "${blk[@]}" \
  -s "Dam break/Reservoir length=8" > sph.log 2>&1 || { cat sph.log; fail "SPH-only run"; }
"$exe" run "${cpl[@]}" -o cpl "${blk[@]}" > cpl.log 2>&1 || { cat cpl.log; fail "coupled run"; }
mpirun --oversubscribe --allow-run-as-root -np 2 "$exe" run "${cpl[@]}" -o cpl2 "${blk[@]}" \
  > cpl2.log 2>&1 || { cat cpl2.log; fail "coupled run on 2 ranks"; }
for f in forces.csv pressures.csv; do
  cmp -s cpl/$f cpl2/$f && echo "ok   coupled $f bitwise on 1 and 2 ranks" || fail "coupled $f differs on 1 and 2 ranks"
done
grep -q "^design checks block" cpl/log.txt && echo "ok   coupled log.txt has the design checks" \
  || fail "no design checks in the coupled log.txt"
PYTHONPATH="$src/tests/tools" /usr/bin/python3 - <<'PY' || fail "coupled vs SPH-only loads"
import csv, json
from coupled_checks import report
def series(d, f, col):
    rows = list(csv.DictReader(open("%s/%s" % (d, f))))
    return [float(r["t"]) for r in rows], [float(r[col]) for r in rows], list(rows[0])
bad = 0
def check(ok, text):
    global bad
    bad += report(ok, text)
out = {}
for d in ("sph", "cpl"):
    t, fx, cols = series(d, "forces.csv", "block.Fx")
    tp, pf, pcols = series(d, "pressures.csv", "face")
    s = json.load(open(d + "/summary.json"))["structures"]["block"]
    late = [f for f, tt in zip(fx, t) if tt >= 1.5]
    plate = [p for p, tt in zip(pf, tp) if tt >= 1.5]
    out[d] = dict(cols=cols, pcols=pcols, arrive=next(tt for f, tt in zip(fx, t) if f > 10),
                  peak=s["peak_Fx_filtered"], mean=sum(late) / len(late), p=sum(plate) / len(plate))
    print("%-4s load from t = %.2f s, filtered peak Fx %.1f N/m, mean Fx 1.5-2 s %.1f N/m, "
          "face p %.0f Pa" % (d, out[d]["arrive"], out[d]["peak"], out[d]["mean"], out[d]["p"]))
a, b = out["sph"], out["cpl"]
check(a["cols"] == b["cols"] and a["pcols"] == b["pcols"], "the same columns %s %s" % (b["cols"], b["pcols"]))
check(abs(a["arrive"] - b["arrive"]) <= 0.03, "load arrival %.2f vs %.2f s" % (b["arrive"], a["arrive"]))
for k, tol in (("peak", 0.10), ("mean", 0.05), ("p", 0.08)):
    e = b[k] / a[k] - 1
    check(abs(e) <= tol, "%s: coupled %+.1f %% of SPH-only (bound %.0f %%)" % (k, 100 * e, 100 * tol))
raise SystemExit(bad)
PY
expect2() { # name, message pattern, offsets
  "$exe" run "${cpl[@]}" -o "$1" "${blk[@]}" -s "Structures/Offsets=$3" > "$1.log" 2>&1; rc=$?
  if [ $rc -eq 2 ] && grep -q -- "$2" "$1.log"; then echo "ok   $1: exit 2 ($2)"
  else cat "$1.log"; fail "$1: exit $rc, want 2 with '$2'"; fi
}
expect2 in_overlap "downstream of the overlap" "-1.0 0"
expect2 upstream   "outside"                   "-3.0 0"
echo "$fails failures"
[ $fails -eq 0 ]
