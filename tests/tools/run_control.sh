# Sourced by the CLI tests that interrupt runs (sph_mpi_ranks.sh, coupled_mpi.sh).
# wait_checkpoint PID DIR [SECONDS]: until the run PID has written a periodic
# checkpoint (a state.bin newer than the one of t = 0) and is still running;
# fails after SECONDS (default 60) or when the run ended.
wait_checkpoint() {
  local first="" now i n=$(( ${3:-60} * 20 ))
  for i in $(seq 1 $n); do
    sleep 0.05
    kill -0 "$1" 2>/dev/null || return 1
    [ -f "$2/checkpoint/state.bin" ] || continue
    now=$(stat -c %.9Y "$2/checkpoint/state.bin")
    [ -z "$first" ] && first=$now
    [ "$now" != "$first" ] && return 0
  done
  return 1
}
# kill_run PID: SIGKILL mpirun and the ranks it started (their PIDs only)
kill_run() { local ranks; ranks=$(pgrep -P "$1"); kill -9 "$1" $ranks 2>/dev/null; wait "$1" 2>/dev/null; }
