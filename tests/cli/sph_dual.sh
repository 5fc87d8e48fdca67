#!/usr/bin/env bash
# SPH/Time integrator = dual (dual time stepping, docs/theory.md):
#  - a dam break onto a block with the log-law wall: gauges, front, forces
#    and pressures bitwise the same on 1 and 3 ranks, and after a stop on 2
#    ranks and a resume on 3 (the advection clock, the held slow terms and
#    loads travel in the checkpoint); the summary counts the advection and
#    acoustic steps, several acoustic steps per advection step;
#  - against the Verlet leapfrog on the same dam break (no-slip): the gauge
#    depths within 4 % of d0 RMS, the first arrivals within 3 %;
#  - a tank at rest with a submerged block: the load is the buoyancy within
#    2 %, as with the leapfrog (structure_hydrostatic.sh);
#  - open boundaries (particles born mid advection step): 1 and 3 ranks bitwise.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1
mpi() { local np=$1; shift; mpirun --oversubscribe --allow-run-as-root -np "$np" "$exe" "$@"; }
cp "$src/tests/cli/tiny_sph.prm" tiny.prm
dual=( -s "SPH/Time integrator=dual" )
block=( -s "Structures/Files=$src/meshes/square_0.1.xz" -s "Structures/Names=block"
        -s "Structures/Offsets=0.5 0" -s "Structures/Pressure probes=front: 0.5 0.02; top: 0.55 0.1"
        -s "Output/Field interval=0" -s "SPH/Wall condition=log-law" )
files="gauges.csv front.csv profile.csv forces.csv pressures.csv velocity_A.csv"
for np in 1 3; do
  mpi $np run tiny.prm -o np$np "${dual[@]}" "${block[@]}" > np$np.log 2>&1 \
    || { rc=$?; cat np$np.log; fail "dual np $np exit $rc"; }
done
for f in $files; do cmp -s np1/$f np3/$f || fail "dual: $f differs between 1 and 3 ranks"; done
mpi 2 run tiny.prm -o stop "${dual[@]}" "${block[@]}" --stop-after 250 > stop.log 2>&1; rc=$?
[ $rc -eq 130 ] || fail "dual: stop exit $rc (want 130)"
mpi 3 run --resume stop/checkpoint > resume.log 2>&1 || { cat resume.log; fail "dual: resume exit $?"; }
for f in $files; do cmp -s np1/$f stop/$f || fail "dual: stop on 2 + resume on 3: $f differs"; done
/usr/bin/python3 - np1/summary.json np3/summary.json <<'PY' || fail "dual: summary"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert a["mass"] == b["mass"], (a["mass"], b["mass"])
s = a["solver"]
assert s["time_integrator"] == "dual", s["time_integrator"]
d = s["dual_time_stepping"]
assert d["acoustic_steps"] == a["steps"], (d, a["steps"])
assert d["advection_steps"] > 10 and d["acoustic_per_advection"] > 3, d
assert a["structures"]["block"]["peak_Fx"] > 1.0, a["structures"]["block"]
print("dual: %d acoustic steps, %d advection steps (%.1f per advection step); peak Fx %.2f N/m"
      % (d["acoustic_steps"], d["advection_steps"], d["acoustic_per_advection"],
         a["structures"]["block"]["peak_Fx"]))
PY

# against the leapfrog
"$exe" run tiny.prm -o verlet -s "Output/Field interval=0" > verlet.log 2>&1 || fail "verlet exit $?"
"$exe" run tiny.prm -o dual "${dual[@]}" -s "Output/Field interval=0" > dual.log 2>&1 || fail "dual exit $?"
/usr/bin/python3 - <<'PY' || fail "dual against verlet"
import csv, json, math
d0 = 0.1
def gauges(d):
    return list(csv.DictReader(open(d + "/gauges.csv")))
a, b = gauges("verlet"), gauges("dual")
n = min(len(a), len(b))
assert n > 40, n
for g in ["A", "B", "C"]:
    e = math.sqrt(sum((float(a[k][g]) - float(b[k][g])) ** 2 for k in range(n)) / n)
    print("gauge %s: depth RMS difference %.2f %% of d0" % (g, 100 * e / d0))
    assert e < 0.04 * d0, (g, e)
ta = json.load(open("verlet/summary.json"))["arrival_times"]
tb = json.load(open("dual/summary.json"))["arrival_times"]
for g in ta:
    if ta[g] is None:
        continue
    assert tb[g] is not None, g
    print("arrival %s: verlet %.4f s, dual %.4f s (%+.2f %%)" % (g, ta[g], tb[g], 100 * (tb[g] - ta[g]) / ta[g]))
    assert abs(tb[g] - ta[g]) < 0.03 * ta[g], (g, ta[g], tb[g])
PY

# a tank at rest: the buoyancy of a submerged block
cp "$src/tests/cli/structure_tank.prm" tank.prm
OMP_NUM_THREADS=2 "$exe" run tank.prm -o tank "${dual[@]}" -s "Structures/Files=$src/meshes/square_0.1.xz" \
  -s "Structures/Pressure probes=" > tank.log 2>&1 || { rc=$?; cat tank.log; fail "tank exit $rc"; }
/usr/bin/python3 - <<'PY' || fail "dual: hydrostatic load"
import csv
rows = [r for r in csv.DictReader(open("tank/forces.csv")) if float(r["t"]) >= 0.5]
Fz = sum(float(r["block.Fz"]) for r in rows) / len(rows)
Fx = sum(float(r["block.Fx"]) for r in rows) / len(rows)
exact = 1000.0 * 9.81 * 0.1 * 0.1
print("dual, tank at rest: Fz %.4f N/m against rho g A %.4f N/m (%+.2f %%), Fx %.4f N/m"
      % (Fz, exact, 100 * (Fz - exact) / exact, Fx))
assert abs(Fz - exact) < 0.02 * exact and abs(Fx) < 0.02 * exact, (Fz, Fx)
PY

# open boundaries: births between advection steps
cp "$src/tests/cli/open_channel.prm" oc.prm
for np in 1 3; do
  mpi $np run oc.prm -o ob$np "${dual[@]}" -s "End time=0.5" -s "Inflow/Velocity=0.4" \
    -s "Outflow/Reference velocity=0.4" > ob$np.log 2>&1 \
    || { rc=$?; cat ob$np.log; fail "dual open boundaries np $np exit $rc"; }
done
for f in gauges.csv discharge.csv mass.csv; do
  cmp -s ob1/$f ob3/$f || fail "dual open boundaries: $f differs between 1 and 3 ranks"
done
/usr/bin/python3 - ob1/summary.json <<'PY' || fail "dual open boundaries: ledger"
import json, sys
s = json.load(open(sys.argv[1]))
m = s["mass"]
assert s["sizes"]["particles_created"] > 0, s["sizes"]
assert abs(m["final"] - (m["initial"] + m["inflow"] - m["outflow"])) <= 1e-12 * m["initial"], m
print("dual open boundaries: %d particles created, ledger closed" % s["sizes"]["particles_created"])
PY
echo "$fails failures"
[ $fails -eq 0 ]
