#!/usr/bin/python3
"""NTHMP benchmark 4 in the coupled mode (issue 31): the solitary-wave
run-up on the 1:19.85 beach with the 1D SWE offshore and the 2D SPH over the
beach, as the SPH spacing falls, against the law of Synolakis (1987) and
the SWE alone.

cases/coastal/bp4_coupled.prm at the SPH spacings of --spacings (default
0.02, 0.01 m; 0.005 m takes about 40 min on 2 threads), and
cases/coastal/bp4_solitary_runup.prm (the SWE alone, 0.02 m cells).
Measures, from summary.json: the maximum run-up R against
R/d = 2.831 sqrt(cot beta) (H/d)^(5/4), when and where; the coupling
ledger (SWE -> SPH through the interface, the SPH's inlet, the counted-once
imbalance); the crest at x = -2 m (in the SPH) against the SWE alone's; the
wall time, the SPH's particle-steps/s and sub-steps.

    bench/bp4_coupled.py --jobs 2
    bench/bp4_coupled.py --analyse-only

Runs go to --out (one folder each; a finished run is kept). The table goes to
bench/results/bp4_coupled[_TAG].{json,md}; runs of an uncommitted tree's
build are refused.
"""
import argparse
import csv
import json
import math
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor

from coupled_runs import ENV, root, save_series, series_arguments

CASE = os.path.join(root, "cases", "coastal", "bp4_coupled.prm")
CASE_SWE = os.path.join(root, "cases", "coastal", "bp4_solitary_runup.prm")
H, D, COT = 0.0185, 1.0, 19.85
LAW = D * 2.831 * math.sqrt(COT) * (H / D) ** 1.25


def run(binary, out, name, spacing, threads):
    d = os.path.join(out, name)
    if os.path.exists(os.path.join(d, "summary.json")):
        return name
    if spacing is None:
        args = [binary, "run", CASE_SWE, "-o", d, "--overwrite", "-s", "Output/Field interval=0"]
    else:
        args = [binary, "run", CASE, "-o", d, "--overwrite", "-s", "SPH/Particle spacing=%g" % spacing,
                "-s", "Output/Field interval=0", "-s", "SPH/Threads=%d" % threads]
    with open(d + ".log", "w") as log:
        subprocess.run(args, env=ENV, stdout=log, stderr=subprocess.STDOUT, check=True)
    return name


def crest(folder, name="near_shore", depth=2 / 19.85):
    rows = list(csv.DictReader(open(os.path.join(folder, "gauges.csv"))))
    return max(float(r[name]) for r in rows) - depth


def markdown(rows, versions, command):
    t = ["# NTHMP BP4 coupled: the SWE offshore, the SPH over the beach", "",
         "`%s` with the tsunamix build %s (cases/coastal/bp4_coupled.prm: H/d = 0.0185, "
         "1:19.85 beach, d = 1 m, the SPH from x_i = -5 m; the law R/d = 2.831 sqrt(cot beta) "
         "(H/d)^(5/4) gives R = %.5f m)." % (command, ", ".join(sorted(versions)), LAW), "",
         "| run | SPH spacing (m) | R / spacing | R (m) | vs law | t of max (s) | x of max (m) | "
         "crest at x = -2 m (mm) | SWE -> SPH (kg/m) | SPH inlet (kg/m) | counted-once imbalance | "
         "wall (s) | particle-steps/s |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        sp = r["spacing"]
        t.append("| %s | %s | %s | %.5f | %+.2f %% | %.2f | %.3f | %.2f | %s | %s | %s | %.0f | %s |"
                 % (r["name"], "—" if sp is None else "%g" % sp, "—" if sp is None else "%.1f" % (r["R"] / sp),
                    r["R"], 100 * (r["R"] / LAW - 1), r["t_max"], r["x_max"], 1e3 * r["crest"],
                    "—" if sp is None else "%.2f" % r["swe_to_sph"],
                    "—" if sp is None else "%.2f" % r["sph_in"],
                    "—" if sp is None else "%.1e" % r["imbalance"], r["wall"],
                    "—" if sp is None else "%.3g" % r["pps"]))
    t += ["", "The SWE alone is bench/results/coastal_runup.md's 0.02 m run. Wall times are what "
          "these runs took on the 2-core development machine, one OpenMP thread each (SPH/Threads "
          "= --threads), two at a time with --jobs 2: not a speed benchmark.", ""]
    return "\n".join(t) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    series_arguments(ap, "bp4_coupled")
    ap.add_argument("--spacings", default="0.02,0.01")
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    todo = [("swe_alone", None)] + [("coupled_dx%g" % float(s), float(s)) for s in a.spacings.split(",")]
    os.makedirs(a.out, exist_ok=True)
    if not a.analyse_only:
        with ThreadPoolExecutor(a.jobs) as pool:
            list(pool.map(lambda r: run(a.binary, a.out, r[0], r[1], a.threads), todo[::-1]))
    rows, versions = [], set()
    for name, spacing in todo:
        d = os.path.join(a.out, name)
        if not os.path.exists(os.path.join(d, "summary.json")):
            continue
        s = json.load(open(os.path.join(d, "summary.json")))
        versions.add(s.get("version", "?"))
        c = s.get("coupling") or {}
        rows.append(dict(name=name, spacing=spacing, R=s["runup"]["max"], t_max=s["runup"]["t_max"],
                         x_max=s["runup"]["x_max"], crest=crest(d), wall=s["wall_seconds"],
                         swe_to_sph=c.get("exchange", {}).get("swe_to_sph"),
                         sph_in=c.get("sph", {}).get("inlet_net_inflow"),
                         imbalance=c.get("counted_once", {}).get("relative_imbalance"),
                         pps=s.get("particle_steps_per_second")))
    save_series("bp4_coupled", a.tag, "bench/bp4_coupled.py", rows, versions, markdown)


if __name__ == "__main__":
    main()
