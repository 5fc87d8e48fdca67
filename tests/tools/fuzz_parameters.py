#!/usr/bin/python3
"""Bad input, tried systematically (cli.bad_input_fuzz): every parameter that
`tsunamix params MODE` lists, in each mode, overridden with a malformed,
negative, zero, huge, NaN and empty value, on a small case. Every run must
exit 0 (accepted and ran), 2 (refused, with a message naming the parameter)
or 130 (accepted; stopped after a few steps by --stop-after), never crash,
hang, exit 1 or fail numerically (3): input that the machine or the numerics
cannot take is bad input.

Coupled mode (test 1 coupled, shortened) takes the parameters it reads
itself: every one outside the SPH, SWE, Output and Periodic channel
sections (the geometry the coupling splits at the interface, the inflow, the
outflow, the gauges, the structures, the coupling's own), and those of the
solvers' sections that the coupling reads to place the interface and the
overlap (COUPLED_SOLVER_PARAMETERS). The solvers' other parameters are the
same code as in their own modes, fuzzed there.

    fuzz_parameters.py TSUNAMIX SOURCE_DIR [--jobs 2] [--only MODE]
"""
import argparse, concurrent.futures as cf, os, re, subprocess, sys, tempfile

ap = argparse.ArgumentParser()
ap.add_argument("exe")
ap.add_argument("src")
ap.add_argument("--jobs", type=int, default=2)
ap.add_argument("--only")
a = ap.parse_args()
VALUES = ["abc", "-1", "0", "1e308", "nan", ""]
work = tempfile.mkdtemp(prefix="fuzz_")
CASES = {
    "sph": ("tests/cli/tiny_sph.prm", ["Mode=sph"]),
    "swe": ("cases/swe/stoker_1d.prm", ["Mode=swe", "SWE/Cell size=0.1", "End time=0.5"]),
    "coupled": ("cases/multiscale/test1_dry_d040.prm",
                ["Mode=coupled", "Dam break/Reservoir length=3", "Dam break/Channel length=1"]),
}
# coupling/*.cc and the driver's coupled set-up read these of the solvers' sections
COUPLED_SOLVER_PARAMETERS = {
    "SPH/Particle spacing", "SPH/Buffer layers", "SPH/Smoothing length ratio",
    "SPH/Reference density", "SPH/Gravity", "SPH/Neighbour skin ratio",
    "SWE/Cell size", "SWE/Dry depth", "SWE/Mesh file", "Periodic channel/Enabled",
}
SOLVER_SECTIONS = ("SPH", "SWE", "Output", "Periodic channel")


def fuzzed(mode, name):
    if mode != "coupled":
        return True
    return name in COUPLED_SOLVER_PARAMETERS or name.split("/")[0] not in SOLVER_SECTIONS


def parameters(mode):
    text = subprocess.run([a.exe, "params", mode], capture_output=True, text=True,
                          check=True).stdout
    path, out = [], []
    for line in text.splitlines():
        line = line.split("#")[0].strip()
        if line.startswith("subsection "):
            path.append(line[len("subsection "):].strip())
        elif line == "end":
            path.pop()
        elif line.startswith("set "):
            name = line[4:].split("=")[0].strip()
            out.append("/".join(path + [name]))
    return out


def run(job):
    mode, name, value, k = job
    case, base = CASES[mode]
    d = os.path.join(work, "%s_%d" % (mode, k))
    cmd = [a.exe, "run", os.path.join(a.src, case), "-o", d, "--stop-after", "3"]
    for s in base + ["Output/Checkpoint interval=0", "Output/Field interval=0"]:
        cmd += ["-s", s]
    cmd += ["-s", "%s=%s" % (name, value)]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=env)
        rc, msg = p.returncode, (p.stdout + p.stderr).strip().splitlines()
    except subprocess.TimeoutExpired:
        rc, msg = "timeout", []
    subprocess.run(["rm", "-rf", d])
    last = msg[-1] if msg else ""
    return mode, name, value, rc, last


jobs = []
for mode in CASES:
    if a.only and mode != a.only:
        continue
    for name in filter(lambda n: fuzzed(mode, n), parameters(mode)):
        for v in VALUES:
            jobs.append((mode, name, v, len(jobs)))
bad = []
counts = {}
with cf.ThreadPoolExecutor(a.jobs) as pool:
    for mode, name, value, rc, last in pool.map(run, jobs):
        counts[rc] = counts.get(rc, 0) + 1
        if rc not in (0, 2, 130):
            bad.append("%s %s = '%s': exit %s: %s" % (mode, name, value, rc, last[:200]))
        elif rc == 2 and "input error" not in last and "error" not in last.lower():
            bad.append("%s %s = '%s': exit 2 without a message: %s" % (mode, name, value, last[:200]))
print("%d runs: %s" % (len(jobs), ", ".join("exit %s: %d" % kv for kv in sorted(counts.items(), key=str))))
for b in bad:
    print("FAIL", b)
os.rmdir(work)  # each run removed its own directory
sys.exit(1 if bad else 0)
