#!/usr/bin/env bash
# Structures in the 2D (plan-view) SWE, Mode = swe, Dimension = 2: each is a
# hole in the mesh (the cells whose centres lie in its base, by the CGAL
# inside test of its 3D surface), whose faces are walls, and its load is the
# depth-integrated pressure the wall boundary term takes out of the water
# (docs/swe.md §4). Checks, on a 4 m x 1 m basin with 5 cm cells:
#  * the hole: the SPHERIC Test 2 box (0.161 x 0.403 m) removes the 3 x 8
#    cells whose centres it holds (set-up sizes);
#  * lake at rest around it: depth unchanged to 1e-12 m, mass to round-off,
#    net force 0 to 1e-9 of one face's hydrostatic force;
#  * the box against the side wall y = 0: the water pushes it towards the
#    wall with rho g h^2 / 2 times its wetted length in x (0.15 m), exactly
#    (the boundary normals sum to the face), and Fx = 0;
#  * a dam break hitting the box, centred across the basin, closed ends:
#    Fx > 0 once the bore arrives, Fy = 0 by symmetry (to 1e-9 of Fx), mass
#    conserved to round-off, and forces.csv bitwise the same on 1 and 3 ranks;
#  * bad input exits 2: structures in the 1D SWE, pressure probes in the SWE,
#    a structure smaller than a cell, a 2D polygon file.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
py=/usr/bin/python3
box="$src/meshes/spheric_test2_box.off"
cat > basin.prm <<PRM
set Mode      = swe
set Dimension = 2
set End time  = 2
subsection Dam break
  set Reservoir length  = 2
  set Impoundment depth = 0.2
  set Still water depth = 0.2
  set Channel length    = 2
  set Channel width     = 1.0
  set Channel end       = wall
end
subsection SWE
  set Cell size = 0.05
end
subsection Structures
  set Files   = $box
  set Names   = box
  set Offsets = 0.5 0.2985 0
end
subsection Gauges
  set Names     = G1, G2
  set Positions = -1.0, 1.5
end
subsection Output
  set Field interval = 0
end
PRM
run() { local dir=$1; shift; "$exe" run basin.prm -o "$dir" "$@" > "$dir.log" 2>&1 ||
  fail "$dir: exit $? $(tail -2 "$dir.log")"; }
run lake
run wall -s "Structures/Offsets=0.5 0 0"
run bore -s "Dam break/Still water depth=0.05" -s "End time=1.5"
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 3 \
  "$exe" run basin.prm -o bore3 -s "Dam break/Still water depth=0.05" -s "End time=1.5" \
  > bore3.log 2>&1 || fail "bore3: exit $? $(tail -2 bore3.log)"
cmp -s bore/forces.csv bore3/forces.csv || fail "forces.csv differs between 1 and 3 ranks"
cmp -s bore/gauges.csv bore3/gauges.csv || fail "gauges.csv differs between 1 and 3 ranks"
# stopped with a checkpoint and resumed: the same forces and mass ledger (the structures'
# wall ledgers are in the checkpoint)
"$exe" run basin.prm -o cut -s "Dam break/Still water depth=0.05" -s "End time=1.5" --stop-after 150 \
  > cut.log 2>&1; [ $? -eq 130 ] || fail "cut: not stopped with a checkpoint: $(tail -1 cut.log)"
"$exe" run --resume cut/checkpoint > resume.log 2>&1 || fail "resume: exit $? $(tail -2 resume.log)"
for f in forces.csv mass.csv gauges.csv; do
  cmp -s bore/$f cut/$f && echo "ok   $f bitwise after --resume" || fail "$f differs after --resume"
done
$py - <<'PY' || fails=$((fails+1))
import csv, json, sys
bad = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        bad.append(what)
def table(path):
    rows = list(csv.reader(open(path)))
    return rows[0], [[float(v) for v in r] for r in rows[1:]]
rho, g, h = 1000.0, 9.81, 0.2
face = 0.5 * rho * g * h * h * 0.4          # one x-face of the hole, N
for run in ("lake", "wall", "bore"):
    s = json.load(open(run + "/summary.json"))
    check(s["sizes"].get("structure_cells_removed") == 24,
          "%s: 24 cells removed (%s)" % (run, s["sizes"].get("structure_cells_removed")))
    check(abs(s["mass"]["relative_imbalance"]) < 1e-13,
          "%s: mass imbalance %.2e" % (run, s["mass"]["relative_imbalance"]))
