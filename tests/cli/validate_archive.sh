#!/usr/bin/env bash
# scripts/validate --archive / --restore (scripts/validation/archive.py): a suite that
# takes longer than a session is carried over as an archive of its finished runs. The
# restored runs must be reused as they are (no rerun) and give the same report cells;
# checkpoints stay out; an archive is never overwritten; a member outside a run's
# directory is refused; a finished run in the way is kept unless --force.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
v=( /usr/bin/python3 "$src/scripts/validate" --mode swe --shared "$src/../shared" )
keys=swe-t1,swe-t4
"${v[@]}" --only $keys --exe "$exe" --out "$w/a" --report "$w/rep_a" > a.log 2>&1 || fail "first runs: $(tail -3 a.log)"
[ -d "$w/a/swe-t1/checkpoint" ] || echo "note: swe-t1 wrote no checkpoint/"
"${v[@]}" --out "$w/a" --archive "$w/runs.tar.xz" > pack.log 2>&1 && grep -q "packed 2 finished runs" pack.log &&
  echo "ok   two finished runs packed" || fail "pack: $(cat pack.log)"
tar -tJf "$w/runs.tar.xz" > members.txt
grep -q "^swe-t1/summary.json$" members.txt && grep -q "^swe-t4/gauges.csv$" members.txt &&
  grep -q "^MANIFEST.json$" members.txt && echo "ok   summaries, series and a manifest inside" ||
  fail "members: $(head -5 members.txt)"
grep -q "/checkpoint/" members.txt && fail "a checkpoint was packed" || echo "ok   no checkpoint packed"
"${v[@]}" --out "$w/a" --archive "$w/runs.tar.xz" > again.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "not overwritten" again.log && echo "ok   an existing archive is not overwritten (exit 2)" ||
  fail "overwrite: exit $rc, $(cat again.log)"
# restore elsewhere: the runs are reused (no [start]) and the report's cells agree
"${v[@]}" --out "$w/b" --restore "$w/runs.tar.xz" > restore.log 2>&1 && grep -q "restored 2 runs" restore.log &&
  echo "ok   two runs restored" || fail "restore: $(cat restore.log)"
"${v[@]}" --only $keys --exe "$exe" --out "$w/b" --report "$w/rep_b" > b.log 2>&1 || fail "reuse: $(tail -3 b.log)"
grep -q "^\[start\]" b.log && fail "a restored run was rerun: $(grep '^\[start\]' b.log)" || echo "ok   restored runs reused, none rerun"
/usr/bin/python3 "$src/scripts/validation/compare_reports.py" "$w/rep_a/README.md" "$w/rep_b/README.md" > cmp.log 2>&1 &&
  echo "ok   the reports from the runs and from their archive agree" || fail "reports differ: $(tail -5 cmp.log)"
# a finished run in the way is kept, --force replaces it
"${v[@]}" --out "$w/b" --restore "$w/runs.tar.xz" > keep.log 2>&1
grep -q "restored 0 runs" keep.log && grep -q "already there" keep.log && echo "ok   finished runs kept" ||
  fail "keep: $(cat keep.log)"
"${v[@]}" --out "$w/b" --restore "$w/runs.tar.xz" --force > force.log 2>&1
grep -q "restored 2 runs" force.log && echo "ok   --force replaces them" || fail "force: $(cat force.log)"
# a member outside its run's directory: refused, nothing written outside
/usr/bin/python3 - "$w/evil.tar.xz" <<'PY'
import io, json, sys, tarfile
with tarfile.open(sys.argv[1], "w:xz") as tar:
    for name, data in (("MANIFEST.json", json.dumps({"swe-t1": {}}).encode()),
                       ("swe-t1/../../escaped.txt", b"x")):
        info = tarfile.TarInfo(name); info.size = len(data); tar.addfile(info, io.BytesIO(data))
PY
"${v[@]}" --out "$w/c/out" --restore "$w/evil.tar.xz" > evil.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "refusing member" evil.log && [ ! -e "$w/c/escaped.txt" ] && [ ! -e "$w/escaped.txt" ] &&
  echo "ok   a member outside its run is refused (exit 2)" || fail "evil: exit $rc, $(cat evil.log)"
# a run outside the plan's directory (the headline): packed with its place, restored to that
# place only, its fields left out when over the limit (the report reads none of them)
mkdir -p "$w/a/swe-t1/fields" && echo data > "$w/a/swe-t1/fields/big.h5"
PYTHONPATH="$src/scripts" /usr/bin/python3 - "$w" > extra.log 2>&1 <<'PY'
import os, sys, tarfile
from validation import archive
w = sys.argv[1]
place = "out/headline/run"
packed, left = archive.pack([], w + "/a", w + "/extra.tar.xz", field_limit=1,
                            extra={"headline": (w + "/a/swe-t1", place)})
assert packed == ["headline"], packed
assert left and "fields/" in left[0][1], left
names = tarfile.open(w + "/extra.tar.xz").getnames()
assert "headline/summary.json" in names and not any("/fields/" in n or "/checkpoint/" in n for n in names), names
got, kept = archive.unpack(w + "/extra.tar.xz", w + "/d", set(), extra={"headline": (w + "/e/run", "elsewhere")})
assert got == [] and "not restored" in kept[0][1], (got, kept)
assert not os.path.exists(w + "/e/run") and not os.path.exists(w + "/d/headline")
# a run in progress there (a checkpoint, no record yet) is kept, not wiped
os.makedirs(w + "/e/run/checkpoint")
got, kept = archive.unpack(w + "/extra.tar.xz", w + "/d", set(), extra={"headline": (w + "/e/run", place)})
assert got == [] and "running or unfinished" in kept[0][1] and os.path.isdir(w + "/e/run/checkpoint"), (got, kept)
os.rmdir(w + "/e/run/checkpoint")
got, kept = archive.unpack(w + "/extra.tar.xz", w + "/d", set(), extra={"headline": (w + "/e/run", place)})
assert got == ["headline"] and os.path.isfile(w + "/e/run/summary.json"), (got, kept)
assert open(w + "/e/run/gauges.csv").read() == open(w + "/a/swe-t1/gauges.csv").read()
assert not os.path.exists(w + "/e/run.part") and not os.path.exists(w + "/d/headline")
# a member that is a file named like its run, or a manifest that is not a dict of dicts: refused
import io, json
for bad in ({"MANIFEST.json": json.dumps({"k": {}}), "k": "x"}, {"MANIFEST.json": json.dumps({"k": "x"})}):
    with tarfile.open(w + "/bad.tar.xz", "w:xz") as tar:
        for name, text in bad.items():
            info = tarfile.TarInfo(name); info.size = len(text.encode()); tar.addfile(info, io.BytesIO(text.encode()))
    try:
        archive.unpack(w + "/bad.tar.xz", w + "/f", {"k"})
        raise AssertionError("accepted %r" % bad)
    except ValueError:
        pass
    os.remove(w + "/bad.tar.xz")
assert not os.path.exists(w + "/f/k")
print("extra ok")
PY
grep -q "extra ok" extra.log && echo "ok   a run outside the plan travels with its place, fields over the limit left out, a running one kept" ||
  fail "extra: $(tail -5 extra.log)"
echo "$fails failures"
[ $fails -eq 0 ]
