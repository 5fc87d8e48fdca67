#!/usr/bin/env python3
"""Vertical release (the flume's generation, seed eq. 8) against the dam break.

Runs the six Table 2 tests twice at the validation report's coarse SPH
resolution (scripts/validation/plan.py): as a dam break (cases/dam_break/,
shortened reservoir as in the report) and as the flume generated them
(cases/vertical_release/: a critical inflow of q = Q0/W at x = 0). Compares
arrival times and eq. (10) celerities at the seven gauges with each other and
with Ritter/Stoker, and the gauge depths of the two set-ups (RMS difference
over the time both are wet, in units of d0). Writes
docs/validation/vertical_release.md and figures/vertical_release_gauges.png.

    PYTHONPATH=scripts python3 -m validation.vertical_release [--jobs 2] [--work out/vertical_release]
"""

import argparse
import concurrent.futures as cf
import json
import math
import os
import subprocess

import numpy as np

from . import plan, reference

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

CASES = {1: "test1_dry_d040", 2: "test2_dry_d063", 3: "test3_dry_d082",
         4: "test4_wet_d040", 5: "test5_wet_d063", 6: "test6_wet_d082"}


def runs():
    out = []
    for test, spec in plan.TESTS.items():
        d0, h0 = spec["d0"], spec["h0"]
        res = plan.RESOLUTIONS["coarse"]
        dx = res["wet_dx"] if h0 > 0 else d0 / res["dry_layers"]
        c0 = plan.sound_speed(d0, False)
        end = plan.sph_end_time(d0, h0, plan.GAUGES[-1][1], extra=0.5)
        common = [("SPH/Particle spacing", "%.10g" % dx), ("SPH/Speed of sound", "%g" % c0),
                  ("End time", "%g" % end), ("Output/Field interval", "0"),
                  ("Output/Checkpoint interval", "0"), ("Gauges/Velocity profile interval", "0")]
        db = common + [("Dam break/Reservoir length", "%g" % plan.RESERVOIR[test])]
        if h0 > 0:
            db.append(("Dam break/Channel length", "%g" % plan.WET_CHANNEL))
        out.append(dict(key="db%d" % test, test=test, case=spec["case"], over=db, d0=d0, h0=h0))
        out.append(dict(key="vr%d" % test, test=test,
                        case="cases/vertical_release/%s.prm" % CASES[test], over=common,
                        d0=d0, h0=h0))
    return out


def execute(exe, work, r, force):
    d = os.path.join(work, r["key"])
    if os.path.exists(os.path.join(d, "summary.json")) and not force:
        return r["key"], 0.0
    cmd = [exe, "run", os.path.join(ROOT, r["case"]), "-o", d, "--overwrite"]
    for k, v in r["over"]:
        cmd += ["-s", "%s=%s" % (k, v)]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="PASSIVE")
    with open(d + ".log", "w") as log:
        subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, check=True)
    return r["key"], json.load(open(os.path.join(d, "summary.json")))["wall_seconds"]


def load(work, key):
    d = os.path.join(work, key)
    g = np.genfromtxt(os.path.join(d, "gauges.csv"), delimiter=",", names=True)
    s = json.load(open(os.path.join(d, "summary.json")))
    q = np.genfromtxt(os.path.join(d, "discharge.csv"), delimiter=",", names=True)
    return g, s, q


