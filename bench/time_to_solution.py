#!/usr/bin/env python3
"""Time to solution (issue 13, item 5): wall time against the validation report's accuracy
metrics, per SPH time integrator and kernel support.

Each configuration is one value of one parameter (the rest as in the validation suite)
run on the chosen tests, through the validation suite's own runner and metrics, with the
same run keys as `scripts/validate --sweep`, so that sweep runs already in --out are
reused and vice versa:

    /usr/bin/python3 bench/time_to_solution.py --tests 1,4 --jobs 2
    /usr/bin/python3 bench/time_to_solution.py --tests regression_dry,regression_wet

Writes bench/results/time_to_solution_<tests>.md and .json: per test and configuration the wall
time, the throughput, the Ritter/Stoker profile RMS and the front or bore celerity error,
and the wall-time ratio to tsunamix's default (Verlet leapfrog, l = 2.1 dx). "Same
accuracy" means: profile RMS within 10 % of the default's (or below it) and celerity error
no more than 1 point (of %) worse.
"""

import argparse
import json
import os
import platform
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))

from validation import measure, plan, runner, sweep  # noqa: E402
from validation import reference as ref  # noqa: E402

LOG_LAW = [("SPH/Wall condition", "log-law"), ("SPH/Equivalent sand roughness", "2e-06")]
NO_FLOOR = [("SPH/Lone particle pressure floor", "false")]

# (label, overrides); the first is tsunamix's default, the baseline of the ratios (its runs
# are the validation suite's own, reused from --out)
CONFIGS = [("default: Verlet, l = 2.1 dx, CFL 0.2", []),
           ("l = 1.6 dx", [("SPH/Smoothing length ratio", "1.6")]),
           ("l = 1.3 dx", [("SPH/Smoothing length ratio", "1.3")]),
           ("CFL 0.3", [("SPH/CFL number", "0.3")]),
           ("l = 1.3 dx, CFL 0.3", [("SPH/Smoothing length ratio", "1.3"), ("SPH/CFL number", "0.3")]),
           ("symplectic Euler (the seed's), l = 2.1 dx", [("SPH/Time integrator", "symplectic euler")]),
           # the wall model (issue 11) is a time-to-solution question too: its front is
           # right at a coarser spacing ("dx factor" scales the suite's spacing)
           ("log-law wall (k_s = 2 um)", LOG_LAW),
           ("log-law wall, dx x 2 (10 particles over d0), l = 1.3 dx, CFL 0.3",
            LOG_LAW + [("dx factor", "2"), ("SPH/Smoothing length ratio", "1.3"),
                       ("SPH/CFL number", "0.3")]),
           ("log-law wall, dx x 2, CFL 0.3", LOG_LAW + [("dx factor", "2"), ("SPH/CFL number", "0.3")]),
           ("log-law wall, dx x 4/3 (15 particles over d0), l = 1.3 dx, CFL 0.3",
            LOG_LAW + [("dx factor", "1.333333333333"), ("SPH/Smoothing length ratio", "1.3"),
                       ("SPH/CFL number", "0.3")]),
           ("log-law wall, dx x 4/3, CFL 0.3",
            LOG_LAW + [("dx factor", "1.333333333333"), ("SPH/CFL number", "0.3")]),
           ("log-law wall, dx x 4/3, CFL 0.4",
            LOG_LAW + [("dx factor", "1.333333333333"), ("SPH/CFL number", "0.4")]),
           ("log-law wall, dx x 4/3, l = 1.6 dx, CFL 0.3",
            LOG_LAW + [("dx factor", "1.333333333333"), ("SPH/Smoothing length ratio", "1.6"),
                       ("SPH/CFL number", "0.3")]),
           ("log-law wall, dx x 1.6 (12.5 particles over d0), CFL 0.3",
            LOG_LAW + [("dx factor", "1.6"), ("SPH/CFL number", "0.3")]),
           # the lone-particle pressure floor (docs/theory.md) off: the scheme before it
           ("no lone-particle floor", NO_FLOOR),
           ("no lone-particle floor, l = 1.3 dx, CFL 0.3",
            NO_FLOOR + [("SPH/Smoothing length ratio", "1.3"), ("SPH/CFL number", "0.3")]),
           ("no lone-particle floor, dual, l = 1.3 dx, CFL 0.3",
            NO_FLOOR + [("SPH/Time integrator", "dual"), ("SPH/Smoothing length ratio", "1.3"),
                        ("SPH/CFL number", "0.3")]),
           ("no lone-particle floor, log-law wall, dx x 1.6, CFL 0.3",
            NO_FLOOR + LOG_LAW + [("dx factor", "1.6"), ("SPH/CFL number", "0.3")]),
           # dual time stepping with the log-law wall at a coarser spacing: the lone-particle
           # floor made dual safe at l = 1.3 dx; the default support here
           ("log-law wall, dx x 4/3, CFL 0.3, dual",
            LOG_LAW + [("dx factor", "1.333333333333"), ("SPH/CFL number", "0.3"),
                       ("SPH/Time integrator", "dual")]),
           ("log-law wall, dx x 1.2, CFL 0.3, dual",
            LOG_LAW + [("dx factor", "1.2"), ("SPH/CFL number", "0.3"),
                       ("SPH/Time integrator", "dual")]),
           ("log-law wall, dx x 4/3, CFL 0.4, dual",
            LOG_LAW + [("dx factor", "1.333333333333"), ("SPH/CFL number", "0.4"),
                       ("SPH/Time integrator", "dual")]),
           # the wall model's "one finer spacing" (issue 11): 25 particles over d0
           ("log-law wall, dx x 0.8 (25 particles over d0)", LOG_LAW + [("dx factor", "0.8")])]


