#!/usr/bin/env python3
"""SPHERIC Test 2 (Kleefsman et al. 2005): a run against the MARIN record.

Reads pressures.csv (P1..P8) and gauges.csv (H1..H4) of a run of
cases/structures/spheric_test2.prm and the measured record of
SHARED/data/spheric_test2_kleefsman2005/ (pressures from exp_data_raw.dat,
columns Time, P1..P8; heights from water_level_H1-H4.dat, in H1..H4 order:
the raw file's height columns are H3, H2, H1, H4, see that folder's README),
and writes into the run directory (or --out):

  spheric_test2.png   P1-P8 and H1-H4, run against experiment, 0-6 s
  spheric_test2.json  the numbers below
  spheric_test2.md    the same as tables

Pressures: the largest value of each sensor (raw, and after a centred moving
average over --filter seconds, applied to both series alike) and its time,
and the first impact, the first time the filtered pressure exceeds
--impact-threshold Pa. Heights: the RMS difference of run and experiment
(the experiment interpolated to the run's samples) over the time both
cover, the largest height and its time, and the arrival time, the first
crossing of --arrival-threshold m (H1-H3, dry at t = 0; the seed paper's
definition), for H4 in the reservoir the first time its level falls by that
much. All over 0 <= t <= min(--t-end, end of the run).

    /usr/bin/python3 scripts/validation/spheric_test2.py out/spheric_test2 [--shared ../shared]
"""

import argparse
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DATA = os.path.join("data", "spheric_test2_kleefsman2005")
PROBES = ["P%d" % i for i in range(1, 9)]
GAUGES = ["H%d" % i for i in range(1, 5)]


