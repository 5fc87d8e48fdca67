"""Runs the validation runs: in parallel up to --jobs, niced, reusing finished runs.

A run directory holds, besides tsunamix's own files (docs/user_guide.md, Output directory),
validate.json: the run's spec (case + overrides), the commands that ran, the
exit status and wall time. A run whose validate.json has the same spec and
status "ok" is reused, not rerun (unless --force).

Dry-bed fronts arrive later in SPH than in theory by a resolution-dependent
amount, so a run marked `extend` that ends before its last gauge registered
the front is continued with `tsunamix run --resume DIR/checkpoint -s "End
time=..."` (CSV files continue exactly, docs/user_guide.md), up to 3 times.
"""

import concurrent.futures
import json
import os
import subprocess
import threading
import time

_print_lock = threading.Lock()


def say(text):
    with _print_lock:
        print(text, flush=True)


def run_dir(out_root, run):
    return os.path.join(out_root, run.key)


def _load(path):
    try:
        with open(path, encoding="utf-8") as stream:
            return json.load(stream)
    except (OSError, ValueError):
        return None


def finished(directory):
    """The validate.json record of the run in `directory` if it finished (status ok, with
    its summary.json), else None: what makes a run reusable (run_one) and archivable."""
    record = _load(os.path.join(directory, "validate.json"))
    if record and record.get("status") == "ok" and os.path.isfile(os.path.join(directory, "summary.json")):
        return record
    return None


def _last_gauge_arrival(directory):
    """Sustained arrival (measure.RunData.sustained_arrivals) at the last gauge, or None."""
    from . import measure
    data = measure.RunData(directory)
    arrivals = data.sustained_arrivals()
    if not arrivals:
        return None, data.summary
    last = list(arrivals)[-1]
    return arrivals.get(last), data.summary


def _command(exe, run, directory, nice):
    cmd = ([] if nice is None else ["nice", "-n", str(nice)]) + [exe, "run", run.case, "-o",
                                                                  directory, "--overwrite"]
    for name, value in run.effective_overrides():
        cmd += ["-s", "%s=%s" % (name, value)]
    return cmd


def _execute(cmd, env, log_path, cwd, timeout):
    start = time.time()
    with open(log_path, "a", encoding="utf-8") as log:
        log.write("\n$ %s\n" % " ".join(_quote(c) for c in cmd))
        log.flush()
        try:
            proc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, cwd=cwd,
                                  timeout=timeout)
            rc = proc.returncode
        except subprocess.TimeoutExpired:
            rc = 124
    return rc, time.time() - start


def _quote(text):
    return "'%s'" % text if any(c in text for c in " ()") else text


def run_one(run, exe, out_root, src, threads, nice=10, force=False, timeout=None):
    """Run (or reuse) one run; returns its record (the content of validate.json)."""
    directory = run_dir(out_root, run)
    record_path = os.path.join(directory, "validate.json")
    old = finished(directory)
    if not force and old and old.get("spec") == run.spec():
        old["reused"] = True
        return old
    os.makedirs(out_root, exist_ok=True)
    log_path = os.path.join(out_root, run.key + ".log")
    if os.path.exists(log_path):
        os.remove(log_path)
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = str(threads)
    env["DEAL_II_NUM_THREADS"] = str(threads)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    record = {"spec": run.spec(), "commands": [], "threads": threads, "status": "failed"}
    say("[start] %-24s %s" % (run.key, "%s, %s" % (run.mode, ", ".join(
        "%s=%s" % (k.split("/")[-1], v) for k, v in run.effective_overrides()
        if k.split("/")[-1] in ("Particle spacing", "Cell size", "Still water depth",
                                "Reservoir length", "End time")))))
    cmd = _command(exe, run, directory, nice)
    rc, wall = _execute(cmd, env, log_path, src, timeout)
    record["commands"].append(" ".join(_quote(c) for c in cmd[3 if nice is not None else 0:]))
    total = wall
    end = run.end_time
    for _ in range(3):
        if rc != 0 or not run.extend:
            break
        arrival, _summary = _last_gauge_arrival(directory)
        if arrival is not None:
            break
        end = round(end * 1.25, 2)
        cmd = ([] if nice is None else ["nice", "-n", str(nice)]) + [
            exe, "run", "--resume", os.path.join(directory, "checkpoint"), "-s", "End time=%g" % end]
        say("[extend] %-23s last gauge not reached: resuming to End time = %g s" % (run.key, end))
        rc, wall = _execute(cmd, env, log_path, src, timeout)
        record["commands"].append(" ".join(_quote(c) for c in cmd[3 if nice is not None else 0:]))
        total += wall
    record["rc"] = rc
    record["wall_seconds"] = total
    record["end_time"] = end
    if rc == 0:
        record["status"] = "ok"
    else:
        tail = ""
        try:
            with open(log_path, encoding="utf-8", errors="replace") as stream:
                tail = stream.read()[-2000:]
        except OSError:
            pass
        if run.mode == "swe" and "no shallow-water solver" in tail:
            record["status"] = "unavailable"
        record["message"] = [line for line in tail.splitlines() if line.strip()][-3:]
    os.makedirs(directory, exist_ok=True)
    with open(record_path, "w", encoding="utf-8") as stream:
        json.dump(record, stream, indent=1)
    say("[%s] %-24s %.0f s%s" % ("done" if rc == 0 else record["status"], run.key, total,
                                 "" if rc == 0 else " (exit %d, log %s)" % (rc, log_path)))
    return record


def run_all(runs, exe, out_root, src, jobs, nice=10, force=False, timeout=None, threads=1):
    """Run every run, at most `jobs` at a time, each with `threads` OpenMP threads.

    One thread per run is the default: the suite is many independent runs, and
    on a machine shared with other work a 2-thread SPH run was measured 4-10x
    slower than a 1-thread one (OpenMP barriers wait for a descheduled thread).
    """
    # The cheap SWE runs first (their results come at once), then the SPH runs dearest first.
    ordered = sorted(runs, key=lambda r: (r.mode != "swe", -r.cost_estimate()))
    records = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {pool.submit(run_one, run, exe, out_root, src, threads, nice, force, timeout): run
                   for run in ordered}
        for future in concurrent.futures.as_completed(futures):
            run = futures[future]
            try:
                records[run.key] = future.result()
            except Exception as error:  # a broken run must not stop the suite
                records[run.key] = {"status": "failed", "message": [str(error)]}
                say("[failed] %s: %s" % (run.key, error))
    return records
