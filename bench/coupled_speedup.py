#!/usr/bin/env python3
"""Coupled against SPH-only, side by side (docs/performance.md, "Coupled mode").

Runs the seed's test 1 (dry bed, d0 = 0.40 m) for --end seconds at spacing
--dx twice, each on one OpenMP thread and both at once (they share the
machine alike): coupled (cases/multiscale/test1_dry_d040.prm: the 50 m
reservoir in the SWE) and SPH-only (cases/dam_break/test1_dry_d040.prm with
the same spacing and speed of sound and the full 50 m reservoir). Prints the
wall times, their ratio, the gauge RMS difference and the sustained
arrivals, and writes bench/results/coupled_speedup.json.

    bench/coupled_speedup.py                 # 2 cm, 10 s: about 27 min on this machine
    bench/coupled_speedup.py --end 2         # a quick look
    bench/coupled_speedup.py --set "SPH/Wall condition=log-law" --tag loglaw
                                             # both runs with the wall model
"""
import argparse
import json
import os
import subprocess
import sys

from coupled_runs import CASES, ENV, root, run_args, save_result

sys.path.insert(0, os.path.join(root, "tests", "tools"))
import coupled_checks as cc  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dx", type=float, default=0.02)
    ap.add_argument("--c0", type=float, default=40.0)
    ap.add_argument("--end", type=float, default=10.0)
    ap.add_argument("--exe", default=os.path.join(root, "build", "tsunamix"))
    ap.add_argument("--out", default="/tmp/tsunamix_coupled_speedup")
    ap.add_argument("--set", action="append", default=[], metavar="SECTION/NAME=VALUE",
                    help="a parameter for both runs (repeatable)")
    ap.add_argument("--tag", default="",
                    help="results go to bench/results/coupled_speedup_TAG.json")
    a = ap.parse_args()
    common = run_args(a.dx, a.c0, a.end, a.set)
    runs = CASES
    procs = {}
    for name, case in runs.items():
        d = os.path.join(a.out, name)
        procs[name] = subprocess.Popen([a.exe, "run", case, "-o", d] + common, env=ENV,
                                       stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    for name, p in procs.items():
        if p.wait() != 0:
            sys.exit("%s run failed" % name)
    s = {n: json.load(open(os.path.join(a.out, n, "summary.json"))) for n in runs}
    res = {"dx": a.dx, "c0": a.c0, "end_time": a.end, "settings": a.set,
           "wall_seconds": {n: s[n]["wall_seconds"] for n in runs},
           "particles": {n: s[n]["particles"] for n in runs},
           "speedup": s["sph"]["wall_seconds"] / s["coupled"]["wall_seconds"],
           # fluid particle-steps (the rate times the wall time): their ratio is
           # the speed-up if a particle-step cost the same in both runs, the
           # bound that the released water sets on the coupled run
           "fluid_particle_steps": {n: s[n]["particle_steps_per_second"] * s[n]["wall_seconds"]
                                    for n in runs},
           "wall_particles": {n: s[n]["sizes"].get("wall_particles", 0) for n in runs},
           "sph_steps": {"sph": s["sph"]["steps"],
                         "coupled": s["coupled"]["solver"]["coupling"]["time"]["sph_substeps"]},
           "stage_seconds": {n: (s[n]["solver"]["sph"] if n == "coupled" else s[n]["solver"])
                             .get("stage_seconds", {}) for n in runs},
           "machine": os.uname().nodename + ", " + str(os.cpu_count()) + " cores",
           "version": s["coupled"]["version"]}
    print("coupled %.1f s, SPH-only %.1f s: %.1f x" % (res["wall_seconds"]["coupled"],
                                                       res["wall_seconds"]["sph"], res["speedup"]))
    ps = res["fluid_particle_steps"]
    res["particle_step_ratio"] = ps["sph"] / ps["coupled"]
    print("fluid particle-steps: SPH-only %.3g, coupled %.3g: ratio %.1f (mean fluid particles "
          "%.0f and %.0f over %d and %d SPH steps)" %
          (ps["sph"], ps["coupled"], res["particle_step_ratio"],
           ps["sph"] / res["sph_steps"]["sph"], ps["coupled"] / res["sph_steps"]["coupled"],
           res["sph_steps"]["sph"], res["sph_steps"]["coupled"]))
    cc.versus(os.path.join(a.out, "coupled"), os.path.join(a.out, "sph"), 0.4, 0.01)
    save_result("coupled_speedup", a.tag, res)


if __name__ == "__main__":
    main()
