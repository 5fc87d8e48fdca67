#!/usr/bin/env python3
"""The headline run (issue 10): the seed's test 1 (dry bed, d0 = 0.40 m) in coupled mode
at the seed's 5 mm particle spacing, 10 s of flow, on this machine.

The 50 m reservoir is in the SWE (5 cm cells), the SPH covers x >= -1.20 m: the dam, the
14 m channel and every gauge. c0 = 40 m/s is the validation suite's rule (10 x the
front's 2 sqrt(g d0)); the seed took 125 m/s, which costs 3.1 x the steps.

    /usr/bin/python3 bench/coupled_headline.py                 # about 2 h on 2 cores
    /usr/bin/python3 bench/coupled_headline.py --record-only   # adopt a finished run

Writes DIR/validate.json (the record the validation report reads, as for the suite's own
runs) and bench/results/coupled_headline.json; the validation report shows the run as
"Test 1 coupled at the seed's spacing" when DIR is out/headline/coupled_t1_dx5mm.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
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
              "commands": [" ".join(cmd[:1] + ["run", CASE, "-o", a.out] + cmd[5:])],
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
    os.makedirs(os.path.join(ROOT, "bench", "results"), exist_ok=True)
    with open(os.path.join(ROOT, "bench", "results", "coupled_headline.json"), "w") as f:
        json.dump(res, f, indent=1)
    print(json.dumps(res, indent=1))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
