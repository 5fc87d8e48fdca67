#!/usr/bin/env bash
# Structures in a 3D tank at rest: the load on a submerged 0.1 m cube (OFF
# file) equals the hydrostatic pressure integrated over its faces,
# Fz = rho g V (buoyancy), Fx = Fy = 0 and the moment about the base centre
# 0, within 2 % (time mean over t in [0.3, 0.6] s); face probes within 2 %;
# the cube rotated by 30 degrees about y: the same buoyancy within 3 %.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=2
cp "$src/tests/cli/structure_tank_3d.prm" tank.prm
"$exe" run tank.prm -o cube -s "Structures/Files=$src/meshes/cube_0.1.off" > cube.log 2>&1 \
  || { rc=$?; cat cube.log; fail "cube run exit $rc"; }
"$exe" run tank.prm -o rotated -s "Structures/Files=$src/meshes/cube_0.1_rotated30.off" \
  -s "Structures/Pressure probes=" > rotated.log 2>&1 || { rc=$?; cat rotated.log; fail "rotated cube run exit $rc"; }
head -1 cube/forces.csv | grep -qx "t,cube.Fx,cube.Fy,cube.Fz,cube.Mx,cube.My,cube.Mz" || fail "forces.csv header"
/usr/bin/python3 - <<'PY' || fail "hydrostatic loads 3D"
import csv
rho, g, h = 1000.0, 9.81, 0.24
def mean_after(path, t0, cols):
    rows = [r for r in csv.DictReader(open(path)) if float(r["t"]) >= t0]
    return [sum(float(r[c]) for r in rows) / len(rows) for c in cols]
Fx, Fy, Fz, Mx, My, Mz = mean_after("cube/forces.csv", 0.3, ["cube." + c for c in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]])
Fz_exact = rho * g * 0.1 ** 3
ez = (Fz - Fz_exact) / Fz_exact
print("cube: F = (%.2e, %.2e, %.4f) N, exact Fz = %.4f N: error %.2f %%; M = (%.1e, %.1e, %.1e) N m"
      % (Fx, Fy, Fz, Fz_exact, 100 * ez, Mx, My, Mz))
assert abs(ez) < 0.02, ez
assert abs(Fx) < 0.02 * Fz_exact and abs(Fy) < 0.02 * Fz_exact, (Fx, Fy)
for M in (Mx, My, Mz):
    assert abs(M) < 0.02 * Fz_exact * 0.05, M
Fx, Fy, Fz, Mx, My, Mz = mean_after("rotated/forces.csv", 0.3, ["cube." + c for c in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]])
er = (Fz - Fz_exact) / Fz_exact
print("cube rotated 30 deg about y: F = (%.2e, %.2e, %.4f) N: error %.2f %% against rho g V; M = (%.1e, %.1e, %.1e) N m"
      % (Fx, Fy, Fz, 100 * er, Mx, My, Mz))
assert abs(er) < 0.03, er   # 5 particles across: the staircase of the slanted faces
assert abs(Fx) < 0.02 * Fz_exact and abs(Fy) < 0.02 * Fz_exact, (Fx, Fy)
for M in (Mx, My, Mz):
    assert abs(M) < 0.02 * Fz_exact * 0.05, M
want = {"top": rho * g * (h - 0.16), "bottom": rho * g * (h - 0.06), "low_side": rho * g * (h - 0.07)}
got = dict(zip(want, mean_after("cube/pressures.csv", 0.3, list(want))))
for k in want:
    e = (got[k] - want[k]) / want[k]
    print("probe %-6s p = %8.2f Pa, rho g (h - z) = %8.2f Pa: %+.2f %%" % (k, got[k], want[k], 100 * e))
    assert abs(e) < 0.02, (k, e)
PY
echo "$fails failures"
[ $fails -eq 0 ]
