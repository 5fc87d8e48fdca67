#!/usr/bin/env bash
# Periodic channel (cases/periodic_channel): the case runs and writes its
# velocity profile, depth is seen across the seam, 3D runs, and what is not
# supported (2 MPI ranks, a period shorter than two list radii) exits 2.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
film=$src/cases/periodic_channel/laminar_film.prm
flow=$src/cases/periodic_channel/uniform_flow.prm
expect2() { # name, pattern, command...
  local name=$1 pattern=$2; shift 2
  "$@" > out.txt 2>&1; local rc=$?
  [ $rc -eq 2 ] || { fail "$name: exit $rc (want 2)"; cat out.txt; return; }
  grep -q -- "$pattern" out.txt || { fail "$name: message lacks '$pattern'"; cat out.txt; return; }
  echo "ok   $name: $(head -c 300 out.txt | tr '\n' ' ')"
}

"$exe" run "$film" -o film -s "End time=0.3" > film.log 2>&1 || { fail "film run"; tail film.log; }
python3 - <<'PY' || fail "film outputs"
import csv, math
rows = [r for r in csv.DictReader(open("film/velocity_MID.csv"))]
last = max(float(r["t"]) for r in rows)
prof = [(float(r["z"]), float(r["u"])) for r in rows if float(r["t"]) == last]
assert len(prof) >= 15, prof
G = 9.81 * math.sin(math.atan(0.1)); h = 0.1; nu = 0.05
umax = G * h * h / (2 * nu)
def exact(z, t):  # start-up from rest: steady film minus its decaying modes
    u = G * (h * z - z * z / 2) / nu
    for n in range(1, 200):
        lam = (2 * n - 1) * math.pi / 2
        u -= 2 * G * h * h / (nu * lam**3) * math.sin(lam * z / h) * math.exp(-lam * lam * nu * t / (h * h))
    return u
# the gauge's profile: Shepard interpolation of the fluid, biased within l of
# the wall (a one-sided kernel: +6 % of u_max at z = dx/2), so from z > l on
err = max(abs(u - exact(z, last)) for z, u in prof if z > 0.0105)
print("film: velocity_MID.csv %d points at t = %g, max error %.2f %% of u_max" % (len(prof), last, 100 * err / umax))
assert err < 0.03 * umax, err
mass = [float(r["fluid"]) for r in csv.DictReader(open("film/mass.csv"))]
assert max(mass) == min(mass), "fluid mass changed"
q = [float(r["MID"]) for r in csv.DictReader(open("film/discharge.csv"))]
q_exact = sum(exact((k + 0.5) * h / 400, last) for k in range(400)) * h / 400
print("film: discharge %.5f m^2/s (exact %.5f)" % (q[-1], q_exact))
assert abs(q[-1] - q_exact) < 0.05 * q_exact, q[-1]
PY

"$exe" run "$flow" -o flow -s "End time=0.2" > flow.log 2>&1 || { fail "uniform flow run"; tail flow.log; }
python3 - <<'PY' || fail "depth across the seam"
import csv
rows = list(csv.DictReader(open("flow/gauges.csv")))
# gauge A at x = 0.01 m sees the water beyond x = 0 through the images
worst = max(abs(float(r["A"]) - float(r["B"])) for r in rows)
print("uniform flow: |h(A, at the seam) - h(B)| max = %.2e m" % worst)
assert worst < 0.02 * 0.1, worst
PY

"$exe" run "$flow" -o flow3d -s "Dimension=3" -s "Dam break/Channel width=0.1" \
  -s "Periodic channel/Length=0.12" -s "End time=0.03" -s "Gauges/Positions=0.01,0.06" \
  > flow3d.log 2>&1 || { fail "3D periodic run"; tail flow3d.log; }

expect2 "2 MPI ranks" "periodic x needs 1 MPI rank" \
  mpirun --oversubscribe --allow-run-as-root -np 2 "$exe" run "$flow" -o np2
[ -e np2 ] && fail "the refused MPI run created its output directory"
expect2 "structures in the periodic channel" "excludes Structures/Files" "$exe" run "$flow" -o pst \
  -s "Structures/Files=$src/meshes/square_0.1.xz" -s "Structures/Offsets=0.2 0.02"
expect2 "period too short" "Periodic channel/Length" "$exe" run "$flow" -o short \
  -s "Periodic channel/Length=0.05"
expect2 "bed slope in coupled mode" "SPH/Bed slope" "$exe" run "$flow" -o cpl \
  -s "Mode=coupled" -s "SPH/Bed slope=0.1"
exit $fails
