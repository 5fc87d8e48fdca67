#!/usr/bin/python3
"""MPI scaling of the SPH solver (issue 5), measured with build/tsunamix.

strong: a 2D dam break of ~10^5 fluid particles (d0 = 0.4 m, dx = 5 mm,
        6.25 m reservoir), the same run on 1 and 2 ranks (1 thread each) and
        on 1 rank x 2 threads; speed-up and efficiency of the time loop.
weak:   the reservoir grows with the rank count (fixed particles per rank),
        1, 2, 4 ranks (4 is oversubscribed on a 2-core machine, so its wall
        time says nothing; the communication volume per rank and step does).
imbalance: a coarse dam break run to the end (the water pours into the
        channel), with the load-imbalance history.

Every figure comes from the runs' summary.json. Results: a JSON file and a
Markdown table on stdout. Usage:
    bench/sph_scaling.py [--build build] [--out bench/results] [--quick] [--repeat N]
                         [--only strong|weak|imbalance]...
"""
import argparse, json, os, platform, subprocess, sys, tempfile, time

ap = argparse.ArgumentParser()
ap.add_argument("--build", default="build")
ap.add_argument("--out", default="bench/results")
ap.add_argument("--quick", action="store_true", help="smaller runs (a smoke test)")
ap.add_argument("--only", choices=["strong", "weak", "imbalance"], action="append")
ap.add_argument("--repeat", type=int, default=1,
                help="strong: run the (1 rank, 2 ranks, 2 threads) triple this many times, "
                     "interleaved, and report the median speed-up (the machine's speed drifts)")
a = ap.parse_args()
exe = os.path.abspath(os.path.join(a.build, "tsunamix"))
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMP_WAIT_POLICY="PASSIVE")
work = tempfile.mkdtemp(prefix="sph_scaling_")


def run(name, np_, threads, overrides):
    out = os.path.join(work, name)
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-np",
           str(np_), exe, "run", "-o", out]
    base = ["Mode=sph", "Output/Field interval=0", "Gauges/Velocity profile interval=0",
            "SPH/Threads=%d" % threads]
    for s in base + overrides:
        cmd += ["-s", s]
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    cmd.insert(cmd.index("run") + 1, os.path.join(root, "tests", "cli", "coarse_sph.prm"))
    t = time.time()
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("run %s failed (%d):\n%s" % (name, r.returncode, r.stdout[-2000:] + r.stderr[-2000:]))
    s = json.load(open(os.path.join(out, "summary.json")))
    st = s["solver"]
    return {"name": name, "ranks": np_, "threads": threads, "particles": s["particles"],
            "steps": s["steps"], "loop_seconds": s["wall_seconds"],
            "seconds_per_step": s["wall_seconds"] / max(1, s["steps"]),
            "particle_steps_per_second": s["particle_steps_per_second"],
            "stage_seconds_max": st["stage_seconds"],
            "halo_bytes_per_step_total": st["halo"]["bytes_per_step"],
            "halo_bytes_per_step_per_rank": st["halo"]["bytes_per_step"] / np_,
            "ghosts_per_rank": st["halo"]["ghosts_final_mean"],
            "load_imbalance_max": st["load_imbalance"]["max"],
            "load_imbalance_mean": st["load_imbalance"]["mean"],
            "compute_time_max_over_mean": st["load_imbalance"]["compute_time_max_over_mean"],
            "repartitions": st["load_imbalance"]["repartitions"],
            "load_imbalance_measured_max": st["load_imbalance"]["measured_max"],
            "load_imbalance_measured_mean": st["load_imbalance"]["measured_mean"],
            "rank_speeds": st["load_imbalance"]["rank_speeds"],
            "imbalance_history": st["load_imbalance"]["history_build_predicted_measured_repartitioned"],
            "process_seconds": time.time() - t}


def case(L, dx, end, channel=10.0):
    return ["Dam break/Reservoir length=%g" % L, "Dam break/Impoundment depth=0.4",
            "Dam break/Channel length=%g" % channel, "SPH/Particle spacing=%g" % dx,
            "SPH/Speed of sound=40", "End time=%g" % end,
            "Gauges/Names=US1", "Gauges/Positions=2.0"]


