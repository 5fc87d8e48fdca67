#!/usr/bin/python3
"""Plateau, celerity, overshoot and dip of a wet dam-break run (issue 11 study).

Gauge plateau: for each gauge in PLATEAU_GAUGES, the time mean of its depth over
[t_mid + SETTLE, t_end], t_mid its first crossing of the mid level (h0 + h2)/2; then the mean
over those gauges.  Profile plateau: profile.csv (written when the last gauge P50
first reads h0 + 1 cm), mean of h over [X_LO, x_P - BEHIND].
Celerity: least-squares slope of x against sustained arrival over G10..G40.
Overshoot: max depth within 1 s after arrival; dip: min depth between the peak
and arrival + 1 s; both as the mean over G20..G40, relative to h2.
"""
import json, sys, os, math
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from validation import reference as ref

SETTLE = float(os.environ.get("SETTLE", 0.3))
BEHIND = float(os.environ.get("BEHIND", 1.0))
X_LO = float(os.environ.get("X_LO", 1.0))
CEL_GAUGES = ["G10", "G15", "G20", "G25", "G30", "G35", "G40"]
PLATEAU_GAUGES = ["G20", "G25", "G30", "G35", "G40"]
HEAD_GAUGES = ["G20", "G25", "G30", "G35", "G40"]


def prm_value(path, key):
    sec = []
    for raw in open(path):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        w = line.split(None, 1)
        if w[0] == "subsection":
            sec.append(w[1].strip())
        elif w[0] == "end":
            sec.pop()
        elif w[0] == "set":
            n, v = w[1].split("=", 1)
            if "/".join(sec + [n.strip()]) == key:
                return v.strip()
    return None


def analyse(d):
    s = json.load(open(os.path.join(d, "summary.json")))
    prm = os.path.join(d, "run.prm")
    d0 = float(prm_value(prm, "Dam break/Impoundment depth"))
    h0 = float(prm_value(prm, "Dam break/Still water depth"))
    dx = float(prm_value(prm, "SPH/Particle spacing"))
    # the lattice's own depths
    d0l, h0l = round(d0 / dx) * dx, round(h0 / dx) * dx
    h2, u2, U = ref.stoker_states(d0l, h0l)
    g = np.genfromtxt(os.path.join(d, "gauges.csv"), delimiter=",", names=True)
    t = g["t"]
    pos = dict(zip([n.strip() for n in prm_value(prm, "Gauges/Names").split(",")],
                   [float(v) for v in prm_value(prm, "Gauges/Positions").split(",")]))
    arr = s.get("sustained_arrival_times") or {}
    xs = np.array([pos[n] for n in CEL_GAUGES])
    ta = np.array([arr[n] if arr.get(n) is not None else np.nan for n in CEL_GAUGES])
    ok = np.isfinite(ta)
    cel = np.polyfit(ta[ok], xs[ok], 1)[0] if ok.sum() >= 2 else np.nan
    t_end = t[-1]
    # bore position: first crossing of the mid level (h0 + h2) / 2, interpolated
    mid = 0.5 * (h0l + h2)
    tm = []
    for n in CEL_GAUGES:
        h = g[n]; k = int(np.argmax(h >= mid))
        tm.append(t[k - 1] + (mid - h[k - 1]) / (h[k] - h[k - 1]) * (t[k] - t[k - 1]) if h[k] >= mid and k > 0 else np.nan)
    tm = np.array(tm); okm = np.isfinite(tm)
    celm = np.polyfit(tm[okm], xs[okm], 1)[0]
    late = [CEL_GAUGES.index(n) for n in ("G30", "G35", "G40")]
    cell = np.polyfit(tm[late], xs[late], 1)[0]
    lag = float(np.mean(tm[late] - xs[late] / U))  # + late, - ahead of Stoker
    plat = {}
    for n in PLATEAU_GAUGES:
        m = (t >= tm[CEL_GAUGES.index(n)] + SETTLE) & (t <= t_end)
        plat[n] = float(np.mean(g[n][m])) if m.any() else np.nan
    gp = np.nanmean(list(plat.values()))
    peaks, dips = [], []
    for n in HEAD_GAUGES:
        m = (t >= arr[n]) & (t <= arr[n] + 1.0)
        h = g[n][m]; tt = t[m]
        k = int(np.argmax(h))
        peaks.append(h[k])
        dips.append(np.min(h[k:]))
    prof = np.genfromtxt(os.path.join(d, "profile.csv"), delimiter=",", names=True)
    tp = s.get("profile_time")
    xb = pos["P50"]
    m = (prof["x"] >= X_LO) & (prof["x"] <= xb - BEHIND)
    pp = float(np.mean(prof["h"][m]))
    # the validation report's measure: profile mean between first and last gauge at the time
    # the bore reaches the last gauge -> here over [G10, P50]
    mv = (prof["x"] >= 1.0) & (prof["x"] <= xb)
    pv = float(np.mean(prof["h"][mv]))
    dxp = prof["x"][1] - prof["x"][0]
    L = float(prm_value(prm, "Dam break/Reservoir length")); Lc = float(prm_value(prm, "Dam break/Channel length"))
    vol_err = 100 * (np.sum(prof["h"]) * dxp / (L * d0l + Lc * h0l) - 1)
    still = float(np.mean([g[n][0] for n in CEL_GAUGES]))
    return dict(run=os.path.basename(d.rstrip("/")), wall=s.get("wall_seconds", s.get("solver", {}).get("wall_seconds")),
                h2=h2, U=U, cel=cel, cel_err=100 * (cel / U - 1), celm_err=100 * (celm / U - 1), cell_err=100 * (cell / U - 1), lag=lag, gauge_plat=gp,
                gauge_err=100 * (gp / h2 - 1), prof_plat=pp, prof_err=100 * (pp / h2 - 1),
                report_err=100 * (pv / h2 - 1), tp=tp,
                over=100 * (np.mean(peaks) / h2 - 1), dip=100 * (np.mean(dips) / h2 - 1),
                still=still, vol_err=vol_err, plat_each={k: round(100 * (v / h2 - 1), 1) for k, v in plat.items()})


if __name__ == "__main__":
    print("%-22s %7s %7s %7s %7s %7s %7s %7s %7s %7s %7s %7s %7s %7s" % ("run", "h2", "cel%", "celmid%", "cel34%", "lag_s", "gauge%", "prof%", "rep%", "over%", "dip%", "still", "tp", "volerr%"))
    for d in sys.argv[1:]:
        try:
            r = analyse(d)
        except Exception as e:
            print(d, "ERR", e); continue
        print("%-22s %7.4f %+7.2f %+7.2f %+7.2f %+7.3f %+7.2f %+7.2f %+7.2f %+7.1f %+7.1f %7.4f %7.3f %+6.2f  %s" % (
            r["run"], r["h2"], r["cel_err"], r["celm_err"], r["cell_err"], r["lag"], r["gauge_err"], r["prof_err"], r["report_err"],
            r["over"], r["dip"], r["still"], r["tp"] or 0, r["vol_err"], r["plat_each"]))
