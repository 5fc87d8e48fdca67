#!/usr/bin/env bash
# SPH on 1, 2 and 3 MPI ranks (3 oversubscribed on 2 cores):
#  - gauges, front, profile and velocity profiles are bitwise identical;
#  - stop + --resume on the same and on another rank count, and SIGKILL +
#    --resume, end bitwise identical to the uninterrupted run;
#  - the summary and log report ranks, load imbalance, halo and stage times;
#  - a numerical failure on 2 ranks exits 3; a corrupt or missing
#    checkpoint exits 2 with a message.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1
mpi() { local np=$1; shift; mpirun --oversubscribe --allow-run-as-root -np "$np" "$exe" "$@"; }
source "$src/tests/tools/run_control.sh"
cp "$src/tests/cli/tiny_sph.prm" tiny.prm
files="gauges.csv front.csv profile.csv velocity_A.csv velocity_B.csv velocity_C.csv"
for np in 1 2 3; do
  mpi $np run tiny.prm -o np$np > np$np.log 2>&1 || fail "np $np run exit $?"
done
for np in 2 3; do
  for f in $files; do cmp -s "np1/$f" "np$np/$f" || fail "np $np: $f differs from 1 rank"; done
done
[ $(wc -l < np1/gauges.csv) -gt 40 ] || fail "too few gauge rows"
/usr/bin/python3 - np3/summary.json <<'PY' || fail "np3 summary.json"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["mpi_ranks"] == 3, s["mpi_ranks"]
st = s["solver"]
li = st["load_imbalance"]
assert 1.0 <= li["max"] < 1.5 and li["history_build_predicted_measured_repartitioned"], li
for k in ["neighbour_search", "balance", "exchange", "fluid", "wall", "output"]:
    assert k in st["stage_seconds"], k
assert st["halo"]["bytes_per_step"] > 0 and st["halo"]["migrated_particles"] > 0
m = s["mass"]
assert abs(m["final"] + m["outflow"] - m["initial"]) < 1e-12 * m["initial"], m
print("np3: load imbalance max %.3f mean %.3f, %d repartitions, halo %.0f B/step" % (
    li["max"], li["mean"], li["repartitions"], st["halo"]["bytes_per_step"]))