res = {"machine": {"host": platform.node(), "cpus": os.cpu_count(),
                   "cpu": next((l.split(":")[1].strip() for l in open("/proc/cpuinfo")
                                if l.startswith("model name")), "?"),
                   "load_before": os.getloadavg()[0]},
       "command": " ".join(sys.argv), "strong": [], "weak": [], "imbalance": None}
only = a.only or ["strong", "weak", "imbalance"]
if "strong" in only:
    L, dx, end = (1.6, 0.005, 0.01) if a.quick else (6.25, 0.005, 0.05 if a.repeat == 1 else 0.02)
    for k in range(a.repeat):
        triple = [run("strong_np%d_t%d_%d" % (np_, th, k), np_, th, case(L, dx, end))
                  for np_, th in [(1, 1), (2, 1), (1, 2)]]
        t1 = triple[0]["loop_seconds"]
        for r in triple:
            r["speedup"] = t1 / r["loop_seconds"]
            r["efficiency"] = r["speedup"] / (r["ranks"] * r["threads"])
        res["strong"] += triple
    if a.repeat > 1:
        med = lambda v: sorted(v)[len(v) // 2]
        res["strong_median_speedup"] = {
            "2_ranks": med([r["speedup"] for r in res["strong"] if r["ranks"] == 2]),
            "2_threads": med([r["speedup"] for r in res["strong"] if r["threads"] == 2]),
            "2_ranks_all": [r["speedup"] for r in res["strong"] if r["ranks"] == 2],
            "2_threads_all": [r["speedup"] for r in res["strong"] if r["threads"] == 2]}
if "weak" in only:
    L1, dx, end = (0.8, 0.01, 0.05) if a.quick else (1.6, 0.005, 0.02)
    for np_ in [1, 2, 4]:
        res["weak"].append(run("weak_np%d" % np_, np_, 1,
                               case(L1 * np_, dx, end, channel=2.0 * np_)))
if "imbalance" in only:
    res["imbalance"] = run("imbalance_np2", 2, 1,
                           case(2.0, 0.01, 0.3 if a.quick else 2.0, channel=6.0))
os.makedirs(a.out, exist_ok=True)
path = os.path.join(a.out, "sph_scaling%s.json" % ("_quick" if a.quick else ""))
json.dump(res, open(path, "w"), indent=1)

print("machine: %s, %d CPUs, load %.2f before" % (res["machine"]["cpu"], res["machine"]["cpus"],
                                                   res["machine"]["load_before"]))
print("\n| run | ranks x threads | particles | steps | loop s | particle-steps/s | speed-up | "
      "efficiency | halo B/step/rank | exchange s (max) | imbalance max |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for r in res["strong"] + res["weak"] + ([res["imbalance"]] if res["imbalance"] else []):
    print("| %s | %d x %d | %d | %d | %.2f | %.3g | %s | %s | %.0f | %.3f | %.3f |" % (
        r["name"], r["ranks"], r["threads"], r["particles"], r["steps"], r["loop_seconds"],
        r["particle_steps_per_second"], "%.2f" % r["speedup"] if "speedup" in r else "",
        "%.0f %%" % (100 * r["efficiency"]) if "efficiency" in r else "",
        r["halo_bytes_per_step_per_rank"], r["stage_seconds_max"]["exchange"],
        r["load_imbalance_max"]))
if "strong_median_speedup" in res:
    print("\nmedian speed-up over %d interleaved repeats: 2 ranks %.2f %s, 2 threads %.2f %s" % (
        a.repeat, res["strong_median_speedup"]["2_ranks"],
        ["%.2f" % v for v in res["strong_median_speedup"]["2_ranks_all"]],
        res["strong_median_speedup"]["2_threads"],
        ["%.2f" % v for v in res["strong_median_speedup"]["2_threads_all"]]))
print("\nwrote", path)
