# Sourced by the CLI tests that interrupt runs (sph_mpi_ranks.sh, coupled_mpi.sh,
# sph_run_outputs.sh, swe_resume.sh).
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
# descendants PID: every process below PID (children, grandchildren, ...)
descendants() { local c; for c in $(pgrep -P "$1"); do echo "$c"; descendants "$c"; done; }
# kill_run PID: SIGKILL PID and every process below it, then wait until all are
# gone (or zombies). PID may be mpirun itself or a subshell running it (a
# shell function started with &): the ranks are then mpirun's children, not
# PID's, and a rank left alive would go on writing the run's files while the
# resumed run cuts them back (the intermittent cli.coupled_mpi failure of
# 2026-12: rows of the killed run after the checkpoint, then the resumed ones).
kill_run() {
  local all p i
  all="$1 $(descendants "$1")"
  kill -9 $all 2>/dev/null
  wait "$1" 2>/dev/null
  for p in $all; do
    for i in $(seq 1 250); do
      case "$(ps -o stat= -p "$p" 2>/dev/null)" in ""|Z*) break ;; esac
      sleep 0.02
    done
  done
}
# explain_diff REF GOT: where two result files part (first differing line of
# each, with its line number) and the lengths, so that a failure of a resume
# test says whether the run diverged or the file was cut at the wrong place
explain_diff() {
  local n; n=$(cmp "$1" "$2" 2>&1 | sed -n 's/.* line \([0-9]*\).*/\1/p')
  echo "     $1: $(wc -l < "$1") lines, $2: $(wc -l < "$2") lines; first difference at line ${n:-?}:"
  [ -n "$n" ] && { sed -n "${n}p" "$1" | cut -c1-160 | sed 's/^/       ref: /'
                   sed -n "${n}p" "$2" | cut -c1-160 | sed 's/^/       got: /'; }
  return 0
}