PY
/usr/bin/python3 - np1/summary.json np2/summary.json np3/summary.json <<'PY' || fail "mass not identical across rank counts"
import json, sys
m = [json.load(open(f))["mass"] for f in sys.argv[1:]]
assert m[0] == m[1] == m[2], m
assert abs(m[0]["relative_imbalance"]) <= 2.3e-16, m[0]
PY
grep -q "load_imbalance:" np3/log.txt || fail "log.txt lacks the load imbalance"
# logs a user can read: mpirun's output redirected to a file has no carriage
# returns and no balance history (log.txt keeps it); on a terminal (script(1)
# gives mpirun one) the progress line is rewritten in place
grep -q $'\r' np3.log && fail "redirected mpirun output contains carriage returns"
grep -q "history" np3.log && fail "the terminal report carries the load-balance history"
grep -q "load_imbalance history" np3/log.txt || fail "log.txt lacks the load-balance history"
script -qec "OMP_NUM_THREADS=1 mpirun --oversubscribe --allow-run-as-root -np 2 $exe run tiny.prm -o tty" /dev/null > tty.out 2>&1
grep -q $'t = [0-9.]* s.*\r' tty.out || grep -q $'\rt = ' tty.out || fail "on a terminal the progress line is not rewritten in place"
grep -q "MPI ranks 3" np3/log.txt || fail "log.txt lacks the rank count"
/usr/bin/python3 "$src/tests/tools/check_xdmf.py" np3/fields/particles.xmf || fail "np3 xdmf"
ls np3/fields/*.h5 | grep -qv particles_0 && fail "one HDF5 file per snapshot expected"

# 3D: 1 and 3 ranks, bitwise the same gauges and front
three_d=( -s Dimension=3 -s "End time=0.1" -s "Dam break/Channel width=0.1" -s "SPH/Particle spacing=0.02" -s "Output/Field interval=0" )
mpi 1 run tiny.prm -o d3_1 "${three_d[@]}" > d3_1.log 2>&1 || fail "3D np 1 exit $?"
mpi 3 run tiny.prm -o d3_3 "${three_d[@]}" > d3_3.log 2>&1 || fail "3D np 3 exit $?"
for f in gauges.csv front.csv; do cmp -s "d3_1/$f" "d3_3/$f" || fail "3D np 3: $f differs"; done

# stop, then resume on the same (2 -> 2) and on other rank counts (2 -> 3, 3 -> 1)
for pair in "2 2" "2 3" "3 1"; do
  set -- $pair
  d=stop_$1_$2
  mpi $1 run tiny.prm -o $d --stop-after 250 > $d.log 2>&1; rc=$?
  [ $rc -eq 130 ] || fail "$d: stop exit $rc (want 130)"
  mpi $2 run --resume $d/checkpoint > $d.resume.log 2>&1 || fail "$d: resume exit $?"
  for f in $files; do cmp -s "np1/$f" "$d/$f" || fail "$d: resumed $f differs"; done
done

# SIGKILL on 2 ranks once a periodic checkpoint exists, resume on 2
mpirun --oversubscribe --allow-run-as-root -np 2 "$exe" run tiny.prm -o killed -s "Output/Checkpoint interval=0.2" > killed.log 2>&1 &
pid=$!
wait_checkpoint $pid killed || fail "SIGKILL: no periodic checkpoint while the run was going"
kill_run $pid
[ ! -f killed/summary.json ] || fail "SIGKILL: the run ended before the kill (nothing to resume)"
mpi 2 run --resume killed/checkpoint > killed_resume.log 2>&1 || fail "resume after SIGKILL exit $?"
for f in $files; do
  cmp -s "np1/$f" "killed/$f" || { fail "after SIGKILL + resume $f differs"; explain_diff "np1/$f" "killed/$f"; }
done

# SIGTERM to mpirun: forwarded, every rank joins the checkpoint, log says so;
# the run then resumes (here on 3 ranks) and carries on from where it stopped
mpirun --oversubscribe --allow-run-as-root -np 2 "$exe" run tiny.prm -o term -s "End time=30" \
  -s "Output/Checkpoint interval=0.5" > term.log 2>&1 &
pid=$!   # mpirun itself (a shell function in the background would not forward the signal)
wait_checkpoint $pid term || fail "SIGTERM: the run ended before the signal"
kill -TERM $pid; wait $pid
grep -q "interrupted at t = " term/log.txt || fail "SIGTERM: no 'interrupted' line in log.txt"
t_stop=$(sed -n 's/.*interrupted at t = \([0-9.]*\) s.*/\1/p' term/log.txt | tail -1)
rows=$(wc -l < term/gauges.csv)
if [ -n "$t_stop" ]; then
  t_end=$(/usr/bin/python3 -c "print($t_stop + 0.2)")
  mpi 3 run --resume term/checkpoint -s "End time=$t_end" > term_resume.log 2>&1 || fail "resume after SIGTERM exit $?"
  [ $(wc -l < term/gauges.csv) -gt "$rows" ] || fail "resume after SIGTERM wrote no rows"
fi

# open boundaries: particles born at the inlet and removed at the outlet, with
# the inflow reversing (reverse flow through both buffers): 1, 2, 3 ranks
# bitwise, stop + resume 2 -> 3 and SIGKILL + resume 3 -> 1 bitwise
cp "$src/tests/cli/open_channel.prm" oc.prm
printf 't,velocity\n0,0.4\n0.3,0.4\n0.6,-0.4\n' > reverse.csv
ob=( -s "End time=0.8" -s "Inflow/Hydrograph file=$w/reverse.csv" -s "Outflow/Reference velocity=0.4" )
obfiles="gauges.csv discharge.csv mass.csv front.csv profile.csv"
for np in 1 2 3; do
  mpi $np run oc.prm -o ob$np "${ob[@]}" > ob$np.log 2>&1 || fail "open boundaries np $np exit $?"
done
for np in 2 3; do
  for f in $obfiles; do cmp -s "ob1/$f" "ob$np/$f" || fail "open boundaries np $np: $f differs from 1 rank"; done
