# Sourced by tests/cli/*.sh after `set -u`: EXE and SRC from the arguments
# (the tsunamix executable, the source tree), a work directory (kept with
# KEEP=1) that the script runs in, and fail/fails.
exe=$(readlink -f "$1"); src=$(readlink -f "$2")
w=$(mktemp -d); echo "work dir $w"
# on exit: stop any background run left behind, then remove the work dir
cleanup() { local j; for j in $(jobs -p); do kill -9 "$j" 2>/dev/null; done; [ -n "${KEEP:-}" ] || rm -rf "$w"; }
trap cleanup EXIT
cd "$w"
fails=0
fail() { echo "FAIL $*"; fails=$((fails+1)); }
# expect2 NAME PATTERN ARGS...: `$exe ARGS` must exit 2 with a message matching PATTERN
expect2() {
  local name=$1 pattern=$2; shift 2
  "$exe" "$@" > out.txt 2>&1; local rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL $name: exit $rc (want 2)"; cat out.txt; fails=$((fails+1)); return; fi
  if ! grep -q -- "$pattern" out.txt; then echo "FAIL $name: message lacks '$pattern'"; cat out.txt; fails=$((fails+1)); return; fi
  echo "ok   $name: $(head -c 300 out.txt | tr '\n' ' ')"
}
# ranks_and_resume CASE STOP "FILES" ARGS...: `run CASE ARGS` on 1 rank, on 2
# ranks, and on 1 rank stopped after STOP steps (exit 130) and resumed on 3;
# each of FILES must be bitwise the same in the three output folders
ranks_and_resume() {
  local case=$1 stop=$2 files=$3; shift 3
  "$exe" run "$case" "$@" -o one > one.log 2>&1 || { fail "1-rank run"; tail one.log; return; }
  mpirun --oversubscribe -np 2 "$exe" run "$case" "$@" -o two > two.log 2>&1 ||
    { fail "2-rank run"; tail two.log; return; }
  "$exe" run "$case" "$@" -o cut --stop-after "$stop" > cut.log 2>&1
  local rc=$?; [ $rc -eq 130 ] || { fail "cut run: exit $rc (want 130)"; tail cut.log; return; }
  mpirun --oversubscribe -np 3 "$exe" run --resume cut/checkpoint > resume.log 2>&1 ||
    { fail "resume"; tail -20 resume.log; return; }
  local f o
  for f in $files; do
    for o in two cut; do
      if cmp -s one/$f $o/$f; then echo "ok   $f bitwise: 1 rank against $o (two: 2 ranks; cut: stopped on 1, resumed on 3)"
      else fail "$f: 1 rank and $o differ"; fi
    done
  done
}
