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
