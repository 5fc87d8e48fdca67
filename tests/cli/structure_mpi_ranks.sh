#!/usr/bin/env bash
# Structure loads on 1 and 3 MPI ranks (3 oversubscribed on 2 cores): a block
# on the bed of the tiny dam break, hit by the surge. forces.csv and
# pressures.csv are bitwise the same (ExactSum of the per-particle forces),
# with the no-slip and the log-law wall condition (also with the
# mixing-length outer layer, 2D and 3D); the block takes a
# downstream push once the surge arrives; stop + resume gives the same files.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1
mpi() { local np=$1; shift; mpirun --oversubscribe --allow-run-as-root -np "$np" "$exe" "$@"; }
cp "$src/tests/cli/tiny_sph.prm" tiny.prm
block=( -s "Structures/Files=$src/meshes/square_0.1.xz" -s "Structures/Names=block"
        -s "Structures/Offsets=0.5 0" -s "Structures/Pressure probes=front: 0.5 0.02; top: 0.55 0.1"
        -s "Output/Field interval=0" -s "Gauges/Velocity profile interval=0" )
# mixing-length: the log-law wall with the outer layer (its distances travel in the halos)
for wc in no-slip log-law mixing-length; do
  walls=( -s "SPH/Wall condition=$wc" )
  [ $wc = mixing-length ] && walls=( -s "SPH/Wall condition=log-law" -s "SPH/Outer layer model=mixing-length" )
  for np in 1 3; do
    mpi $np run tiny.prm -o ${wc}_$np "${block[@]}" "${walls[@]}" > ${wc}_$np.log 2>&1 \
      || { rc=$?; cat ${wc}_$np.log; fail "$wc np $np exit $rc"; }
  done
  for f in forces.csv pressures.csv gauges.csv; do
    cmp -s ${wc}_1/$f ${wc}_3/$f || fail "$wc: $f differs between 1 and 3 ranks"
  done
  /usr/bin/python3 - ${wc}_1 <<'PY' || fail "$wc: loads"
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(d + "/forces.csv")))
assert len(rows) > 50, len(rows)
fx = [float(r["block.Fx"]) for r in rows]
t = [float(r["t"]) for r in rows]
assert all(abs(f) < 1e-9 for f, tt in zip(fx, t) if tt < 0.1), "load before the surge arrives"
peak = max(fx)
assert peak > 1.0, "no downstream push on the block: max Fx = %g N/m" % peak
p = [float(r["front"]) for r in csv.DictReader(open(d + "/pressures.csv"))]
assert max(p) > 100, max(p)
s = json.load(open(d + "/summary.json"))["structures"]["block"]
assert s["peak_Fx"] == peak, (s["peak_Fx"], peak)
assert abs(s["peak_Fx_filtered"]) <= abs(s["peak_Fx"]) + 1e-12
print("%s: peak Fx %.2f N/m at t = %.2f s (filtered %.2f at %.2f), front probe max %.0f Pa"
      % (d, peak, s["t_peak_Fx"], s["peak_Fx_filtered"], s["t_peak_Fx_filtered"], max(p)))
PY
done
# 3D: a 4 cm cube on the bed (OFF), log-law walls, 1 and 3 ranks bitwise, with moments
printf 'OFF\n8 6 0\n0 0 0\n0.04 0 0\n0.04 0.04 0\n0 0.04 0\n0 0 0.04\n0.04 0 0.04\n0.04 0.04 0.04\n0 0.04 0.04\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n' > cube.off
d3=( -s Dimension=3 -s "End time=0.15" -s "Dam break/Channel width=0.1" -s "SPH/Particle spacing=0.02"
     -s "Output/Field interval=0" -s "Gauges/Velocity profile interval=0" -s "Structures/Files=$w/cube.off"
     -s "Structures/Offsets=0.06 0.02 0" -s "Structures/Pressure probes=f: 0.06 0.04 0.02"
     -s "SPH/Wall condition=log-law" )
for np in 1 3; do
  mpi $np run tiny.prm -o d3_$np "${d3[@]}" > d3_$np.log 2>&1 || { rc=$?; cat d3_$np.log; fail "3D np $np exit $rc"; }
  mpi $np run tiny.prm -o d3ml_$np "${d3[@]}" -s "SPH/Outer layer model=mixing-length" > d3ml_$np.log 2>&1 \
    || { rc=$?; cat d3ml_$np.log; fail "3D mixing-length np $np exit $rc"; }
done
for f in forces.csv pressures.csv; do
  cmp -s d3_1/$f d3_3/$f || fail "3D: $f differs between 1 and 3 ranks"
  cmp -s d3ml_1/$f d3ml_3/$f || fail "3D mixing-length: $f differs between 1 and 3 ranks"
done
/usr/bin/python3 - d3_1/forces.csv <<'PY' || fail "3D loads"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert list(rows[0]) == ["t"] + ["cube." + c for c in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]], list(rows[0])
fx = max(float(r["cube.Fx"]) for r in rows); my = max(abs(float(r["cube.My"])) for r in rows)
assert fx > 0.05 and my > 0, (fx, my)
print("3D: peak Fx %.3f N, max |My| %.2e N m" % (fx, my))
PY
mpi 3 run tiny.prm -o stopped "${block[@]}" --stop-after 200 > stopped.log 2>&1; rc=$?
[ $rc -eq 130 ] || fail "stop exit $rc (want 130)"
mpi 1 run --resume stopped/checkpoint > resumed.log 2>&1 || fail "resume exit $?"
for f in forces.csv pressures.csv; do cmp -s no-slip_1/$f stopped/$f || fail "resumed $f differs"; done
cmp -s <(/usr/bin/python3 -c "import json;print(json.load(open('no-slip_1/summary.json'))['structures'])") \
       <(/usr/bin/python3 -c "import json;print(json.load(open('stopped/summary.json'))['structures'])") \
  || fail "resumed summary structures differ"
echo "$fails failures"
[ $fails -eq 0 ]
