#!/usr/bin/env bash
# Coupled mode (SWE reservoir + SPH channel) on 1, 2 and 3 MPI ranks (3
# oversubscribed on 2 cores):
#  - gauges, discharge, mass ledger and front are bitwise identical;
#  - a run on 2 ranks killed (SIGKILL) after a periodic checkpoint and
#    resumed on 3 ranks ends bitwise identical to the uninterrupted run;
#  - the coupling ledger closes: the SPH's exactly, the SWE's to round-off;
#  - bad overlap geometry exits 2 naming the parameter or file and the fault.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1
mpi() { local np=$1; shift; mpirun --oversubscribe --allow-run-as-root --mca mpi_yield_when_idle 1 -np "$np" "$exe" "$@"; }
source "$src/tests/tools/run_control.sh"

case=( "$src/cases/multiscale/test1_dry_d040.prm" -s "Dam break/Reservoir length=5"
       -s "Dam break/Channel length=3" -s "End time=1.2" -s "Output/Field interval=0.6"
       -s "Gauges/Names=R,A,B,C" -s "Gauges/Positions=-2.5,-0.5,1.0,2.0" -s "Gauges/Output interval=0.005" )
files="gauges.csv discharge.csv mass.csv front.csv"
for np in 1 2 3; do
  mpi $np run "${case[@]}" -o np$np > np$np.log 2>&1 || { fail "np $np run exit $?"; tail -5 np$np.log; }
done
for np in 2 3; do
  for f in $files; do
    cmp -s "np1/$f" "np$np/$f" && echo "ok   $f bitwise on $np ranks" || fail "np $np: $f differs from 1 rank"
  done
done
[ $(wc -l < np1/gauges.csv) -gt 100 ] || fail "too few gauge rows"
ls np2/fields/particles.xmf np2/fields/swe.xdmf > /dev/null 2>&1 || fail "coupled fields: particles.xmf and swe.xdmf expected"
/usr/bin/python3 - np1/summary.json np3/summary.json <<'PY' || fail "coupling ledger"
import json, sys
for f in sys.argv[1:]:
    s = json.load(open(f)); c = s["coupling"]
    sph, swe, once = c["sph"], c["swe"], c["counted_once"]
    # the terms are exact sums; the residual is the rounding of final - (initial + in - out)
    ok = (s["mode"] == "coupled" and abs(sph["residual"]) <= 1e-15 * sph["final"]
          and abs(swe["residual"]) <= 1e-12 * swe["initial"]
          and sph["inlet_net_inflow"] > 0 and swe["interface_outflow"] > 0
          and abs(once["relative_imbalance"]) < 5e-3 and s["particles"] > 0 and s["cells"] > 0)
    print(("ok  " if ok else "FAIL"), f, "SPH residual %g, SWE residual %.2e, SWE->SPH %.2f, "
          "SPH got %.2f, counted-once imbalance %.2e" % (sph["residual"], swe["residual"],
          swe["interface_outflow"], sph["inlet_net_inflow"], once["relative_imbalance"]))
    if not ok: sys.exit(1)
PY
# SIGKILL on 2 ranks after a periodic checkpoint, resume on 3
mpi 2 run "${case[@]}" -o cut -s "Output/Checkpoint interval=1" > cut.log 2>&1 &
pid=$!
if wait_checkpoint $pid cut; then
  kill_run $pid
  [ ! -f cut/summary.json ] || fail "the run ended before it was killed"
  mpi 3 run --resume cut/checkpoint > resume.log 2>&1 || { fail "resume exit $?"; tail -5 resume.log; }
  # on a failure: where the files part (KEEP=1 keeps the runs and the checkpoint)
  for f in $files; do
    if cmp -s "np1/$f" "cut/$f"; then echo "ok   $f bitwise after SIGKILL on 2 ranks + resume on 3"
    else fail "$f differs after SIGKILL + resume"; explain_diff "np1/$f" "cut/$f"; fi
  done
else
  wait $pid; fail "no periodic checkpoint before the run ended"
fi

# bad overlap geometry -> exit 2 with the parameter or file and the fault
bad() { # expected-text args...
  local want=$1; shift
  "$exe" run "$src/cases/multiscale/test1_dry_d040.prm" -o bad "$@" > bad.log 2>&1; local rc=$?
  if [ $rc -eq 2 ] && grep -q -- "$want" bad.log; then echo "ok   exit 2: $want"
  else fail "expected exit 2 with '$want', got $rc: $(tail -2 bad.log)"; fi
  rm -rf bad
}
bad "narrower than the kernel support" -s "Coupling/Overlap width=0.05"
bad "outside the domain" -s "Coupling/Interface position=-60"
bad "outside the domain" -s "Coupling/Interface position=13.9"
bad "multiple of SPH/Particle spacing" -s "Coupling/Interface position=-1.005"
printf '0 0\n1 0\n0 1\n1 1\n0 0\n' > bowtie.txt
bad "intersects itself" -s "Coupling/Overlap polygon file=$w/bowtie.txt"
printf -- '-1 0\n-0.7 0\n-0.7 1\n-1 1\n' > open.txt
bad "open" -s "Coupling/Overlap polygon file=$w/open.txt"
printf -- '-1 0\n-0.7 0\n-0.8 1\n-1 1\n-1 0\n' > skew.txt
bad "must be a rectangle" -s "Coupling/Overlap polygon file=$w/skew.txt"
bad "file not found" -s "Coupling/Overlap polygon file=$w/none.txt"
printf -- '-1 0\n-0.7 0\n-0.7 1\n-1 1\n-1 0\n' > strip.txt
"$exe" run "$src/cases/multiscale/test1_dry_d040.prm" -o poly -s "Coupling/Overlap polygon file=$w/strip.txt" \
  -s "End time=0.05" -s "Output/Field interval=0" > poly.log 2>&1 && grep -q '"source": *"[^"]*strip.txt"' poly/summary.json &&
  echo "ok   a polygon file of the strip runs" || fail "polygon file run: $(tail -2 poly.log)"
# every coupling parameter is documented by `params coupled`
"$exe" params coupled > params.txt || fail "params coupled"
for name in "Interface position" "Overlap width" "Overlap polygon file" "Inlet condition" "Cell size" "Particle spacing"; do
  grep -q "set $name" params.txt && echo "ok   params coupled documents '$name'" || fail "params coupled lacks $name"
done
echo "$fails failures"
[ $fails -eq 0 ]