def config_runs(label, overrides, tests, res):
    out = []
    factor = float(dict(overrides).get("dx factor", 1))
    for test in tests:
        if test in sweep.REGRESSION:
            if factor != 1:
                continue
            run = sweep.runs("SPH/Particle spacing", ["0.025"], [test], res)[0]
            run.key = "tts-%s" % test
        else:
            spec = plan.TESTS[int(test)]
            dx = (res["wet_dx"] if spec["h0"] > 0 else spec["d0"] / res["dry_layers"]) * factor
            if spec["h0"] > 0 and (abs(spec["h0"] / dx - round(spec["h0"] / dx)) > 1e-9 or
                                   round(spec["h0"] / dx) < 2):
                continue  # the still water must be whole layers, at least two
            run = plan.table2_sph(int(test), res, dx=dx)
        if overrides:
            run.key = "tts-%s-%s" % (run.key.replace("tts-", ""), sweep.slug(
                "-".join("%s-%s" % (n.split("/")[-1], v) for n, v in overrides)))
        run.overrides += [(n, v) for n, v in overrides if n != "dx factor"]
        run.meta["label"] = label
        run.meta["test"] = test
        out.append(run)
    return out


def accepts(exe, name, value):
    """True if this build accepts `name = value` (an invalid value exits 2 before running)."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        try:
            proc = subprocess.run([exe, "run", os.path.join(ROOT, "cases/validation/regression_dry.prm"),
                                   "-o", os.path.join(tmp, "run"), "-s", "%s=%s" % (name, value),
                                   "-s", "End time=0.0001", "-s", "Output/Checkpoint interval=0"],
                                  capture_output=True, text=True, timeout=120)
        except (OSError, subprocess.SubprocessError):
            return False
    return proc.returncode != 2


def metrics(data):
    m = sweep.metrics(data)
    d0, h0 = data.d0, data.h0
    if h0 > 0:
        exact = ref.stoker_states(d0, h0)[2]
    else:
        exact = 2 * ref.c0_of(d0) - 3 * (ref.G * plan.THRESHOLD) ** 0.5
    c = m.get("celerity")
    m["celerity_err_pct"] = 100 * (c - exact) / exact if c is not None else None
    # the arrival at every gauge (first crossing of h0 + threshold, the seed's and
    # CONTRACT's definition) against the exact solution's at the same threshold
    arr = data.arrivals()
    errs = {}
    for name, x in data.gauge_positions().items():
        t_ref = ref.arrival(x, d0, h0, plan.THRESHOLD)
        if arr.get(name) is not None and t_ref:
            errs[name] = 100 * (arr[name] - t_ref) / t_ref
    m["arrival_err_pct"] = errs
    m["arrival_rms_pct"] = (sum(e * e for e in errs.values()) / len(errs)) ** 0.5 if errs else None
    m["arrival_worst_pct"] = max(errs.values(), key=abs) if errs else None
    s = data.summary
    m["wall"] = (data.record or {}).get("wall_seconds") or s.get("wall_seconds")
    m["steps"] = s.get("steps")
    m["throughput"] = s.get("particle_steps_per_second")
    return m


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tests", default="1,4")
    parser.add_argument("--resolution", default="coarse")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--exe", default=os.path.join(ROOT, "build", "tsunamix"))
    parser.add_argument("--out", default=None, help="run directories (default "
                        "out/validation/RESOLUTION, shared with scripts/validate --sweep)")
    parser.add_argument("--results", default=os.path.join(ROOT, "bench", "results"))
    parser.add_argument("--report-only", action="store_true")
    parser.add_argument("--configs", default=None,
                        help="comma-separated indices into CONFIGS (0 = the default, always kept)")
    parser.add_argument("--skip-dual", action="store_true",
                        help="leave out the two dual-time-stepping configurations")
    args = parser.parse_args(argv)
    tests = [t.strip() for t in args.tests.split(",") if t.strip()]
    res = plan.RESOLUTIONS[args.resolution]
    out_root = os.path.abspath(args.out or os.path.join(ROOT, "out", "validation", args.resolution))
    configs = list(CONFIGS)
    if args.configs:
        keep = {0} | {int(k) for k in args.configs.split(",") if k.strip()}
        configs = [c for k, c in enumerate(configs) if k in keep]
    if not args.skip_dual and accepts(args.exe, "SPH/Time integrator", "dual"):
        configs.append(("dual time stepping, l = 2.1 dx", [("SPH/Time integrator", "dual")]))
        configs.append(("dual time stepping, l = 1.3 dx, CFL 0.3",
                        [("SPH/Time integrator", "dual"), ("SPH/Smoothing length ratio", "1.3"),
                         ("SPH/CFL number", "0.3")]))
    runs = []
    for label, overrides in configs:
        runs += config_runs(label, overrides, tests, res)
    if not args.report_only:
        runner.run_all(runs, args.exe, out_root, ROOT, args.jobs, nice=10)
    rows, versions = [], set()
    for run in runs:
        data = measure.RunData(runner.run_dir(out_root, run), run)
        if not data.ok:
            rows.append(dict(test=str(run.meta.get("test")), label=run.meta["label"], key=run.key,
                             status=data.status))
            continue
        versions.add(data.summary.get("version", "?"))
        rows.append(dict(test=str(run.meta.get("test")), label=run.meta["label"], key=run.key,
                         status="ok", **metrics(data)))
    base = {r["test"]: r for r in rows if r["label"] == configs[0][0] and r["status"] == "ok"}
    for r in rows:
        b = base.get(r["test"])
        if r["status"] != "ok" or b is None:
            continue
        r["time_ratio"] = b["wall"] / r["wall"] if r.get("wall") and b.get("wall") else None
        ok_rms = (r.get("profile_rms") is None or b.get("profile_rms") is None or
                  r["profile_rms"] <= 1.1 * b["profile_rms"])
        ok_cel = (r.get("celerity_err_pct") is None or b.get("celerity_err_pct") is None or
                  abs(r["celerity_err_pct"]) <= abs(b["celerity_err_pct"]) + 1.0)
        r["same_accuracy"] = bool(ok_rms and ok_cel)
        # arrivals: RMS over the gauges no larger than the default's, and (stricter) every
        # gauge's error no larger than the default's at that gauge plus one point
        ra, ba = r.get("arrival_err_pct") or {}, b.get("arrival_err_pct") or {}
        r["arrival_rms_ok"] = (r.get("arrival_rms_pct") is not None and b.get("arrival_rms_pct")
                               is not None and r["arrival_rms_pct"] <= b["arrival_rms_pct"])
        r["arrival_every_gauge_ok"] = bool(ba) and all(
            g in ra and abs(ra[g]) <= abs(ba[g]) + 1.0 for g in ba)
        r["later_gauges"] = sorted(g for g in ba if g in ra and abs(ra[g]) > abs(ba[g]) + 1.0)
    os.makedirs(args.results, exist_ok=True)
    fmt = lambda v, f: (f % v) if isinstance(v, (int, float)) else "–"  # noqa: E731
    md = ["# Time to solution", "",
          "`bench/time_to_solution.py --tests %s --resolution %s` at tsunamix %s on %s (%d cores, "
          "one thread per run, %d run%s at a time; wall times on a shared machine vary by "
          "±25 %%)." % (",".join(tests), args.resolution, ", ".join(sorted(versions)) or "?",
                        platform.machine(), os.cpu_count() or 1, args.jobs, "s" if args.jobs > 1 else ""),
          "", "\"Same accuracy\": profile RMS within 10 % of the default's (or below) and the "
          "celerity error no more than one point worse. Arrivals: the first crossing of h0 + 1 cm "
          "at the seven gauges against the exact solution's; \"RMS ok\" = their RMS error no "
          "larger than the default's, \"every gauge\" = each gauge's error no more than one "
          "point worse than the default's there (else the gauges that are).",
          "", "| test | configuration | wall (s) | speed-up vs default | particle-steps/s | steps | "
          "profile RMS (m) | celerity error | same accuracy | arrival error RMS (worst) | "
          "arrivals: RMS ok / every gauge |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    yes_no = {True: "yes", False: "no"}
    for r in rows:
        if r["status"] != "ok":
            md.append("| %s | %s | %s | | | | | | | | |" % (r["test"], r["label"], r["status"]))
            continue
        every = yes_no.get(r.get("arrival_every_gauge_ok"), "–")
        if r.get("later_gauges"):
            every += " (%s)" % ", ".join(r["later_gauges"])
        md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s / %s |" % (
            r["test"], r["label"], fmt(r.get("wall"), "%.0f"), fmt(r.get("time_ratio"), "%.2f ×"),
            fmt(r.get("throughput"), "%.3g"), fmt(r.get("steps"), "%d"),
            fmt(r.get("profile_rms"), "%.4f"), fmt(r.get("celerity_err_pct"), "%+.1f %%"),
            yes_no.get(r.get("same_accuracy"), "–"),
            "%s (%s)" % (fmt(r.get("arrival_rms_pct"), "%.1f %%"),
                         fmt(r.get("arrival_worst_pct"), "%+.1f %%")),
            yes_no.get(r.get("arrival_rms_ok"), "–"), every))
    tag = "_".join(sweep.slug(t) for t in tests)
    with open(os.path.join(args.results, "time_to_solution_%s.md" % tag), "w", encoding="utf-8") as stream:
        stream.write("\n".join(md) + "\n")
    with open(os.path.join(args.results, "time_to_solution_%s.json" % tag), "w", encoding="utf-8") as stream:
        json.dump(dict(versions=sorted(versions), tests=tests, rows=rows), stream, indent=1)
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
