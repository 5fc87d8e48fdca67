#!/usr/bin/env bash
# Every case file shipped under cases/ starts as shipped: its parameters parse
# and pass the checks, its geometry files (meshes/, relative to the case)
# load, the set-up builds, and one step runs; --stop-after 1 then ends it
# with exit 130 and a checkpoint. A case that rots (a renamed parameter, a
# moved mesh, an overlap that no longer fits its spacing) fails here, not in
# a user's hands. Field output is switched off to keep it quick.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
n=0
while IFS= read -r case; do
  n=$((n+1))
  name=$(echo "${case#"$src"/cases/}" | tr '/' '_')
  "$exe" run "$case" -o "$name" --stop-after 1 -s "Output/Field interval=0" > "$name.log" 2>&1
  rc=$?
  if [ "$rc" -ne 130 ] || ! grep -q "checkpoint written" "$name.log" || [ ! -d "$name/checkpoint" ]; then
    fail "${case#"$src"/}: exit $rc (expected 130 after one step): $(tail -2 "$name.log")"
  else
    echo "ok ${case#"$src"/}: $(grep -m1 '^set-up' "$name.log" | cut -c1-110)"
  fi
  rm -rf "$name"
done < <(find "$src/cases" -name '*.prm' | sort)
[ "$n" -ge 20 ] || fail "found only $n case files under $src/cases"
echo "$n case files"
exit $((fails > 0))