done
/usr/bin/python3 - ob1/summary.json ob3/summary.json <<'PY' || fail "open boundaries: summary"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert a["mass"] == b["mass"], (a["mass"], b["mass"])
m = a["mass"]
assert m["inflow"] != 0 and m["outflow"] != 0, m
assert abs(m["final"] - (m["initial"] + m["inflow"] - m["outflow"])) <= 1e-12 * m["initial"], m
assert a["sizes"]["particles_created"] > 100 and a["sizes"]["particles_created"] == b["sizes"]["particles_created"]
print("open boundaries: %d particles created, inflow %.3f kg/m, outflow %.3f kg/m, identical on 1 and 3 ranks"
      % (a["sizes"]["particles_created"], m["inflow"], m["outflow"]))
PY
# 3D: an inlet across the width, 1 and 3 ranks bitwise
ob3=( -s Dimension=3 -s "Dam break/Channel width=0.1" -s "SPH/Particle spacing=0.02" -s "End time=0.25"
      -s "Inflow/Velocity=0.3" -s "Outflow/Reference velocity=0.3" )
mpi 1 run oc.prm -o ob3d_1 "${ob3[@]}" > ob3d_1.log 2>&1 || fail "open boundaries 3D np 1 exit $?"
mpi 3 run oc.prm -o ob3d_3 "${ob3[@]}" > ob3d_3.log 2>&1 || fail "open boundaries 3D np 3 exit $?"
for f in gauges.csv discharge.csv mass.csv front.csv; do
  cmp -s "ob3d_1/$f" "ob3d_3/$f" || fail "open boundaries 3D np 3: $f differs"
done
grep -q '"particles_created": [1-9]' ob3d_3/summary.json || fail "open boundaries 3D: no births"
mpi 2 run oc.prm -o obstop "${ob[@]}" --stop-after 700 > obstop.log 2>&1; rc=$?
[ $rc -eq 130 ] || fail "open boundaries: stop exit $rc (want 130)"
mpi 3 run --resume obstop/checkpoint > obstop.resume.log 2>&1 || fail "open boundaries: resume exit $?"
for f in $obfiles; do cmp -s "ob1/$f" "obstop/$f" || fail "open boundaries 2 -> 3: resumed $f differs"; done
mpirun --oversubscribe --allow-run-as-root -np 3 "$exe" run oc.prm -o obkill "${ob[@]}" -s "Output/Checkpoint interval=0.3" > obkill.log 2>&1 &
pid=$!
wait_checkpoint $pid obkill || fail "open boundaries: no periodic checkpoint while the run was going"
kill_run $pid
[ -f obkill/checkpoint/state.bin ] || fail "open boundaries: no checkpoint before SIGKILL"
[ ! -f obkill/summary.json ] || fail "open boundaries: the run ended before SIGKILL (nothing to resume)"
mpi 1 run --resume obkill/checkpoint > obkill_resume.log 2>&1 || fail "open boundaries: resume after SIGKILL exit $?"
for f in $obfiles; do cmp -s "ob1/$f" "obkill/$f" || fail "open boundaries SIGKILL 3 -> 1: $f differs"; done

# numerical failure on 2 ranks: exit 3, checkpoint kept
mpi 2 run tiny.prm -o failed -s "SPH/Gravity=1000" > failed.log 2>&1; rc=$?
[ $rc -eq 3 ] || fail "numerical failure exit $rc (want 3)"
[ -s failed/checkpoint/state.bin ] || fail "checkpoint not kept after failure"

# corrupt and missing checkpoints: exit 2 with a message
cp -r np2 corrupt
head -c 5000 np2/checkpoint/state.bin > corrupt/checkpoint/state.bin
mpi 2 run --resume corrupt/checkpoint > corrupt.log 2>&1; rc=$?
[ $rc -eq 2 ] || fail "corrupt checkpoint exit $rc (want 2)"
grep -q "corrupt" corrupt.log || fail "corrupt checkpoint message"
mpi 2 run --resume nowhere/checkpoint > missing.log 2>&1; rc=$?
[ $rc -eq 2 ] || fail "missing run directory exit $rc (want 2)"
grep -q "not a tsunamix output directory" missing.log || fail "missing run directory message"
cp -r np2 lost && rm lost/checkpoint/state.bin
mpi 2 run --resume lost/checkpoint > lost.log 2>&1; rc=$?
[ $rc -eq 2 ] || fail "missing checkpoint exit $rc (want 2)"
grep -q "no checkpoint" lost.log || fail "missing checkpoint message"
echo "$fails failures"
[ $fails -eq 0 ]
