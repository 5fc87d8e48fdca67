#!/usr/bin/env bash
# scripts/validate refuses to write the committed report (docs/validation)
# from a tree with uncommitted changes, or from runs made with another
# version than the tree's (docs/user_guide.md, The validation suite); --report DIR or --allow-dirty
# writes elsewhere or a draft.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
git clone -q --no-hardlinks "$src" tree 2>/dev/null || { echo "SKIP: $src is not a git work tree"; exit 77; }
cd tree
git config user.email t@t; git config user.name t
# a clean clone passes the check (nothing to report from: no runs)
# accepted: exit 0 and a report written (not merely no refusal: a traceback is no pass)
accepted() { [ "$1" -eq 0 ] && grep -q "validate: wrote" "$2" && ! grep -q "refusing" "$2"; }
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/none" > clean.log 2>&1; rc=$?
git checkout -q -- .   # the report-only run rewrote docs/validation
accepted $rc clean.log && echo "ok   a clean tree is not refused" || fail "a clean tree: exit $rc, $(tail -2 clean.log)"
# a tracked file changed: refused with exit 2
echo "# local change" >> README.md
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/none" > dirty.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "uncommitted changes" dirty.log && echo "ok   a dirty tree is refused (exit 2)" ||
  fail "dirty tree: exit $rc, $(tail -2 dirty.log)"
# ... unless the report goes elsewhere
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/none" --report "$w/draft" > else.log 2>&1; rc=$?
accepted $rc else.log && echo "ok   --report DIR from a dirty tree is allowed" || fail "--report elsewhere: exit $rc, $(tail -2 else.log)"
git checkout -q -- . && git status --porcelain --untracked-files=no | grep -q . && fail "could not restore the clone"
# runs made with another version than the tree's: refused (the run's record carries the
# plan's spec of swe-t1, as scripts/validate writes it)
record=$(PYTHONPATH=scripts /usr/bin/python3 -c "
import json
from validation import plan
run = [r for r in plan.build('coarse', {'swe'}) if r.key == 'swe-t1'][0]
print(json.dumps({'status': 'ok', 'spec': run.spec()}))")
mkdir -p "$w/runs/swe-t1" && cd "$w/runs/swe-t1" &&
  echo "$record" > validate.json && echo '{"version": "0000000", "mode": "swe"}' > summary.json && cd "$w/tree"
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/runs" > old.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "one report stamps one version" old.log && echo "ok   runs of another version are refused (exit 2)" ||
  fail "old runs: exit $rc, $(tail -2 old.log)"
# runs of an earlier commit: accepted if only the report's drawing code, docs or tests
# changed since (or the run plan, where it keeps the runs' specs); refused once anything
# that runs (solver, cases it reads) changed
v=$(git describe --always)
echo "{\"version\": \"$v\", \"mode\": \"swe\"}" > "$w/runs/swe-t1/summary.json"
echo "# note" >> docs/user_guide.md && git commit -qam "docs only"
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/runs" > docs.log 2>&1; rc=$?
accepted $rc docs.log && echo "ok   runs of the parent commit are accepted after a docs-only commit" ||
  fail "runs of $v after a docs-only commit: exit $rc, $(tail -2 docs.log)"
git checkout -q -- .
# the run plan may gain runs: a commit that adds one to plan.py leaves the runs whose spec
# it keeps valid
cat >> scripts/validation/plan.py <<'PLAN'


_build_before = build


def build(resolution, modes):
    return _build_before(resolution, modes) + [Run("swe-added", "swe", TESTS[1]["case"], [], {})]
PLAN
git commit -qam "plan grows"
/usr/bin/python3 scripts/validate --list --mode swe --report "$w/list" | grep -q "^swe-added " ||
  fail "the added run is not in the plan"
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/runs" > plan.log 2>&1; rc=$?
accepted $rc plan.log && echo "ok   ... and after a plan commit that adds a run" ||
  fail "runs after a plan commit that keeps their spec: exit $rc, $(tail -2 plan.log)"
git checkout -q -- .
# ... but a run made from another spec than the plan's is refused
cp "$w/runs/swe-t1/validate.json" "$w/record.json"
/usr/bin/python3 -c "
import json, sys; r = json.load(open(sys.argv[1])); r['spec']['overrides'].append(['SWE/Cell size', '0.5'])
json.dump(r, open(sys.argv[1], 'w'))" "$w/runs/swe-t1/validate.json"
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/runs" > spec.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "another spec" spec.log && echo "ok   a run of another spec than the plan's is refused (exit 2)" ||
  fail "other spec: exit $rc, $(tail -2 spec.log)"
cp "$w/record.json" "$w/runs/swe-t1/validate.json"
git checkout -q -- .
# a new case no run reads is not a change to the runs; a change to a case they read is
mkdir -p cases/elsewhere && echo "set Mode = sph" > cases/elsewhere/new_case.prm &&
  git add cases/elsewhere && git commit -qm "a case the suite does not run"
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/runs" > unused.log 2>&1; rc=$?
accepted $rc unused.log && echo "ok   ... accepted after adding a case that no run reads" ||
  fail "after adding a case no run reads: exit $rc, $(tail -2 unused.log)"
echo "# change" >> cases/dam_break/test1_dry_d040.prm && git commit -qam "a case the suite runs"
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/runs" > used.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "one report stamps one version" used.log && echo "ok   ... refused after changing a case a run reads (exit 2)" ||
  fail "used case change: exit $rc, $(tail -2 used.log)"
# ... unless the runs recorded (run.prm) the parameters the changed case gives: a comment
# changes nothing they read, a parameter does
PYTHONPATH=scripts /usr/bin/python3 - "$w/runs/swe-t1/run.prm" <<'PY'
import sys
from validation import plan, reference as ref
run = [r for r in plan.build("coarse", {"swe"}) if r.key == "swe-t1"][0]
values = ref.plot_run.parse_prm(run.case)
values.update(dict(run.effective_overrides()))
lines = []
for key, value in values.items():
    parts = key.split("/")
    lines += ["subsection " + p for p in parts[:-1]] + ["set %s = %s" % (parts[-1], value)] + ["end"] * (len(parts) - 1)
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/runs" > comment.log 2>&1; rc=$?
accepted $rc comment.log && echo "ok   ... accepted after a comment in a case whose runs recorded its parameters" ||
  fail "comment in a case its runs read as it is: exit $rc, $(tail -2 comment.log)"
git checkout -q -- .
sed -i 's/^\( *set Impoundment depth *= *\)0.40/\10.41/' cases/dam_break/test1_dry_d040.prm
grep -q "Impoundment depth *= *0.41" cases/dam_break/test1_dry_d040.prm || fail "could not change the case's depth"
git commit -qam "a parameter of a case the suite runs"
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/runs" > param.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "one report stamps one version" param.log && echo "ok   ... refused after changing a parameter of a case its runs read (exit 2)" ||
  fail "case parameter change: exit $rc, $(tail -2 param.log)"
rm -f "$w/runs/swe-t1/run.prm"
git reset -q --hard HEAD~2
echo "// change" >> sph/kernel.h && git commit -qam "solver change"
/usr/bin/python3 scripts/validate --report-only --mode swe --shared "$src/../shared" --out "$w/runs" > solver.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "one report stamps one version" solver.log && echo "ok   ... and refused after a solver commit (exit 2)" ||
  fail "solver change: exit $rc, $(tail -2 solver.log)"
echo "$fails failures"
[ $fails -eq 0 ]
