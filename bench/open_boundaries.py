#!/usr/bin/python3
"""Cost of the SPH open boundaries (issue 9): the same still-water channel
with closed ends (walls) and with an inlet and an outlet at rest, per fluid
particle-step, interleaved repeats on one thread (and one run of each on
2 MPI ranks, where the kinds travel with the halo). The open run also pays
for the buffer particles themselves (their pair lists, their wall
neighbours), for the open-boundary pass after every drift and for sampling
the two stations every step; all of that is in the figure.

    bench/open_boundaries.py [--build build] [--length 10] [--repeat 3] [--out bench/results]

Channel: L m long, 0.2 m deep, dx = 1 cm (20 layers), free-slip, c0 = 15 m/s,
0.3 s of flow. Prints a Markdown table; writes JSON to --out.
"""
import argparse, json, os, platform, statistics, subprocess, tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--build", default="build")
ap.add_argument("--out", default="bench/results")
ap.add_argument("--length", type=float, default=10.0)
ap.add_argument("--repeat", type=int, default=3)
ap.add_argument("--end", type=float, default=0.3)
a = ap.parse_args()
exe = os.path.abspath(os.path.join(a.build, "tsunamix"))
work = tempfile.mkdtemp(prefix="bench_open_")
case = os.path.join(work, "channel.prm")
open(case, "w").write("set Mode = sph\n")  # everything else is set below
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMP_WAIT_POLICY="PASSIVE", OMP_NUM_THREADS="1")
half = a.length / 2
common = ["Mode=sph", "End time=%g" % a.end, "Dam break/Reservoir length=%g" % half,
          "Dam break/Channel length=%g" % half, "Dam break/Impoundment depth=0.2",
          "Dam break/Still water depth=0.2", "SPH/Particle spacing=0.01", "SPH/Speed of sound=15",
          "SPH/Wall condition=free-slip", "Output/Field interval=0",
          "Output/Checkpoint interval=0", "Gauges/Velocity profile interval=0",
          "Gauges/Names=G1", "Gauges/Positions=0.0", "Gauges/Output interval=0.05"]
variants = {
    "closed": ["Dam break/Reservoir end=wall", "Dam break/Channel end=wall"],
    "open": ["Dam break/Reservoir end=inflow", "Dam break/Channel end=outflow",
             "Inflow/Depth=0.2", "Inflow/Velocity=0", "Outflow/Reference depth=0.2"],
}


def run(name, variant, ranks=1):
    out = os.path.join(work, name)
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-np",
           str(ranks), exe, "run", case, "-o", out]
    for s in common + variants[variant]:
        cmd += ["-s", s]
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    s = json.load(open(os.path.join(out, "summary.json")))
    return dict(wall=s["wall_seconds"], rate=s["particle_steps_per_second"], steps=s["steps"],
                fluid=s["sizes"]["particles_final"], buffer=s["sizes"].get("buffer_particles", 0),
                walls=s["sizes"]["wall_particles"],
                stages=s["solver"]["stage_seconds"])


results = {"closed": [], "open": []}
for r in range(a.repeat):
    for v in ("closed", "open") if r % 2 == 0 else ("open", "closed"):
        results[v].append(run("%s_%d" % (v, r), v))
mpi = {v: run("%s_np2" % v, v, 2) for v in ("closed", "open")}
med = {v: statistics.median(x["rate"] for x in results[v]) for v in results}
overhead = med["closed"] / med["open"] - 1
print("| variant | fluid | buffer | wall particles | steps | particle-steps/s (median of %d) | 2 ranks |"
      % a.repeat)
print("|---|---|---|---|---|---|---|")
for v in ("closed", "open"):
    x = results[v][0]
    print("| %s | %d | %d | %d | %d | %.3g | %.3g |" % (v, x["fluid"], x["buffer"], x["walls"],
                                                      x["steps"], med[v], mpi[v]["rate"]))
print("\nopen-boundary cost per fluid particle-step: %+.1f %% (1 thread), %+.1f %% (2 ranks)"
      % (100 * overhead, 100 * (mpi["closed"]["rate"] / mpi["open"]["rate"] - 1)))
os.makedirs(a.out, exist_ok=True)
json.dump(dict(machine=platform.processor() or platform.machine(), cpus=os.cpu_count(),
               command="bench/open_boundaries.py --length %g --repeat %d --end %g"
               % (a.length, a.repeat, a.end),
               runs=results, two_ranks=mpi, median_rate=med, overhead=overhead),
          open(os.path.join(a.out, "open_boundaries.json"), "w"), indent=1)
