#!/usr/bin/env bash
# Threads per rank and the OpenMP wait policy when the user sets nothing
# (docs/user_guide.md, The executable): the executable shares the node's cores among its ranks
# (MPI shared-memory split), warns when ranks x threads exceed the cores,
# and runs with OMP_WAIT_POLICY=PASSIVE unless told otherwise; the user's
# OMP_NUM_THREADS / OMP_WAIT_POLICY / SPH/Threads win.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
cores=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)  # nproc itself obeys OMP_NUM_THREADS
tiny=( "$src/tests/cli/coarse_sph.prm" -s "End time=0.02" -s "Output/Field interval=0" )
field() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1/summary.json" "$2"; }
check() { # what expected got
  [ "$2" = "$3" ] && echo "ok   $1: $3" || fail "$1: expected $2, got $3"; }
# no environment, one process, no mpirun: every core, passive wait
env -u OMP_NUM_THREADS -u OMP_WAIT_POLICY "$exe" run "${tiny[@]}" -o plain > plain.log 2>&1 || fail "plain run"
check "threads, 1 rank, no mpirun" "$cores" "$(field plain threads_per_rank)"
check "wait policy by default" "PASSIVE" "$(field plain omp_wait_policy)"
grep -q "OpenMP wait PASSIVE" plain/log.txt && echo "ok   log.txt names the wait policy" || fail "log.txt lacks the wait policy"
# three ranks on this node: cores / 3 threads each (at least 1), and a warning if oversubscribed
env -u OMP_NUM_THREADS -u OMP_WAIT_POLICY mpirun --allow-run-as-root --oversubscribe --bind-to none -np 3 \
  "$exe" run "${tiny[@]}" -o np3 > np3.log 2>&1 || fail "np 3 run"
want=$(( cores / 3 > 0 ? cores / 3 : 1 ))
check "threads, 3 ranks" "$want" "$(field np3 threads_per_rank)"
if [ $(( 3 * want )) -gt "$cores" ]; then
  grep -q "warning: 3 MPI ranks x $want OpenMP threads on a node of $cores cores" np3.log &&
    echo "ok   oversubscription warned" || fail "no oversubscription warning: $(cat np3.log | head -3)"
fi
# the user's settings win
OMP_NUM_THREADS=2 OMP_WAIT_POLICY=ACTIVE "$exe" run "${tiny[@]}" -o user > user.log 2>&1 || fail "user run"
check "OMP_NUM_THREADS=2" "2" "$(field user threads_per_rank)"
check "OMP_WAIT_POLICY=ACTIVE" "ACTIVE" "$(field user omp_wait_policy)"
env -u OMP_NUM_THREADS "$exe" run "${tiny[@]}" -o sph -s "SPH/Threads=1" > sph.log 2>&1 || fail "SPH/Threads run"
check "SPH/Threads=1" "1" "$(field sph threads_per_rank)"
echo "$fails failures"
[ $fails -eq 0 ]
