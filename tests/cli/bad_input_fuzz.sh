#!/usr/bin/env bash
# Every parameter of `tsunamix params sph` and `params swe` overridden with a
# malformed, negative, zero, huge, NaN and empty value: exit 0, 2 or 130
# (stopped after 3 steps) every time, never a crash, a hang, exit 1 or 3
# (tests/tools/fuzz_parameters.py).
set -u
exe=$(readlink -f "$1"); src=$(readlink -f "$2")
exec /usr/bin/python3 "$src/tests/tools/fuzz_parameters.py" "$exe" "$src" --jobs "${TSUNAMIX_FUZZ_JOBS:-2}"
