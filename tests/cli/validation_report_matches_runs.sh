#!/usr/bin/env bash
# The committed validation report (docs/validation/README.md) says what its runs give
# (docs/user_guide.md, The validation suite): every shallow-water run it names (31 runs, about a minute and a half) is rerun with
# this build, a report is drawn from them elsewhere, and every table cell they fill must
# read as in the committed report. Fails when a number in the report is not what its
# run gives, e.g. after a solver change without regenerating the report.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
shared="$src/../shared"
[ -d "$shared/data" ] || { echo "SKIP: no $shared/data"; exit 77; }
report="$src/docs/validation/README.md"
[ -f "$report" ] || { echo "SKIP: no committed report"; exit 77; }
res=$(sed -n 's/^# tsunamix validation report (\(.*\) resolution).*/\1/p' "$report")
[ -n "$res" ] || { fail "no resolution in the report's title"; exit 1; }
keys=$(/usr/bin/python3 "$src/scripts/validate" --resolution "$res" --mode swe --list --report "$w/rerun" | awk '{print $1}' | paste -sd, -)
[ -n "$keys" ] || { fail "no SWE runs listed"; exit 1; }
/usr/bin/python3 "$src/scripts/validate" --resolution "$res" --mode all --only "$keys" --jobs 2 \
  --exe "$exe" --out "$w/runs" --report "$w/rerun" --shared "$shared" > validate.log 2>&1
rc=$?
[ $rc -eq 0 ] || fail "validate exit $rc: $(tail -3 validate.log)"
/usr/bin/python3 "$src/scripts/validation/compare_reports.py" "$report" "$w/rerun/README.md" | tee compare.log | tail -15
rc=${PIPESTATUS[0]}
[ $rc -eq 0 ] && echo "ok   the committed report's SWE numbers are what their runs give" ||
  fail "the committed report differs from its runs (exit $rc): regenerate it (scripts/validate)"
echo "$fails failures"
[ $fails -eq 0 ]