hdr, F = table("lake/forces.csv")
check(hdr == ["t"] + ["box." + c for c in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")],
      "forces.csv header %s (the 3D columns)" % hdr)
worst = max(max(abs(r[1]), abs(r[2])) for r in F)
check(worst < 1e-9 * face, "lake at rest: |F| <= %.2e N (one face: %.1f N)" % (worst, face))
_, G = table("lake/gauges.csv")
drift = max(abs(v - h) for r in G for v in r[1:])
check(drift < 1e-12, "lake at rest: depth drift %.2e m" % drift)
_, F = table("wall/forces.csv")
expect = -0.5 * rho * g * h * h * 0.15
fx, fy = F[-1][1], F[-1][2]
check(abs(fy - expect) < 1e-9 * abs(expect), "box on the side wall: Fy %.9g N, rho g h^2/2 x 0.15 m = %.9g N" % (fy, expect))
check(abs(fx) < 1e-9 * abs(expect), "box on the side wall: Fx %.2e N" % fx)
# moments about the box's base centre (0.5805, 0.2015, 0): the face's pressure acts at h/3,
# the middle of the wetted face x = 0.5 ... 0.65 (3 cells)
mx, mz = F[-1][4], F[-1][6]
check(abs(mx - (-h / 3 * expect)) < 1e-9 * abs(h / 3 * expect),
      "box on the side wall: Mx %.9g N m = -(h/3) Fy = %.9g" % (mx, -h / 3 * expect))
check(abs(mz - (0.575 - 0.5805) * expect) < 1e-8 * abs(h / 3 * expect),
      "box on the side wall: Mz %.9g N m = (x_face - x_c) Fy = %.9g" % (mz, (0.575 - 0.5805) * expect))
_, F = table("bore/forces.csv")
peak = max(r[1] for r in F)
first = next((r[0] for r in F if r[1] > 1.0), None)
sym = max(abs(r[2]) for r in F)
# Stoker's plateau h2 for d0 = 0.2 m on h0 = 0.05 m (bisection on the fan relation); the
# bore reflected from the face stands higher than h2, so Fx must exceed the hydrostatic
# difference of h2 and h0 over the 0.4 m face, and it first arrives after the bore's
# travel time to x = 0.5 m
d0, h0 = 0.2, 0.05
def fan(h2):
    U = (g * h2 * (h2 + h0) / (2 * h0)) ** 0.5
    return U * (1 - h0 / h2) + 2 * (g * h2) ** 0.5 - 2 * (g * d0) ** 0.5
lo, hi = h0 * (1 + 1e-9), d0
for _ in range(100):
    mid = 0.5 * (lo + hi)
    lo, hi = (mid, hi) if fan(mid) < 0 else (lo, mid)
h2 = 0.5 * (lo + hi)
U = (g * h2 * (h2 + h0) / (2 * h0)) ** 0.5
least = 0.5 * rho * g * (h2 * h2 - h0 * h0) * 0.4
check(peak > least, "bore: Fx peak %.1f N > rho g (h2^2 - h0^2) / 2 x 0.4 m = %.1f N (h2 = %.4f m)" % (peak, least, h2))
check(first is not None and abs(first - 0.5 / U) < 0.1,
      "bore: first load at %s s, Stoker's bore reaches the face at %.3f s" % (first, 0.5 / U))
check(sym < 1e-9 * peak, "bore, centred box: |Fy| <= %.2e N (Fx peak %.1f N)" % (sym, peak))
sys.exit(1 if bad else 0)
PY
expect2() {
  local tag=$1 want=$2; shift 2
  "$exe" run basin.prm -o "bad_$tag" "$@" > "bad_$tag.log" 2>&1
  local rc=$?
  [ "$rc" -eq 2 ] && grep -q "$want" "bad_$tag.log" && echo "ok   $tag: exit 2, '$want'" ||
    fail "$tag: exit $rc (want 2, '$want'): $(tail -1 "bad_$tag.log")"
}
expect2 dim1   "need Dimension = 2"       -s "Dimension=1" -s "Structures/Offsets=0.5 0.3"
expect2 probes "pressure probes are SPH"  -s "Structures/Pressure probes=p: 0.5 0.5 0.05"
expect2 coarse "too coarse"               -s "SWE/Cell size=0.5"
printf '0 0\n0.1 0\n0.1 0.1\n0 0\n' > tri.xz
# a slab 0.03 m thick, 0.6 m long, turned 45 degrees in plan: cut to 5 cm cells its base is
# a staircase of cells that touch only at corners
$py - <<'PY'
import math
c, s = math.cos(math.pi / 4), math.sin(math.pi / 4)
base = [(0, 0), (0.6, 0), (0.6, 0.03), (0, 0.03)]
v = [(x * c - y * s, x * s + y * c, z) for z in (0, 0.3) for x, y in base]
f = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
open("slab.off", "w").write("OFF\n8 6 0\n" + "".join("%.9f %.9f %.9f\n" % p for p in v) +
                            "".join("4 %d %d %d %d\n" % q for q in f))
PY
expect2 pinch  "touch only at"            -s "Structures/Files=$w/slab.off" -s "Structures/Offsets=0.5 0.2 0"
expect2 gauge  "lies inside structure"    -s "Gauges/Positions=-1.0, 0.55"
expect2 poly   "unknown format"           -s "Structures/Files=$w/tri.xz" -s "Structures/Offsets=0.5 0.3 0"
exit $((fails > 0))
