# Sourced by tests/cli/*.sh after `set -u`: EXE and SRC from the arguments
# (the tsunamix executable, the source tree), a work directory (kept with
# KEEP=1) that the script runs in, and fail/fails.
exe=$(readlink -f "$1"); src=$(readlink -f "$2")
w=$(mktemp -d); echo "work dir $w"
trap '[ -n "${KEEP:-}" ] || rm -rf "$w"' EXIT
cd "$w"
fails=0
fail() { echo "FAIL $*"; fails=$((fails+1)); }
