#!/usr/bin/python3
"""The SPH over a beach (issue 31): the solitary-wave run-up on a 1:5 beach
in the 2D SPH and the 1D SWE as the spacing falls, against the law of
Synolakis (1987).

cases/coastal/sph_solitary_beach.prm (2D SPH, H/d = 0.05, d = 0.2 m) at the
particle spacings of --spacings (default 0.02, 0.01, 0.005 m: 10, 20, 40
particles over the depth) and its twin sph_solitary_beach_swe.prm (1D SWE)
at the cells of --cells (default 0.02, 0.01, 0.005, 0.0025 m). Measures, from
summary.json: the maximum run-up R against R/d = 2.831 sqrt(cot beta)
(H/d)^(5/4), when and where; the mass ledger; the wall time and the
throughput.

    bench/sph_runup_beach.py --jobs 2            # all runs, two at a time
    bench/sph_runup_beach.py --analyse-only      # the runs already in --out

Runs go to --out (one folder each; a finished run is kept). The table goes to
bench/results/sph_runup_beach[_TAG].{json,md}; runs of an uncommitted tree's
build are refused.
"""
import argparse
import json
import math
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor

from coupled_runs import ENV, root, save_series, series_arguments

CASES = {"sph": os.path.join(root, "cases", "coastal", "sph_solitary_beach.prm"),
         "swe": os.path.join(root, "cases", "coastal", "sph_solitary_beach_swe.prm")}
H, D, COT = 0.01, 0.2, 5.0
LAW = D * 2.831 * math.sqrt(COT) * (H / D) ** 1.25


def runs(spacings, cells):
    """(name, solver, spacing) of every run, the longest first."""
    out = [("sph_dx%g" % s, "sph", s) for s in sorted(spacings)]
    return out + [("swe_dx%g" % c, "swe", c) for c in sorted(cells)]


def run(binary, out, name, solver, spacing):
    d = os.path.join(out, name)
    if os.path.exists(os.path.join(d, "summary.json")):
        return name
    key = "SPH/Particle spacing" if solver == "sph" else "SWE/Cell size"
    args = [binary, "run", CASES[solver], "-o", d, "--overwrite", "-s", "%s=%g" % (key, spacing),
            "-s", "Output/Field interval=0"]
    with open(d + ".log", "w") as log:
        subprocess.run(args, env=ENV, stdout=log, stderr=subprocess.STDOUT, check=True)
    return name


def markdown(rows, versions, command):
    t = ["# The SPH over a beach: solitary-wave run-up on a 1:5 beach against the law", "",
         "`%s` with the tsunamix build %s (cases/coastal/sph_solitary_beach.prm and its SWE "
         "twin: H/d = 0.05, d = 0.2 m, 1:5 beach; the law R/d = 2.831 sqrt(cot beta) "
         "(H/d)^(5/4) gives R = %.5f m)." % (command, ", ".join(sorted(versions)), LAW), "",
         "| solver | spacing (m) | d / spacing | R (m) | vs law | t of max (s) | x of max (m) | "
         "mass imbalance | wall (s) | throughput |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        t.append("| %s | %g | %g | %.5f | %+.2f %% | %.2f | %.3f | %.1e | %.1f | %.3g %s |"
                 % (r["solver"], r["spacing"], D / r["spacing"], r["R"], 100 * (r["R"] / LAW - 1),
                    r["t_max"], r["x_max"], r["imbalance"], r["wall"], r["throughput"],
                    "particle-steps/s" if r["solver"] == "sph" else "cell-updates/s"))
    for solver in ("sph", "swe"):
        series = sorted((r for r in rows if r["solver"] == solver), key=lambda r: -r["spacing"])
        for a, b, c in zip(series, series[1:], series[2:]):
            d1, d2 = b["R"] - a["R"], c["R"] - b["R"]
            if d1 * d2 > 0 and d2 != 0:
                p = math.log2(d1 / d2)
                t.append("")
                t.append("%s %g/%g/%g m: observed order %.2f, Richardson limit R = %.5f m (%+.1f %% of the law)"
                         % (solver.upper(), a["spacing"], b["spacing"], c["spacing"], p,
                            c["R"] + d2 / (2 ** p - 1), 100 * ((c["R"] + d2 / (2 ** p - 1)) / LAW - 1)))
    t += ["", "The SPH's shoreline is the landward end of the water counting every fluid "
          "particle with two fluid neighbours (sph/probes.h, shoreline_position()); the "
          "SWE's is where the surface of the last node deeper than 1e-4 m meets the bed "
          "(docs/swe.md §9). Wall times are what these runs took, one OpenMP thread each, "
          "on the 2-core development machine while it also ran other work: they are not a "
          "speed benchmark.", ""]
    return "\n".join(t) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    series_arguments(ap, "sph_runup_beach")
    ap.add_argument("--spacings", default="0.02,0.01,0.005")
    ap.add_argument("--cells", default="0.02,0.01,0.005,0.0025")
    a = ap.parse_args()
    todo = runs([float(s) for s in a.spacings.split(",")], [float(c) for c in a.cells.split(",")])
    os.makedirs(a.out, exist_ok=True)
    if not a.analyse_only:
        with ThreadPoolExecutor(a.jobs) as pool:
            list(pool.map(lambda r: run(a.binary, a.out, *r), todo))
    rows, versions = [], set()
    for name, solver, spacing in todo:
        f = os.path.join(a.out, name, "summary.json")
        if not os.path.exists(f):
            continue
        s = json.load(open(f))
        versions.add(s.get("version", "?"))
        rows.append(dict(name=name, solver=solver, spacing=spacing, R=s["runup"]["max"],
                         t_max=s["runup"]["t_max"], x_max=s["runup"]["x_max"],
                         imbalance=s["mass"]["relative_imbalance"], wall=s["wall_seconds"],
                         throughput=s.get("particle_steps_per_second") if solver == "sph" else
                         s.get("cell_updates_per_second")))
    rows.sort(key=lambda r: (r["solver"], -r["spacing"]))
    save_series("sph_runup_beach", a.tag, "bench/sph_runup_beach.py", rows, versions, markdown)


if __name__ == "__main__":
    main()
