#!/usr/bin/env python3
"""Uniform open-channel flow with the log-law wall (issue 11): the periodic
channel of cases/periodic_channel/uniform_flow.prm (h = 0.1 m, 2D) on the
slope for which the law's own uniform flow has U = 1 m/s, at three particle
spacings and for k_s = 0 and 1 mm. Measured over the second half of each run:

* u_tau of the wall-law force (summary.json solver.wall_law_force, the mean
  force on the floor over the second half / (rho L)) against sqrt(g h sin(theta)),
  the uniform-flow balance;
* the friction factor f = 8 (u_tau / U)^2 with U = q / h at the gauges,
  against Colebrook-White (open-channel form) and the law's own depth mean;
* the spread of f across the spacings.

    python3 bench/wall_model_channel.py [--exe build/tsunamix] [--end 60] [--out out/wall_channel]
        [--set "SPH/Smagorinsky filter width ratio=2.5"]

Prints a table and writes wall_model_channel.json in the output folder.
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

G, RHO = 9.81, 1000.0
H, LENGTH = 0.1, 0.5


sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
from validation.reference import colebrook_friction_factor as colebrook  # noqa: E402
from validation.reference import wall_law_friction_factor as f_law  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--exe", default=os.path.join(root, "build", "tsunamix"))
    ap.add_argument("--end", type=float, default=60.0, help="simulated seconds per run")
    ap.add_argument("--out", default=os.path.join(root, "out", "wall_channel"))
    ap.add_argument("--spacings", default="0.02,0.0133333333,0.01")
    ap.add_argument("--roughness", default="0,1e-3")
    ap.add_argument("--set", action="append", default=[], metavar="PATH=VALUE",
                    help="extra parameter override for every run (repeatable)")
    a = ap.parse_args()
    case = os.path.join(root, "cases", "periodic_channel", "uniform_flow.prm")
    rows = []
    for ks in [float(v) for v in a.roughness.split(",")]:
        f0 = f_law(1.0, H, ks)
        S = f0 / (8 * G * H)  # tan(theta): the law's uniform flow at U = 1 m/s
        for dx in [float(v) for v in a.spacings.split(",")]:
            d = os.path.join(a.out, "ks%g_dx%g" % (ks, dx))
            if not os.path.isfile(os.path.join(d, "summary.json")):
                cmd = [a.exe, "run", case, "-o", d, "--overwrite",
                       "-s", "End time=%g" % a.end, "-s", "Periodic channel/Initial velocity=1.0",
                       "-s", "SPH/Particle spacing=%.10g" % dx, "-s", "SPH/Bed slope=%.10g" % S,
                       "-s", "SPH/Wall condition=log-law",
                       "-s", "SPH/Equivalent sand roughness=%g" % ks,
                       "-s", "SPH/Speed of sound=15", "-s", "Gauges/Velocity profile interval=1"]
                for extra in a.set:
                    cmd += ["-s", extra]
                print(" ".join(cmd), flush=True)
                subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            s = json.load(open(os.path.join(d, "summary.json")))
            q = np.genfromtxt(os.path.join(d, "discharge.csv"), delimiter=",", names=True)
            h = np.genfromtxt(os.path.join(d, "gauges.csv"), delimiter=",", names=True)
            half = q["t"] > 0.5 * a.end
            U = float(np.mean((q["A"] + q["B"])[half]) / np.mean((h["A"] + h["B"])[half]))
            depth = float(np.mean((h["A"] + h["B"])[half]) / 2)
            Fx = s["solver"]["wall_law_force"]["mean_force_second_half"][0]
            sin = S / math.sqrt(1 + S * S)
            ut = math.sqrt(Fx / (RHO * LENGTH))
            ut_balance = math.sqrt(G * depth * sin)
            f = 8 * (ut / U) ** 2
            row = dict(ks=ks, dx=dx, slope=S, U=U, depth=depth, u_tau=ut, u_tau_balance=ut_balance,
                       f=f, f_colebrook=colebrook(U, depth, ks), f_law=f_law(U, depth, ks),
                       wall_seconds=s["wall_seconds"])
            rows.append(row)
            print("k_s %-6g dx %-7.4g U %.4f  u_tau %.5f vs sqrt(g h S) %.5f (%+.1f %%)  "
                  "f %.5f  Colebrook %.5f (%+.1f %%)  law %.5f (%+.1f %%)" %
                  (ks, dx, U, ut, ut_balance, 100 * (ut / ut_balance - 1), f, row["f_colebrook"],
                   100 * (f / row["f_colebrook"] - 1), row["f_law"], 100 * (f / row["f_law"] - 1)),
                  flush=True)
        fs = [r["f"] for r in rows if r["ks"] == ks]
        print("k_s %g: f spread across spacings %.1f %%" % (ks, 100 * (max(fs) - min(fs)) / np.mean(fs)))
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "wall_model_channel.json"), "w") as out:
        json.dump(rows, out, indent=1)


if __name__ == "__main__":
    sys.exit(main())
