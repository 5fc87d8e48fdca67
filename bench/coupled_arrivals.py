#!/usr/bin/env python3
"""Coupled against SPH-only arrivals, as ensembles (docs/performance.md, "Coupled mode").

A single pair of runs cannot decide whether the coupled front arrives within
2 % of the SPH-only one at 2 cm: the no-slip front is one or two particles
thick, and a change of the speed of sound by 0.05 % moves a coupled run's
sustained arrivals by up to 4 % of the arrival time. So this runs each mode
as an ensemble of members that differ by such perturbations (physically
nothing: c0 by +-0.05 %, +0.1 %, the 50 m reservoir two spacings shorter), on
test 1 (d0 = 0.40 m, dry bed) at --dx, and reports per gauge the mean and
spread of the sustained arrivals (depth above 1 cm for 0.1 s,
tests/tools/coupled_checks.py) of each mode, and the difference of the
means with its standard error.

    bench/coupled_arrivals.py                       # 5 + 5 members, about 55 min
    bench/coupled_arrivals.py --coupled-members 10  # 5 SPH-only + 10 coupled
    bench/coupled_arrivals.py --set "SPH/Wall condition=log-law" --tag loglaw
    bench/coupled_arrivals.py --analyse-only        # the runs already in --out

Members run --jobs at a time, each on one OpenMP thread; results go to
bench/results/coupled_arrivals[_TAG].json.
"""
import argparse
import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

from coupled_runs import CASES, ENV, root, run_args, save_result

sys.path.insert(0, os.path.join(root, "tests", "tools"))
import coupled_checks as cc  # noqa: E402

GAUGES = ["US1", "US2", "US3", "US4", "US5", "US6", "US7"]
FRONT_TIMES = (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)  # s


def members(c0, dx, length):
    """The perturbations: each a list of -s settings (the first is none)."""
    sound = lambda f: ["SPH/Speed of sound=%.6g" % (c0 * f)]  # noqa: E731
    return [[], sound(1.0005), sound(0.9995), sound(1.001),
            ["Dam break/Reservoir length=%.6g" % (length - 2 * dx)],
            sound(1.0015), sound(0.999), sound(0.9985), sound(1.002),
            ["Dam break/Reservoir length=%.6g" % (length - 4 * dx)]]


def stats(v):
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
    return m, sd