def fmt(v, p=2):
    return "–" if v is None else ("%.*f" % (p, v))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--work", default=os.path.join(ROOT, "out", "vertical_release"))
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "tsunamix"))
    ap.add_argument("--force", action="store_true", help="run again even where results exist")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    rs = runs()
    with cf.ThreadPoolExecutor(a.jobs) as pool:
        for key, wall in pool.map(lambda r: execute(a.exe, a.work, r, a.force), rs):
            print("%s done (%.0f s)" % (key, wall), flush=True)

    # the version every run was made with (summary.json), not the tree's now
    versions = sorted({json.load(open(os.path.join(a.work, r["key"], "summary.json")))["version"]
                       for r in rs})
    version = ", ".join(versions)
    names = [n for n, _ in plan.GAUGES]
    xs = [x for _, x in plan.GAUGES]
    rows, summary = [], []
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 3, figsize=(15, 7.5), sharex=False)
    for test in range(1, 7):
        d0, h0 = plan.TESTS[test]["d0"], plan.TESTS[test]["h0"]
        gd, sd, qd = load(a.work, "db%d" % test)
        gv, sv, qv = load(a.work, "vr%d" % test)
        th = [reference.arrival(x, d0, h0, plan.THRESHOLD) for x in xs]
        ad = [sd["arrival_times"][n] for n in names]
        av = [sv["arrival_times"][n] for n in names]
        # eq. (10) celerity US1 -> US7
        cd = reference.celerity_eq10(xs[-1], xs[0], ad[-1], ad[0])
        cv = reference.celerity_eq10(xs[-1], xs[0], av[-1], av[0])
        ct = reference.celerity_eq10(xs[-1], xs[0], th[-1], th[0])
        # gauge depths: RMS difference over the common samples after the first arrival
        rms = []
        for n in names:
            t = gd["t"]
            hv = np.interp(t, gv["t"], gv[n])
            m = (t <= min(gd["t"][-1], gv["t"][-1])) & ((gd[n] > h0 + 0.01) | (hv > h0 + 0.01))
            rms.append(float(np.sqrt(np.mean((gd[n][m] - hv[m]) ** 2)) / d0) if m.any() else None)
        # the inflow state: depth and discharge at US1 against Ritter/Stoker at x = 2 m
        q0 = 4.0 / 9.0 * d0 * math.sqrt(9.81 * 4.0 / 9.0 * d0)
        k = gv["t"] > gv["t"][-1] - 1.0
        q_in = float(np.mean(sv["mass"]["inflow"])) / 1000.0 / sv["end_time"]
        rows.append((test, d0, h0, ad, av, th, cd, cv, ct, rms, q_in / q0))
        summary.append(dict(test=test, d0=d0, h0=h0, arrival_dam_break=ad,
                            arrival_vertical_release=av, arrival_theory=th,
                            celerity_dam_break=cd, celerity_vertical_release=cv,
                            celerity_theory=ct, depth_rms_over_d0=rms,
                            wall_seconds=[sd["wall_seconds"], sv["wall_seconds"]],
                            fluid_particles_final=[sd["sizes"]["particles_final"],
                                                   sv["sizes"]["particles_final"]],
                            mean_inflow_over_q0=q_in / q0))
        ax = axes[(test - 1) // 3][(test - 1) % 3]
        for n, c in zip(["US1", "US4", "US7"], ["C0", "C1", "C2"]):
            ax.plot(gd["t"], gd[n], color=c, lw=1.2, label="%s dam break" % n)
            ax.plot(gv["t"], gv[n], color=c, lw=1.2, ls="--", label="%s vertical release" % n)
            x = dict(plan.GAUGES)[n]
            tt = np.linspace(0.05, gd["t"][-1], 400)
            ax.plot(tt, [reference.stoker_profile(x, t, d0, h0)[0] for t in tt], color=c,
                    lw=0.8, ls=":", label="%s %s" % (n, "Stoker" if h0 > 0 else "Ritter"))
        ax.set_title("test %d: d0 = %.2f m, h0 = %.2f m" % (test, d0, h0))
        ax.set_xlabel("t (s)")
        ax.set_ylabel("h (m)")
        if test == 1:
            ax.legend(fontsize=7, ncol=1)
    fig.suptitle("Dam break (solid) and vertical release (dashed) at the coarse SPH resolution, "
                 "with the exact solution (dotted) — tsunamix %s" % version)
    fig.tight_layout()
    figdir = os.path.join(ROOT, "docs", "validation", "figures")
    os.makedirs(figdir, exist_ok=True)
    fig.savefig(os.path.join(figdir, "vertical_release_gauges.png"), dpi=110)
    json.dump(dict(version=version, tests=summary),
              open(os.path.join(ROOT, "docs", "validation", "vertical_release.json"), "w"),
              indent=1)

    md = ["# Vertical release against dam break (seed eq. 8)", "",
          "Generated by `PYTHONPATH=scripts python3 -m validation.vertical_release` at tsunamix `%s`, "
          "coarse SPH resolution of the validation report (dry: 20 particles over d0; wet: "
          "dx = 0.025 m; c0 = 10 x 2 sqrt(g d0)). Dam break: `cases/dam_break/` with the "
          "report's shortened reservoir (8-10 m) and 24 m wet channel. Vertical release: "
          "`cases/vertical_release/`, a critical inflow h_c = 4/9 d0, U_c = sqrt(g h_c) at "
          "x = 0 (the state of Ritter's and Stoker's solutions at the dam; see the cases' "
          "README). Arrival: first crossing of h0 + 1 cm; celerity: eq. (10) from US1 to US7; "
          "RMS: gauge depths of the two set-ups, while either is wet, over d0." % version, "",
          "| test | d0 | h0 | US1 arrival DB / VR / theory (s) | US7 arrival DB / VR / theory (s) "
          "| celerity US1-US7 DB / VR / theory (m/s) | max RMS(DB - VR)/d0 | VR inflow / Q0 |",
          "|---|---|---|---|---|---|---|---|"]
    for (test, d0, h0, ad, av, th, cd, cv, ct, rms, qr) in rows:
        md.append("| %d | %.2f | %.2f | %s / %s / %s | %s / %s / %s | %s / %s / %s | %s | %.3f |" % (
            test, d0, h0, fmt(ad[0]), fmt(av[0]), fmt(th[0]), fmt(ad[-1]), fmt(av[-1]), fmt(th[-1]),
            fmt(cd), fmt(cv), fmt(ct), fmt(max(r for r in rms if r is not None), 3), qr))
    md += ["", "![gauges](figures/vertical_release_gauges.png)", "",
           "Per-gauge numbers: `docs/validation/vertical_release.json`.", ""]
    notes = os.path.join(ROOT, "docs", "validation", "vertical_release_notes.md")
    if os.path.exists(notes):
        md += [open(notes).read()]
    open(os.path.join(ROOT, "docs", "validation", "vertical_release.md"), "w").write("\n".join(md))
    print("\n".join(md))


if __name__ == "__main__":
    main()
