#!/usr/bin/env python3
"""The headline run (issue 10): the seed's test 1 (dry bed, d0 = 0.40 m) in coupled mode
at the seed's 5 mm particle spacing, 10 s of flow, on this machine.

The 50 m reservoir is in the SWE (5 cm cells), the SPH covers x >= -1.20 m: the dam, the
14 m channel and every gauge. c0 = 40 m/s is the validation suite's rule (10 x the
front's 2 sqrt(g d0)); the seed took 125 m/s, which costs 3.1 x the steps.

    /usr/bin/python3 bench/coupled_headline.py                 # about 2 h on 2 cores
    /usr/bin/python3 bench/coupled_headline.py --record-only   # adopt a finished run

Writes DIR/validate.json (the record the validation report reads, as for the suite's own
runs), bench/results/coupled_headline.json and a page of its own,
bench/results/coupled_headline.md with docs/figures/coupled_test1_dx5mm.png (its gauges
and profile against Ritter and, where the validation suite's coarse runs are in
out/validation/coarse, against them; --results and --figure move them); the validation
report shows the run as "Test 1 coupled at the seed's spacing" when DIR is
out/headline/coupled_t1_dx5mm. Neither page is overwritten with another run's numbers
unless --overwrite.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
CASE = "cases/multiscale/test1_dry_d040.prm"
OVERRIDES = [("SPH/Particle spacing", "0.005"), ("SPH/Speed of sound", "40"), ("End time", "10"),
             ("Output/Field interval", "1"), ("Output/Checkpoint interval", "600"),
             ("Gauges/Velocity profile interval", "0.1")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "tsunamix"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "headline", "coupled_t1_dx5mm"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--record-only", action="store_true",
                    help="do not run: record the finished run in --out")
    ap.add_argument("--results", default=os.path.join(ROOT, "bench", "results"))
    ap.add_argument("--figure", default=os.path.join(ROOT, "docs", "figures"))
    ap.add_argument("--suite", default=os.path.join(ROOT, "out", "validation", "coarse"),
                    help="the validation suite's coarse runs to compare with (sph-t1, swe-t1)")
    ap.add_argument("--overwrite", action="store_true",
                    help="replace a results page of another run")
    a = ap.parse_args()
    cmd = [a.exe, "run", os.path.join(ROOT, CASE), "-o", a.out]
    for name, value in OVERRIDES:
        cmd += ["-s", "%s=%s" % (name, value)]
    rc = 0
    if not a.record_only:
        env = dict(os.environ, OMP_NUM_THREADS=str(a.threads), OMP_WAIT_POLICY="PASSIVE")
        start = time.time()
        rc = subprocess.call(cmd, env=env)
        print("wall %.0f s, exit %d" % (time.time() - start, rc))
    summary_path = os.path.join(a.out, "summary.json")
    if not os.path.isfile(summary_path):
        sys.exit("no summary.json in %s" % a.out)
    s = json.load(open(summary_path))
    ok = rc == 0 and s.get("end_time", 0) >= 10.0 - 1e-9
    record = {"spec": {"key": "coupled-t1-dx5mm", "mode": "coupled", "case": CASE,
                       "overrides": OVERRIDES},
              "commands": [" ".join([os.path.relpath(a.exe, ROOT), "run", CASE, "-o",
                                     os.path.relpath(a.out, ROOT)] + ["'%s'" % c if " " in c else c
                                                                      for c in cmd[5:]])],
              "threads": s.get("threads_per_rank"), "status": "ok" if ok else "failed",
              "wall_seconds": s.get("wall_seconds")}
    with open(os.path.join(a.out, "validate.json"), "w") as f:
        json.dump(record, f, indent=1)
    cpl = s.get("coupling", {})
    res = {"version": s.get("version"), "machine": "%s, %d cores" % (platform.machine(), os.cpu_count()),
           "threads": s.get("threads_per_rank"), "mpi_ranks": s.get("mpi_ranks"),
           "wall_seconds": s.get("wall_seconds"), "wall_hours": (s.get("wall_seconds") or 0) / 3600.0,
           "end_time": s.get("end_time"), "sizes": s.get("sizes"),
           "sph_substeps": cpl.get("time", {}).get("sph_substeps"),
           "swe_steps": cpl.get("time", {}).get("swe_steps"),
           "particle_steps_per_second": s.get("particle_steps_per_second"),
           "counted_once_relative_imbalance": cpl.get("counted_once", {}).get("relative_imbalance"),
           "arrival_times": s.get("arrival_times"),
           "sustained_arrival_times": s.get("sustained_arrival_times"),
           "status": record["status"]}
    print(json.dumps(res, indent=1))
    if not ok:
        print("the run did not finish: %s left as it is" % a.results, file=sys.stderr)
        return 1
    os.makedirs(a.results, exist_ok=True)
    json_path = os.path.join(a.results, "coupled_headline.json")
    md_path = os.path.join(a.results, "coupled_headline.md")
    try:
        old = json.load(open(json_path)) if os.path.isfile(json_path) else None
    except ValueError:
        old = {"version": "unreadable"}
    same = old is not None and (old.get("version"), old.get("wall_seconds")) == (
        res["version"], res["wall_seconds"])
    if not a.overwrite and not same and (old is not None or os.path.isfile(md_path)):
        sys.exit("%s holds another run (tsunamix %s); --overwrite replaces it" % (
            a.results, (old or {}).get("version", "?")))
    with open(json_path, "w") as f:
        json.dump(res, f, indent=1)
    page(a, record, res)
    return 0


def page(a, record, res):
    """bench/results/coupled_headline.md and its figure: the validation report's metrics of
    test 1 for this run, beside the suite's coarse SPH-only and SWE runs when present."""
    import numpy as np
    from validation import figures, measure, plan, report
    run = plan.Run("coupled-t1-dx5mm", "coupled", CASE, [],
                   dict(test=1, d0=0.4, h0=0.0, dx=0.005, reservoir=50.0, layers=80, still_layers=0,
                        group="headline", cost=0.0))
    d = measure.RunData(a.out, run)
    suite = {r.key: r for r in plan.build("coarse", ["sph", "swe"])}
    runs = {}
    for key in ("sph-t1", "swe-t1"):
        data = measure.RunData(os.path.join(a.suite, key), suite[key])
        if data.ok:
            runs[key] = data
    os.makedirs(a.figure, exist_ok=True)
    fig = figures.coupled_headline(runs, d, a.figure)
    m, r = report.table2_metrics(d, 1), report.references(1)
    others = [(k, report.table2_metrics(runs[k], 1)) for k in ("sph-t1", "swe-t1") if k in runs]
    names = {"sph-t1": "SPH-only, dx = 2 cm", "swe-t1": "SWE, 2 cm cells"}
    lines = ["# Test 1 coupled at the seed's spacing (issue 10's headline)", "",
             "`/usr/bin/python3 bench/coupled_headline.py` at tsunamix %s on %s, OpenMP threads: %s, "
             "MPI ranks: %s: **%.2f h** of wall time for %g s of flow. `cases/multiscale/test1_dry_d040.prm` "
             "with %s: the 50 m reservoir in the 1D SWE, the 2D SPH from x_i = %g m, `Coupling/Inlet "
             "condition = %s`. %s SPH sub-steps in %s SWE steps, %s to %s fluid particles, %s wall "
             "particles, %.3g particle-steps/s, counted-once mass imbalance %.1e." % (
                 res["version"], res["machine"], res["threads"], res["mpi_ranks"], res["wall_hours"],
                 res["end_time"] or 0,
                 ", ".join("%s = %s" % (n, d.prm.get(n, v)) for n, v in OVERRIDES),
                 d.prm_float("Coupling/Interface position", -1.2),
                 d.prm.get("Coupling/Inlet condition", "state (the default)"),
                 "{:,}".format(res["sph_substeps"] or 0),
                 "{:,}".format(res["swe_steps"] or 0), "{:,}".format((res["sizes"] or {}).get("particles", 0)),
                 "{:,}".format((res["sizes"] or {}).get("particles_final", 0)),
                 "{:,}".format((res["sizes"] or {}).get("wall_particles", 0)),
                 res["particle_steps_per_second"] or 0, res["counted_once_relative_imbalance"] or 0),
             "", "Metrics as in docs/validation/README.md (sustained arrivals: depth above 1 cm for "
             "0.1 s; the profile RMS over the wetted x range at the time the front reaches US7).", "",
             "| metric | reference | coupled, dx = %g mm | error |" % (
                 1000 * d.prm_float("SPH/Particle spacing", 0.005)) +
             "".join(" %s | error |" % names[k] for k, _ in others),
             "|---|---|---|---|" + "---|---|" * len(others)]

    def row(label, key, reference, ref_label, digits=3):
        cells = [label, ref_label]
        for mm in [m] + [o for _, o in others]:
            v = mm.get(key) if mm else None
            cells += [report.fmt(v, digits), report.fmt_err(v, reference, digits=digits)]
        lines.append("| " + " | ".join(cells) + " |")

    row("arrival at US1, sustained (s)", "arr_us1", r["arr_us1"], "%.3f (Ritter, 1 cm)" % r["arr_us1"])
    row("arrival at US7, first crossing (s)", "arr_us7_raw", r["arr_us7"], "%.3f (Ritter, 1 cm)" % r["arr_us7"])
    row("arrival at US7, sustained (s)", "arr_us7", r["arr_us7"], "%.3f (Ritter, 1 cm)" % r["arr_us7"])
    row("arrival at US7 against the friction front, f = 0.02 (s)", "arr_us7", r["friction_arr_us7"],
        "%.3f (Chanson, 1 cm)" % r["friction_arr_us7"])
    row("U, eq. (10), US1→US7 (m/s)", "u_us7", r["u_us7"], "%.3f (Ritter at 1 cm)" % r["u_us7"])
    row("depth at the dam at the profile time (m)", "h_dam", r["h_dam"], "%.4f (4 d0/9)" % r["h_dam"], 4)
    row("profile RMS(h − h_Ritter) (m)", "rms", None, "0", 4)
    lines.append("")
    near = report.interface_excess(d)
    if near is not None:
        _x_i, xn, excess = near
        k = int(np.argmax(np.abs(excess)))
        lines += ["**Across the interface.** At t = %.2f s (the front at US7) the profile between "
                  "x_i and the dam (the SPH side) departs from Ritter by at most %+.4f m (%+.1f %% "
                  "of d0), at x = %.2f m; the depth at the dam differs from 4 d0/9 by %s." % (
                      d.profile_time, excess[k], 100 * excess[k] / 0.4, xn[k],
                      report.fmt_err(m["h_dam"] if m else None, r["h_dam"])), ""]
    if fig:
        fig = os.path.join(a.figure, os.path.basename(fig))
        lines += ["![Test 1 coupled](%s)" % os.path.relpath(fig, a.results), "",
                  "*The profile when the front reached US7 (SWE left of x_i, SPH right) and the depth "
                  "at US1, US4 and US7, against Ritter, the friction front and the suite's coarse "
                  "runs.*", ""]
    lines += ["Command: `%s`." % record["commands"][0], ""]
    with open(os.path.join(a.results, "coupled_headline.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote %s" % os.path.join(a.results, "coupled_headline.md"))


if __name__ == "__main__":
    sys.exit(main())
