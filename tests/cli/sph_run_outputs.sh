#!/usr/bin/env bash
# A small SPH run writes every output file (docs/user_guide.md, Output directory); the XDMF is valid and points
# at the HDF5 datasets; stop + --resume and SIGKILL + --resume end bitwise
# identical to the uninterrupted run; a numerical failure exits 3 and keeps
# the checkpoint.
set -u
exe=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
cd "$w"
fails=0
fail() { echo "FAIL $*"; fails=$((fails+1)); }
source "$src/tests/tools/run_control.sh"
cp "$src/tests/cli/tiny_sph.prm" tiny.prm
"$exe" run tiny.prm -o full > full.log 2>&1 || fail "run exit $?"
for f in run.prm log.txt gauges.csv front.csv summary.json profile.csv velocity_A.csv \
         fields/particles.xmf fields/particles_000000.h5 checkpoint/state.bin; do
  [ -s "full/$f" ] || fail "missing $f"
done
head -1 full/gauges.csv | grep -qx "t,A,B,C" || fail "gauges.csv header"
head -1 full/front.csv | grep -qx "t,x_front" || fail "front.csv header"
head -1 full/velocity_A.csv | grep -qx "t,z,u" || fail "velocity header"
head -1 full/profile.csv | grep -qx "x,h" || fail "profile header"
/usr/bin/python3 - full/summary.json <<'PY' || fail "summary.json keys"
import json, sys
s = json.load(open(sys.argv[1]))
for k in ["mode", "dimension", "mpi_ranks", "end_time", "particles", "cells", "steps",
          "wall_seconds", "particle_steps_per_second", "interactions_per_second",
          "arrival_times", "front_celerity", "mass", "version"]:
    assert k in s, k
assert s["particles"] == 500 and s["steps"] > 100
assert set(s["arrival_times"]) == {"A", "B", "C"} and s["arrival_times"]["A"] > 0
assert abs(s["mass"]["final"] + s["mass"]["outflow"] - s["mass"]["initial"]) < 1e-12 * s["mass"]["initial"]
assert s["particle_steps_per_second"] > 0
PY
/usr/bin/python3 "$src/tests/tools/check_xdmf.py" full/fields/particles.xmf || fail "xdmf"
if command -v xmllint > /dev/null; then xmllint --noout full/fields/particles.xmf || fail "xml"; fi

# stop after 300 steps (as on SIGTERM), then resume: bitwise identical files
"$exe" run tiny.prm -o part --stop-after 300 > part.log 2>&1; rc=$?
[ $rc -eq 130 ] || fail "stop exit $rc (want 130)"
"$exe" run --resume part/checkpoint > resume.log 2>&1 || fail "resume exit $?"
for f in gauges.csv front.csv profile.csv velocity_A.csv velocity_B.csv velocity_C.csv; do
  cmp -s "full/$f" "part/$f" || fail "resumed $f differs from the uninterrupted run"
done

# SIGKILL once a periodic checkpoint exists (wait_checkpoint: a state.bin newer
# than the one of t = 0, the run still going), then resume. The kill must land
# before the end: a run that wrote summary.json resumed nothing.
"$exe" run tiny.prm -o killed -s "Output/Checkpoint interval=0.1" > killed.log 2>&1 &
pid=$!
if wait_checkpoint $pid killed; then
  kill_run $pid
  if [ -f killed/summary.json ]; then
    fail "the run ended before it was killed (nothing to resume)"
  else
    "$exe" run --resume killed/checkpoint > killed_resume.log 2>&1 ||
      fail "resume after SIGKILL exit $?"
    for f in gauges.csv front.csv velocity_A.csv; do
      cmp -s "full/$f" "killed/$f" || { fail "after SIGKILL + resume $f differs"; explain_diff "full/$f" "killed/$f"; }
    done
  fi
else
  wait $pid; fail "no periodic checkpoint while the run went on"
fi

# numerical failure: exit 3, message with step and time, checkpoint kept
"$exe" run tiny.prm -o failed -s "SPH/Gravity=1000" > failed.log 2>&1; rc=$?
[ $rc -eq 3 ] || fail "numerical failure exit $rc (want 3)"
grep -q "at step [0-9]*, t = " failed.log || fail "failure message lacks step/time"
[ -s failed/checkpoint/state.bin ] || fail "checkpoint not kept after failure"
echo "$fails failures"
[ $fails -eq 0 ]