def read_csv(path, names):
    """Columns t and `names` of a tsunamix CSV (header line of names)."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    missing = [n for n in ["t"] + names if n not in header]
    if missing:
        raise SystemExit("%s: no column(s) %s (header: %s)" % (path, ", ".join(missing), ",".join(header)))
    a = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return a[:, header.index("t")], {n: a[:, header.index(n)] for n in names}


def read_experiment(shared):
    base = os.path.join(shared, DATA)
    raw_path = os.path.join(base, "exp_data_raw.dat")
    lev_path = os.path.join(base, "water_level_H1-H4.dat")
    for p in (raw_path, lev_path):
        if not os.path.isfile(p):
            raise SystemExit("missing %s (give the shared folder with --shared)" % p)
    raw = np.loadtxt(raw_path, skiprows=1)
    lev = np.loadtxt(lev_path, comments="#")
    if raw.shape[1] != 13 or lev.shape[1] != 5:
        raise SystemExit("unexpected columns: %s has %d (want 13), %s %d (want 5)"
                         % (raw_path, raw.shape[1], lev_path, lev.shape[1]))
    # the README's caution: raw columns 10, 11, 12, 13 are H3, H2, H1, H4
    n = min(len(raw), len(lev))
    for raw_col, k in ((9, 3), (10, 2), (11, 1), (12, 4)):
        if not np.allclose(raw[:n, raw_col], lev[:n, k], atol=1e-9):
            raise SystemExit("%s column %d is not %s of %s: the column order differs from the README's"
                             % (raw_path, raw_col + 1, GAUGES[k - 1], lev_path))
    p = {name: raw[:, 1 + i] for i, name in enumerate(PROBES)}
    h = {name: lev[:, 1 + i] for i, name in enumerate(GAUGES)}
    return raw[:, 0], p, lev[:, 0], h


def moving_average(t, y, window):
    """Centred moving average over |t_j - t_i| <= window/2 (fewer samples at the ends)."""
    if window <= 0 or len(t) < 2:
        return y.copy()
    c = np.concatenate([[0.0], np.cumsum(y)])
    lo = np.searchsorted(t, t - 0.5 * window - 1e-12, side="left")
    hi = np.searchsorted(t, t + 0.5 * window + 1e-12, side="right")
    return (c[hi] - c[lo]) / (hi - lo)


def peak(t, y):
    if len(y) == 0:
        return None, None
    i = int(np.argmax(y))
    return float(y[i]), float(t[i])


def first_crossing(t, y, level, rising=True):
    """First time y crosses `level` (linear interpolation); None if never."""
    above = y > level if rising else y < level
    idx = np.flatnonzero(above)
    if len(idx) == 0:
        return None
    i = int(idx[0])
    if i == 0:
        return float(t[0])
    y0, y1 = y[i - 1], y[i]
    f = (level - y0) / (y1 - y0) if y1 != y0 else 0.0
    return float(t[i - 1] + f * (t[i] - t[i - 1]))


def rnd(x, d=4):
    return None if x is None or (isinstance(x, float) and not math.isfinite(x)) else round(x, d)


def compare(run, shared, t_end, window, impact_threshold, arrival_threshold):
    tp, P = read_csv(os.path.join(run, "pressures.csv"), PROBES)
    tg, H = read_csv(os.path.join(run, "gauges.csv"), GAUGES)
    te_p, EP, te_h, EH = read_experiment(shared)
    t1 = min(t_end, float(tp[-1]), float(tg[-1]))
    res = {"run": os.path.abspath(run), "t_range": [0.0, rnd(t1)], "filter_window": window,
           "impact_threshold_Pa": impact_threshold, "arrival_threshold_m": arrival_threshold,
           "experiment": os.path.join(shared, DATA), "pressures": {}, "heights": {}}
    ms = tp <= t1 + 1e-9
    me = te_p <= t1 + 1e-9
    for n in PROBES:
        ys, ye = P[n][ms], EP[n][me]
        fs, fe = moving_average(tp[ms], ys, window), moving_average(te_p[me], ye, window)
        r = {}
        for tag, (tt, yy) in {"run": (tp[ms], ys), "exp": (te_p[me], ye)}.items():
            r["peak_" + tag], r["t_peak_" + tag] = peak(tt, yy)
        for tag, (tt, yy) in {"run": (tp[ms], fs), "exp": (te_p[me], fe)}.items():
            r["peak_filtered_" + tag], r["t_peak_filtered_" + tag] = peak(tt, yy)
            r["t_impact_" + tag] = first_crossing(tt, yy, impact_threshold)
        if r["peak_exp"]:
            r["peak_ratio"] = r["peak_run"] / r["peak_exp"]
            r["peak_filtered_ratio"] = r["peak_filtered_run"] / r["peak_filtered_exp"]
        res["pressures"][n] = {k: rnd(v) for k, v in r.items()}
    mg = tg <= t1 + 1e-9
    for n in GAUGES:
        ts, ys = tg[mg], H[n][mg]
        ye_on_run = np.interp(ts, te_h, EH[n])
        me_h = te_h <= t1 + 1e-9
        r = {"rms_difference": float(np.sqrt(np.mean((ys - ye_on_run) ** 2))),
             "mean_difference": float(np.mean(ys - ye_on_run))}
        r["max_run"], r["t_max_run"] = peak(ts, ys)
        r["max_exp"], r["t_max_exp"] = peak(te_h[me_h], EH[n][me_h])
        if n == "H4":  # in the reservoir: the time its level has fallen by the threshold
            r["arrival_definition"] = "first fall below the initial level - %g m" % arrival_threshold
            r["t_arrival_run"] = first_crossing(ts, ys, ys[0] - arrival_threshold, rising=False)
            r["t_arrival_exp"] = first_crossing(te_h[me_h], EH[n][me_h], EH[n][0] - arrival_threshold,
                                                rising=False)
        else:
            r["arrival_definition"] = "first rise above %g m" % arrival_threshold
            r["t_arrival_run"] = first_crossing(ts, ys, arrival_threshold)
            r["t_arrival_exp"] = first_crossing(te_h[me_h], EH[n][me_h], arrival_threshold)
        if r["t_arrival_run"] is not None and r["t_arrival_exp"] is not None:
            r["arrival_difference"] = r["t_arrival_run"] - r["t_arrival_exp"]
        res["heights"][n] = {k: (rnd(v) if not isinstance(v, str) else v) for k, v in r.items()}
    return res, (tp, P, tg, H, te_p, EP, te_h, EH)


def figure(path, res, series, t_end, window):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    tp, P, tg, H, te_p, EP, te_h, EH = series
    fig, axes = plt.subplots(3, 4, figsize=(16, 10), sharex=True)
    for i, n in enumerate(PROBES):
        ax = axes[i // 4][i % 4]
        ax.plot(te_p, EP[n] / 1e3, color="0.55", lw=0.7, label="experiment (MARIN)")
        ax.plot(tp, P[n] / 1e3, color="C3", lw=0.8, label="tsunamix")
        if window > 0:
            ax.plot(tp, moving_average(tp, P[n], window) / 1e3, color="C0", lw=0.8,
                    label="tsunamix, %g s mean" % window)
        ax.set_title("%s  peak: run %.1f kPa, exp %.1f kPa" % (
            n, (res["pressures"][n]["peak_run"] or 0) / 1e3, (res["pressures"][n]["peak_exp"] or 0) / 1e3),
            fontsize=9)
        ax.set_ylabel("p (kPa)")
        ax.grid(alpha=0.3)
    for i, n in enumerate(GAUGES):
        ax = axes[2][i]
        ax.plot(te_h, EH[n], color="0.55", lw=0.8, label="experiment (MARIN)")
        ax.plot(tg, H[n], color="C3", lw=0.9, label="tsunamix")
        ax.set_title("%s  RMS difference %.3f m" % (n, res["heights"][n]["rms_difference"]), fontsize=9)
        ax.set_ylabel("h (m)")
        ax.set_xlabel("t (s)")
        ax.grid(alpha=0.3)
    for row in axes:
        for ax in row:
            ax.set_xlim(0, t_end)
    axes[0][0].legend(fontsize=8, loc="upper right")
    axes[2][0].legend(fontsize=8, loc="upper left")
    fig.suptitle("SPHERIC Test 2 (Kleefsman et al. 2005): %s; run to %.2f s" % (
        os.path.basename(os.path.normpath(res["run"])), res["t_range"][1]))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def markdown(res):
    def f(x, fmt):
        return "—" if x is None else fmt % x
    L = ["# SPHERIC Test 2: %s against the MARIN record" % res["run"], "",
         "Compared over 0 ≤ t ≤ %.3f s; filter: centred moving average over %g s (both series); "
         "first impact: filtered pressure above %g Pa." % (res["t_range"][1], res["filter_window"],
                                                           res["impact_threshold_Pa"]), "",
         "| sensor | peak run (Pa) | t (s) | peak exp (Pa) | t (s) | run/exp | filtered run (Pa) | "
         "filtered exp (Pa) | run/exp | impact run (s) | impact exp (s) |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
    for n, r in res["pressures"].items():
        L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            n, f(r["peak_run"], "%.0f"), f(r["t_peak_run"], "%.3f"), f(r["peak_exp"], "%.0f"),
            f(r["t_peak_exp"], "%.3f"), f(r.get("peak_ratio"), "%.2f"), f(r["peak_filtered_run"], "%.0f"),
            f(r["peak_filtered_exp"], "%.0f"), f(r.get("peak_filtered_ratio"), "%.2f"),
            f(r["t_impact_run"], "%.3f"), f(r["t_impact_exp"], "%.3f")))
    L += ["", "| gauge | RMS difference (m) | mean difference (m) | max run (m) | t (s) | max exp (m) | t (s) | "
          "arrival run (s) | arrival exp (s) | run − exp (s) | arrival |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for n, r in res["heights"].items():
        L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            n, f(r["rms_difference"], "%.4f"), f(r["mean_difference"], "%+.4f"), f(r["max_run"], "%.3f"),
            f(r["t_max_run"], "%.3f"), f(r["max_exp"], "%.3f"), f(r["t_max_exp"], "%.3f"),
            f(r["t_arrival_run"], "%.3f"), f(r["t_arrival_exp"], "%.3f"), f(r.get("arrival_difference"), "%+.3f"),
            r["arrival_definition"]))
    return "\n".join(L) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("run", help="run directory of cases/structures/spheric_test2.prm")
    ap.add_argument("--shared", default=os.path.join(os.path.dirname(ROOT), "shared"),
                    help="the shared/ folder with data/ (default ../shared of the checkout)")
    ap.add_argument("--out", help="where to write the figure, JSON and markdown (default: the run directory)")
    ap.add_argument("--t-end", type=float, default=6.0, help="compare up to this time, s (default 6)")
    ap.add_argument("--filter", type=float, default=0.01,
                    help="moving-average window for the filtered pressure peaks, s (default 0.01)")
    ap.add_argument("--impact-threshold", type=float, default=500.0, help="Pa (default 500)")
    ap.add_argument("--arrival-threshold", type=float, default=0.01, help="m (default 0.01)")
    a = ap.parse_args(argv)
    out = a.out or a.run
    os.makedirs(out, exist_ok=True)
    res, series = compare(a.run, a.shared, a.t_end, a.filter, a.impact_threshold, a.arrival_threshold)
    figure(os.path.join(out, "spheric_test2.png"), res, series, a.t_end, a.filter)
    with open(os.path.join(out, "spheric_test2.json"), "w") as f:
        json.dump(res, f, indent=1)
    md = markdown(res)
    with open(os.path.join(out, "spheric_test2.md"), "w") as f:
        f.write(md)
    sys.stdout.write(md)
    print("wrote %s/spheric_test2.{png,json,md}" % out)


if __name__ == "__main__":
    main()
