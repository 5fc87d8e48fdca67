#!/usr/bin/env python3
"""Checks of coupled-mode runs (tests/cli/coupled_mode.sh). Each prints one
line per metric and exits non-zero when a metric misses its bound."""
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "scripts"))
from validation.reference import stoker_profile  # noqa: E402


def table(path):
    rows = list(csv.DictReader(open(path)))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def mean(v, t, t0, t1):
    s = [x for x, tt in zip(v, t) if t0 <= tt <= t1]
    return sum(s) / len(s)


def crossing(v, t, level, after):
    for i in range(1, len(v)):
        if t[i] > after and v[i - 1] < level <= v[i]:
            return t[i - 1] + (level - v[i - 1]) / (v[i] - v[i - 1]) * (t[i] - t[i - 1])
    return None


def sustained_arrival(v, t, level, hold=0.1):
    """First time after which the depth stays above level for hold seconds:
    robust to single particles ahead of the front."""
    for i in range(len(v)):
        if v[i] > level:
            j = i
            while j < len(v) and v[j] > level and t[j] - t[i] < hold:
                j += 1
            if j < len(v) and t[j] - t[i] >= hold:
                return t[i]
    return None


def report(ok, text):
    print(("ok   " if ok else "FAIL ") + text)
    return 0 if ok else 1


def ledger(d, tol):
    s = json.load(open(d + "/summary.json"))
    c = s["coupling"]
    f = report(abs(c["sph"]["residual"]) <= 1e-15 * c["sph"]["final"] + 1e-300,
               "%s: SPH ledger closes (residual %g)" % (d, c["sph"]["residual"]))
    f += report(abs(c["swe"]["residual"]) <= 1e-12 * c["swe"]["initial"],
                "%s: SWE ledger closes (residual %.2e)" % (d, c["swe"]["residual"]))
    r = c["counted_once"]["relative_imbalance"]
    f += report(abs(r) < tol, "%s: counted-once imbalance %.2e (< %g)" % (d, r, tol))
    return f


def lake(d, dx, d0, imbalance):
    g = table(d + "/gauges.csv")
    t = g["t"]
    worst = max(abs(x - d0) for k in g if k != "t" for x, tt in zip(g[k], t) if tt > 0.2)
    return report(worst < 0.5 * dx, "%s: lake at rest, largest surface drift %.4f m = %.2f dx"
                  % (d, worst, worst / dx)) + ledger(d, imbalance)


def steady(d, up, down, q_in):
    g, q = table(d + "/gauges.csv"), table(d + "/discharge.csv")
    t = g["t"]
    T = t[-1]
    f = 0
    hu, hd = mean(g[up], t, T - 2, T), mean(g[down], t, T - 2, T)
    qu, qd = mean(q[up], t, T - 2, T), mean(q[down], t, T - 2, T)
    f += report(abs(hd / hu - 1) < 0.02, "%s: depth SWE %s %.4f, SPH %s %.4f (%.2f%%)"
                % (d, up, hu, down, hd, 100 * (hd / hu - 1)))
    f += report(abs(qd / qu - 1) < 0.02 and abs(qu / q_in - 1) < 0.02,
                "%s: discharge SWE %.4f, SPH %.4f (%.2f%%), inflow %.4f"
                % (d, qu, qd, 100 * (qd / qu - 1), q_in))
    m = table(d + "/mass.csv")
    imb = [fl - m["fluid"][0] - i + o for fl, i, o in zip(m["fluid"], m["inflow"], m["outflow"])]
    tm = m["t"]
    a, b = mean(imb, tm, T / 2 - 1, T / 2), mean(imb, tm, T - 1, T)
    through = mean(m["inflow"], tm, T - 1, T) - mean(m["inflow"], tm, T / 2 - 1, T / 2)
    f += report(abs(b - a) < 0.01 * through, "%s: ledger trend over the second half %.3f kg "
                "against %.1f kg through (< 1%%)" % (d, b - a, through))
    # counted-once imbalance 2.05e-3 measured (c7e057b): 2.4 x
    return f + ledger(d, 5e-3)


def versus(d_cpl, d_sph, d0, threshold):
    a, b = table(d_sph + "/gauges.csv"), table(d_cpl + "/gauges.csv")
    n = min(len(a["t"]), len(b["t"]))
    f = 0
    for k in a:
        if k == "t":
            continue
        rms = math.sqrt(sum((a[k][i] - b[k][i]) ** 2 for i in range(n)) / n) / d0
        ta = sustained_arrival(a[k], a["t"], threshold)
        tb = sustained_arrival(b[k], b["t"], threshold)
        f += report(rms < 0.05, "%s %s: gauge RMS coupled - SPH-only %.3f d0 (< 0.05)" % (d_cpl, k, rms))
        if ta is None:
            # a gauge the reference never reaches compares no arrival: the
            # case or the threshold is wrong, not the coupling right
            f += report(False, "%s %s: the SPH-only run never stays above %g m: no arrival to "
                        "compare (coupled %s)" % (d_cpl, k, threshold, "%.3f s" % tb if tb else None))
            continue
        f += report(tb is not None and abs(tb / ta - 1) < 0.02,
                    "%s %s: sustained arrival SPH-only %.3f s, coupled %s s (%s)"
                    % (d_cpl, k, ta, "%.3f" % tb if tb else None,
                       "%.2f%%" % (100 * (tb / ta - 1)) if tb else "-"))
    return f


def ritter_depth(x, t, d0):
    """Ritter's dry-bed dam-break depth (docs/analytic.md)."""
    return float(stoker_profile(x, t, d0, 0.0)[0])


def inlet(d, swe, sph, x_swe, x_sph, d0, t0, t1, bound):
    """Depth continuity across the SPH inlet x_i in a dry dam break: the SPH's
    depth just downstream of x_i minus the SWE's just upstream, less Ritter's
    difference between the two stations, as a mean over [t0, t1]. A locked
    inlet (its whole-spacing buffer depth held by its own station,
    docs/validation/interface_artefact.md) stands up to 6 % of d0 above."""
    g = table(d + "/gauges.csv")
    t = g["t"]
    jump = [a - b - (ritter_depth(x_sph, tt, d0) - ritter_depth(x_swe, tt, d0))
            for a, b, tt in zip(g[sph], g[swe], t)]
    j = mean(jump, t, t0, t1)
    return report(abs(j) < bound, "%s: depth jump across the inlet SPH %s - SWE %s, less Ritter's, "
                  "mean over %g-%g s: %+.4f m (|.| < %g)" % (d, sph, swe, t0, t1, j, bound))


if __name__ == "__main__":
    what = sys.argv[1]
    if what == "lake":
        sys.exit(lake(sys.argv[2], *map(float, sys.argv[3:6])))
    if what == "steady":
        sys.exit(steady(sys.argv[2], sys.argv[3], sys.argv[4], float(sys.argv[5])))
    if what == "versus":
        sys.exit(versus(sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])))
    if what == "inlet":
        sys.exit(inlet(sys.argv[2], sys.argv[3], sys.argv[4], *map(float, sys.argv[5:11])))
    sys.exit("unknown check " + what)