def compare(sa, sc):
    """Means and standard deviations of the SPH-only and coupled samples, and
    the standard error of the difference of the means."""
    (ma, da), (mc, dc) = stats(sa), stats(sc)
    return {"sph_mean": ma, "sph_sd": da, "coupled_mean": mc, "coupled_sd": dc,
            "standard_error": math.sqrt(da ** 2 / len(sa) + dc ** 2 / len(sc))}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dx", type=float, default=0.02)
    ap.add_argument("--c0", type=float, default=40.0)
    ap.add_argument("--end", type=float, default=8.0, help="s (US7's front is in by 7.3 s)")
    ap.add_argument("--members", type=int, default=5, help="SPH-only members (at most 10)")
    ap.add_argument("--coupled-members", type=int, default=0,
                    help="coupled members (at most 10; 0: as many as SPH-only); they cost a "
                    "tenth, and their scatter is the larger")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--exe", default=os.path.join(root, "build", "tsunamix"))
    ap.add_argument("--out", default="/tmp/tsunamix_coupled_arrivals")
    ap.add_argument("--set", action="append", default=[], metavar="SECTION/NAME=VALUE",
                    help="a parameter for every run (repeatable)")
    ap.add_argument("--tag", default="")
    ap.add_argument("--threshold", type=float, default=0.01, help="m (the case's)")
    ap.add_argument("--analyse-only", action="store_true")
    a = ap.parse_args()
    perturb = members(a.c0, a.dx, 50.0)
    count = {"sph": a.members, "coupled": a.coupled_members or a.members}
    if not all(1 <= n <= len(perturb) for n in count.values()):
        ap.error("--members and --coupled-members: 1 to %d" % len(perturb))
    common = run_args(a.dx, a.c0, a.end, a.set)
    jobs = [(mode, i) for mode in ("sph", "coupled") for i in range(count[mode])]

    def run(job):
        mode, i = job
        d = os.path.join(a.out, "%s_%d" % (mode, i))
        extra = sum((["-s", x] for x in perturb[i]), [])
        rc = subprocess.call([a.exe, "run", CASES[mode], "-o", d] + common + extra, env=ENV,
                             stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
        if rc != 0:
            sys.exit("%s member %d failed (%d)" % (mode, i, rc))

    if not a.analyse_only:
        with ThreadPoolExecutor(a.jobs) as ex:
            list(ex.map(run, jobs))

    # per member: the sustained arrival at each gauge, and the front (front.csv:
    # the furthest particle of the water body) at FRONT_TIMES up to the end
    times = [T for T in FRONT_TIMES if T <= a.end]
    arrivals = {m: {g: [] for g in GAUGES} for m in CASES}
    fronts = {m: {T: [] for T in times} for m in CASES}
    for mode, i in jobs:
        d = os.path.join(a.out, "%s_%d" % (mode, i))
        t = cc.table(os.path.join(d, "gauges.csv"))
        for g in GAUGES:
            arrivals[mode][g].append(cc.sustained_arrival(t[g], t["t"], a.threshold))
        f = cc.table(os.path.join(d, "front.csv"))
        for T in times:
            k = min(range(len(f["t"])), key=lambda k: abs(f["t"][k] - T))
            fronts[mode][T].append(f["x_front"][k])
    version = json.load(open(os.path.join(a.out, "coupled_0", "summary.json")))["version"]
    res = {"dx": a.dx, "c0": a.c0, "end_time": a.end, "settings": a.set, "version": version,
           "members": {m: perturb[:count[m]] for m in count}, "threshold": a.threshold, "arrivals": arrivals, "gauges": {}}
    print("%-4s  %-17s  %-17s  %-14s  %s" % ("", "SPH-only (s)", "coupled (s)", "means differ",
                                             "members' spread (max-min, % of mean)"))
    worst = 0.0
    for g in GAUGES:
        sa, sc = arrivals["sph"][g], arrivals["coupled"][g]
        if None in sa or None in sc:
            print("%-4s  no sustained arrival in some member" % g)
            continue
        c = compare(sa, sc)
        ma, da, mc, dc = c["sph_mean"], c["sph_sd"], c["coupled_mean"], c["coupled_sd"]
        diff, se = mc / ma - 1, c["standard_error"] / ma
        worst = max(worst, abs(diff))
        res["gauges"][g] = dict(c, difference=diff, standard_error=se)
        print("%-4s  %.3f +- %.3f    %.3f +- %.3f    %+6.2f +- %.2f %%  SPH-only %.1f %%, "
              "coupled %.1f %%" % (g, ma, da, mc, dc, 100 * diff, 100 * se,
                                   100 * (max(sa) - min(sa)) / ma,
                                   100 * (max(sc) - min(sc)) / mc))
    res["largest_difference"] = worst
    print("largest difference of the means: %.2f %% (target 2 %%)" % (100 * worst))
    res["front"] = {}
    print("front x (m)  SPH-only           coupled            coupled ahead by")
    for T in times:
        c = compare(fronts["sph"][T], fronts["coupled"][T])
        c["difference"] = c["coupled_mean"] - c["sph_mean"]
        res["front"]["%g" % T] = c
        print("t = %g s     %6.3f +- %.3f    %6.3f +- %.3f    %+.3f +- %.3f m" %
              (T, c["sph_mean"], c["sph_sd"], c["coupled_mean"], c["coupled_sd"],
               c["difference"], c["standard_error"]))
    save_result("coupled_arrivals", a.tag, res)


if __name__ == "__main__":
    main()
