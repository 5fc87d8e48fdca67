"""Figures of the validation report, numbered after the seed paper's figures they reproduce.

Every function takes the dict {run key: measure.RunData} and the output
folder, writes one PNG and returns its file name (None when there is nothing
to draw). Colours: SPH blue (the paper's blue symbols), SWE orange, theory
black, friction red, experiment grey/black symbols.
"""

import math
import os

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import gci  # noqa: E402
from . import measure  # noqa: E402
from . import plan  # noqa: E402
from . import reference as ref  # noqa: E402

STYLE = {"sph": dict(color="tab:blue", label="tsunamix SPH"),
         "swe": dict(color="tab:orange", label="tsunamix SWE")}
FRICTION = 0.02
DPI = 110


def _ok(runs, key):
    data = runs.get(key)
    return data if data is not None and data.ok else None


def _save(fig, out_dir, name):
    if not fig.legends:
        fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name), dpi=DPI)
    plt.close(fig)
    return name


def _dry_tests():
    return [t for t in plan.TESTS if plan.TESTS[t]["h0"] == 0.0]


def _wet_tests():
    return [t for t in plan.TESTS if plan.TESTS[t]["h0"] > 0.0]


def profiles(runs, out_dir, wet):
    """Figs. 4 (dry) and 8 (wet): longitudinal profile when the front reaches US7."""
    tests = _wet_tests() if wet else _dry_tests()
    fig, axes = plt.subplots(len(tests), 1, figsize=(9.0, 3.0 * len(tests)), squeeze=False)
    drew = False
    for ax, test in zip(axes[:, 0], tests):
        d0, h0 = plan.TESTS[test]["d0"], plan.TESTS[test]["h0"]
        for mode in ("sph", "swe"):
            data = _ok(runs, "%s-t%d" % (mode, test))
            if data is None or data.profile() is None or data.profile_time is None:
                continue
            drew = True
            x, h = data.profile()
            t = data.profile_time
            style = STYLE[mode]
            ax.plot(x, h, "-", color=style["color"], lw=1.4,
                    label="%s, t = %.2f s (dx = %.3g m)" % (style["label"], t, data.run.meta["dx"]))
            xe = np.linspace(max(-c0t(d0, t), x.min()), 14.0, 1500)
            ax.plot(xe, ref.stoker_profile(xe, t, d0, h0)[0], "--", color=style["color"], lw=0.9,
                    alpha=0.9, label="%s at %.2f s" % ("Stoker (1957)" if wet else "Ritter (1892)", t))
            if wet and mode == "sph":
                ax.plot(xe, ref.stoker_profile(xe, t, d0, 0.0)[0], ":", color="0.4", lw=0.9,
                        label="Ritter (1892), dry bed, at %.2f s" % t)
            if not wet and mode == "sph":
                ax.plot(xe, ref.chanson_profile(xe, t, d0, FRICTION), ":", color="tab:red", lw=1.1,
                        label="friction front (Chanson), f = %g, at %.2f s" % (FRICTION, t))
            lo, _hi = measure.reference_range(data, t)
            if mode == "sph" and lo > x.min() + 1e-6:
                ax.axvspan(x.min(), lo, color="0.92", zorder=0)
                ax.text(x.min() + 0.1, 0.93 * d0, "reflection from\nshort reservoir", fontsize=7,
                        va="top", color="0.4")
        if wet:
            h2 = ref.stoker_states(d0, h0)[0]
            ax.axhline(h2, color="k", lw=0.6, ls="-.", label="Stoker plateau h2 = %.3f m" % h2)
        for _name, xg in plan.GAUGES:
            ax.axvline(xg, color="0.85", lw=0.6, zorder=0)
        ax.set_xlim(-10.5, 14.2)
        ax.set_ylim(0.0, 1.05 * d0)
        ax.set_ylabel("h (m)")
        ax.set_title("Test %d: %s bed, d0 = %.2f m%s" % (test, "wet" if wet else "dry", d0,
                                                         ", h0 = %.2f m" % h0 if wet else ""),
                     fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6.5, loc="upper right")
    axes[-1, 0].set_xlabel("x (m) from the dam (gauges US1-US7 marked)")
    if not drew:
        plt.close(fig)
        return None
    return _save(fig, out_dir, "fig8_wet_profiles.png" if wet else "fig4_dry_profiles.png")


def c0t(d0, t):
    return ref.c0_of(d0) * t


def dry_celerity(runs, out_dir):
    """Fig. 5: average front celerity eq. (10) relative to x = 2.0 m, per gauge, dry bed."""
    tests = _dry_tests()
    fig, axes = plt.subplots(1, len(tests), figsize=(4.0 * len(tests), 4.0), squeeze=False)
    drew = False
    x_ref = plan.GAUGES[0][1]
    xs = np.array([x for _n, x in plan.GAUGES[1:]])
    for ax, test in zip(axes[0], tests):
        d0 = plan.TESTS[test]["d0"]
        c0 = ref.c0_of(d0)
        ax.axhline(2 * c0, color="k", lw=1.0, label="2 c0 (Ritter front, h = 0)")
        ax.axhline(2 * c0 - 3 * math.sqrt(ref.G * plan.THRESHOLD), color="k", ls="--", lw=1.0,
                   label="Ritter at the 1 cm threshold")
        t_ref = ref.chanson_arrival(x_ref, d0, FRICTION, plan.THRESHOLD)
        fr = [(x - x_ref) / (ref.chanson_arrival(x, d0, FRICTION, plan.THRESHOLD) - t_ref) for x in xs]
        ax.plot(xs, fr, ":", color="tab:red", lw=1.4, label="friction front, f = %g (Chanson)" % FRICTION)
        # (run, marker, open marker, label, marker of its first crossings): every series has
        # its own pair of markers
        for key, marker, hollow, label_extra, first in (
                ("sph-t%d", "D", False, ", no-slip bed", "+"),
                ("sph-t%d-freeslip", "d", True, ", free-slip bed", "x"),
                ("sph-t%d-loglaw", "^", True, ", log-law wall", "1"),
                ("sph-t%d-seed", "v", True, ", seed scheme", "2"),
                ("swe-t%d", "o", False, "", "3"), ("swe-t%d-f002", "s", True, ", f = 0.02", "4")):
            data = _ok(runs, key % test)
            if data is None:
                continue
            cel = data.sustained_celerities()
            ys = [cel.get(n) for n, _x in plan.GAUGES[1:]]
            ys = [np.nan if y is None else y for y in ys]
            style = STYLE[data.mode]
            ax.plot(xs, ys, marker, ls="none", color=style["color"], mfc="none" if hollow else None,
                    label=style["label"] + label_extra)
            raw = data.celerities()
            yr = [raw.get(n) for n, _x in plan.GAUGES[1:]]
            yr = np.array([np.nan if y is None else y for y in yr])
            ys_arr = np.array(ys, float)
            diff = np.abs(yr - ys_arr)
            if ((np.isfinite(diff).any() and np.nanmax(diff) > 0.02) or
                    (np.isfinite(yr) != np.isfinite(ys_arr)).any()):
                ax.plot(xs, yr, first, ls="none", color=style["color"], ms=7,
                        label=style["label"] + label_extra + ", first crossings")
            drew = True
        ax.set_title("Test %d: d0 = %.2f m" % (test, d0), fontsize=9)
        ax.set_xlabel("gauge x (m); U relative to x = 2.0 m")
        ax.set_ylim(0.0, 2.2 * c0)
        ax.grid(alpha=0.3)
    axes[0, 0].set_ylabel("average front celerity U, eq. (10) (m/s)")
    if not drew:
        plt.close(fig)
        return None
    _figure_legend(fig, axes[0])
    return _save(fig, out_dir, "fig5_dry_celerity.png")


def _figure_legend(fig, axes, ncol=4):
    """One legend below the panels with every label used in any of them."""
    handles, labels = [], []
    for ax in axes:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    fig.tight_layout(rect=(0, 0.06 * (1 + (len(labels) - 1) // ncol), 1, 1))
    fig.legend(handles, labels, loc="lower center", ncol=ncol, fontsize=7.5, frameon=False)


def dry_fronts(runs, out_dir):
    """Front position against time, dry bed: 2 c0 t, friction front, SPH and SWE fronts."""
    tests = _dry_tests()
    fig, axes = plt.subplots(1, len(tests), figsize=(4.0 * len(tests), 3.8), squeeze=False)
    drew = False
    for ax, test in zip(axes[0], tests):
        d0 = plan.TESTS[test]["d0"]
        t_max = 14.0 / (1.2 * ref.c0_of(d0))
        for key in ("sph-t%d", "sph-t%d-freeslip"):
            data = _ok(runs, key % test)
            if data is not None and data.sustained_arrivals().get(plan.GAUGES[-1][0]):
                t_max = max(t_max, data.sustained_arrivals()[plan.GAUGES[-1][0]] + 0.3)
        te = np.linspace(0, t_max, 300)
        ax.plot(te, 2 * ref.c0_of(d0) * te, "k-", lw=1.0, label="Ritter 2 c0 t")
        ax.plot(te, ref.chanson_front(te, d0, FRICTION), ":", color="tab:red", lw=1.4,
                label="friction front, f = %g" % FRICTION)
        for key, extra, ls in (("sph-t%d", "", "-"), ("sph-t%d-freeslip", ", free-slip bed", "--"),
                               ("sph-t%d-loglaw", ", log-law wall", "-."),
                               ("swe-t%d", "", "-"), ("swe-t%d-f002", ", f = 0.02", "--")):
            data = _ok(runs, key % test)
            if data is None or data.front() is None:
                continue
            t, x = data.front()
            style = STYLE[data.mode]
            ax.plot(t, x, ls, color=style["color"], lw=1.2, label=style["label"] + extra)
            arr = data.sustained_arrivals()
            for name, xg in plan.GAUGES:
                if arr.get(name) is not None and not extra:
                    ax.plot(arr[name], xg, "x", color=style["color"], ms=4)
            drew = True
        ax.set_ylim(0, 14.5)
        ax.set_xlim(0, te[-1])
        ax.set_title("Test %d: d0 = %.2f m (x: sustained gauge arrivals)" % (test, d0), fontsize=9)
        ax.set_xlabel("t (s)")
        ax.grid(alpha=0.3)
    axes[0, 0].set_ylabel("front position x (m)")
    if not drew:
        plt.close(fig)
        return None
    _figure_legend(fig, axes[0])
    return _save(fig, out_dir, "fronts_dry.png")


def wet_celerity(runs, out_dir):
    """Fig. 9: bore celerity (eq. 10, US1 -> US7) against h0, with Stoker (eq. 11) and Montes (eq. 12)."""
    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    h0s = np.linspace(0.002, 0.12, 200)
    colours = {0.40: "tab:green", 0.63: "tab:purple", 0.82: "tab:brown"}
    drew = False
    for d0, colour in colours.items():
        ax.plot(h0s, [ref.stoker_states(d0, h)[2] for h in h0s], "-", color=colour, lw=1.0,
                label="Stoker eq. (11), d0 = %.2f m" % d0)
        ax.plot(h0s, [ref.montes_celerity(d0, h) for h in h0s], "--", color=colour, lw=0.9,
                label="Montes/Chanson eq. (12), d0 = %.2f m" % d0)
        test = {0.40: 4, 0.63: 5, 0.82: 6}[d0]
        for mode, marker in (("sph", "s"), ("swe", "o")):
            pts = []
            for h0 in plan.FIG9_H0:
                key = "%s-t%d" % (mode, test) if h0 == 0.05 else "%s-t%d-f9-h%03d" % (mode, test, round(h0 * 1000))
                data = _ok(runs, key)
                if data is None:
                    continue
                u = data.sustained_celerities().get(plan.GAUGES[-1][0])
                if u is not None:
                    pts.append((h0, u))
            if pts:
                drew = True
                ax.plot(*zip(*pts), marker, color=colour, mfc="none" if mode == "swe" else colour,
                        ms=7 if mode == "sph" else 9, mec=STYLE[mode]["color"] if mode == "sph" else colour)
        # h0 -> 0: the dry-bed runs (eq. 10 at the 1 cm threshold; Stoker tends to 2 c0).
        dry_test = {0.40: 1, 0.63: 2, 0.82: 3}[d0]
        for mode, marker in (("sph", "s"), ("swe", "o")):
            data = _ok(runs, "%s-t%d" % (mode, dry_test))
            u = data.sustained_celerities().get(plan.GAUGES[-1][0]) if data is not None else None
            if u is not None:
                ax.plot([0.0], [u], marker, color=colour, mfc="none" if mode == "swe" else colour,
                        ms=7 if mode == "sph" else 9, clip_on=False)
    ax.plot([], [], "s", color="0.3", label="tsunamix SPH (filled squares)")
    ax.plot([], [], "o", color="0.3", mfc="none", label="tsunamix SWE (open circles)")
    ax.set_xlabel("initial still water depth h0 (m); at h0 = 0: the dry-bed tests 1-3")
    ax.set_ylabel("bore celerity U (m/s), eq. (10) US1 -> US7")
    ax.set_xlim(0, 0.12)
    ax.set_ylim(1.0, None)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6.5, ncol=2, loc="upper right")
    if not drew:
        plt.close(fig)
        return None
    return _save(fig, out_dir, "fig9_wet_celerity.png")


def velocity(runs, out_dir, test):
    """Figs. 6 (test 3, t = 9.1 s) and 10 (test 6, t = 9.6 s): u(z) at US7."""
    t = plan.VELOCITY_TIME[test]
    d0, h0 = plan.TESTS[test]["d0"], plan.TESTS[test]["h0"]
    x = plan.GAUGES[-1][1]
    h_ref, u_ref = (float(v) for v in ref.stoker_profile(x, t, d0, h0))
    fig, ax = plt.subplots(figsize=(5.5, 5.0))
    z = np.linspace(0, h_ref, 100)
    ax.plot(ref.power_law_profile(z, h_ref, u_ref), z, "k--", lw=1.0,
            label="1/7 power law, depth mean = theory")
    # the theory's mean on top (dash-dot), the SWE's depth-averaged line under it, wide and
    # pale, so that both stay visible where they coincide
    ax.plot([u_ref, u_ref], [0, h_ref], "k-.", lw=1.3, zorder=5,
            label="%s depth-averaged u = %.2f m/s, h = %.3f m" % ("Stoker" if h0 else "Ritter", u_ref, h_ref))
    drew = False
    sph_styles = {"": ("D", False, ", no-slip wall"), "-loglaw": ("o", True, ", log-law wall"),
                  "-loglaw-ml": ("s", True, ", log-law + mixing-length outer layer"),
                  "-seed": ("v", True, ", seed scheme")}
    for mode, tag in (("sph", ""), ("sph", "-loglaw"), ("sph", "-loglaw-ml"), ("sph", "-seed"),
                      ("swe", "")):
        data = _ok(runs, "%s-t%d%s" % (mode, test, tag))
        if data is None:
            continue
        vm = measure.velocity_metrics(data, t)
        if vm is None:
            continue
        drew = True
        style = STYLE[mode]
        if vm["z"] is not None:
            marker, hollow, extra = sph_styles[tag]
            ax.plot(vm["u"], vm["z"], marker, color=style["color"], ms=4,
                    mfc="none" if hollow else style["color"],
                    label="%s%s u(z) at t = %.2f s (mean %.2f m/s)" % (
                        style["label"], extra, vm["t"], vm["mean"]))
        else:
            ax.plot([vm["mean"]] * 2, [0, vm["depth"]], "-", color=style["color"], lw=5.0,
                    alpha=0.45, zorder=1, solid_capstyle="butt",
                    label="%s depth-averaged u = %.2f m/s, h = %.3f m" % (style["label"], vm["mean"], vm["depth"]))
    ax.set_xlabel("u (m/s)")
    ax.set_ylabel("z (m) above the bed")
    ax.set_xlim(0, 1.6 * u_ref)
    ax.set_ylim(0, 1.6 * h_ref)
    ax.set_title("Test %d at US7 (x = %.2f m), t = %.1f s" % (test, x, t), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6.5, loc="upper left")
    if not drew:
        plt.close(fig)
        return None
    return _save(fig, out_dir, "fig%d_velocity_test%d.png" % (6 if test == 3 else 10, test))


def gauges(runs, out_dir, test):
    """Depth time series at the seven gauges: SPH, SWE, Ritter/Stoker (and the friction front)."""
    d0, h0 = plan.TESTS[test]["d0"], plan.TESTS[test]["h0"]
    fig, axes = plt.subplots(4, 2, figsize=(10.0, 8.5), sharex=True)
    axes = axes.ravel()
    t_end = 0.0
    drew = False
    for mode in ("sph", "swe"):
        data = _ok(runs, "%s-t%d" % (mode, test))
        if data is None:
            continue
        times, series = data.gauges()
        if times is None:
            continue
        if mode == "sph":
            t_end = max(t_end, float(times[-1]))
        else:
            t_end = max(t_end, min(float(times[-1]), 10.0))
        for k, (name, _x) in enumerate(plan.GAUGES):
            if name in series:
                axes[k].plot(times, series[name], "-", color=STYLE[mode]["color"], lw=1.1,
                             label=STYLE[mode]["label"])
                drew = True
    if not drew:
        plt.close(fig)
        return None
    te = np.linspace(0, t_end, 1000)
    for k, (name, x) in enumerate(plan.GAUGES):
        ax = axes[k]
        ax.plot(te, ref.stoker_profile(x, te, d0, h0)[0], "k--", lw=0.9,
                label="Stoker (1957)" if h0 else "Ritter (1892)")
        if h0 == 0.0:
            ax.plot(te, ref.chanson_profile(x, te, d0, FRICTION), ":", color="tab:red", lw=1.0,
                    label="friction front, f = %g" % FRICTION)
        ax.axhline(h0 + plan.THRESHOLD, color="0.7", lw=0.5)
        ax.set_title("%s, x = %.2f m" % (name, x), fontsize=8.5)
        ax.set_ylabel("h (m)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[-1].axis("off")
    axes[-1].text(0.05, 0.5, "Test %d: d0 = %.2f m, h0 = %.2f m\nthin grey line: arrival threshold\n"
                  "h0 + 1 cm (seed paper)" % (test, d0, h0), fontsize=9, transform=axes[-1].transAxes)
    for ax in axes[-3:-1]:
        ax.set_xlabel("t (s)")
        ax.tick_params(labelbottom=True)
    return _save(fig, out_dir, "gauges_test%d.png" % test)


def convergence(runs, out_dir, conv_rows):
    """RMS distance to Ritter (test 1 profile) against resolution, SPH and SWE."""
    fig, ax = plt.subplots(figsize=(6.0, 4.5))
    drew = False
    looks = {"sph": ("D-", STYLE["sph"]["color"], STYLE["sph"]["label"] + ", no-slip bed"),
             "swe": ("o-", STYLE["swe"]["color"], STYLE["swe"]["label"]),
             "sph-loglaw": ("s-", "tab:green", STYLE["sph"]["label"] + ", log-law wall")}
    for mode, (marker, color, label) in looks.items():
        pts = sorted((r["dx"], r["rms"]) for r in conv_rows if r["mode"] == mode and r["rms"] is not None)
        if len(pts) < 1:
            continue
        drew = True
        dx, rms = zip(*pts)
        if len(pts) >= 2:  # the order in the legend, not on the data
            label += " (observed order %.2f, least squares)" % gci.error_order(dx, rms)
        ax.loglog(dx, rms, marker, color=color, label=label)
    free = _ok(runs, "sph-t1-freeslip")
    if free is not None:
        err = measure.profile_error(free)
        if err is not None:
            ax.loglog([free.run.meta["dx"]], [err["rms"]], "d", color=STYLE["sph"]["color"], mfc="none",
                      ms=8, label="tsunamix SPH, free-slip bed")
    if not drew:
        plt.close(fig)
        return None
    ax.set_xlabel("particle spacing / cell size (m)")
    ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xticks([0.01, 0.02, 0.04, 0.08])
    ax.set_ylabel("RMS(h - h_Ritter) (m), test 1")
    ax.set_title("Test 1 (d0 = 0.40 m): profile at the arrival at US7 against Ritter", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="lower right")
    return _save(fig, out_dir, "convergence_test1.png")


def martin_moyce(runs, out_dir, mm):
    """Martin & Moyce (1952), n^2 = 2: front Z(T) and residual column height H(tau)."""
    a = plan.MM_A
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11.0, 4.3))
    ax1.plot(mm["table_front"][:, 0], mm["table_front"][:, 1], "ks", ms=5, mfc="none",
             label="Martin & Moyce 1952, table (a = 2.25 in)")
    ax1.plot(mm["fig3_small"][:, 0], mm["fig3_small"][:, 1], "k^", ms=4, mfc="none",
             label="M&M Fig. 3, a = 1.125 in")
    ax1.plot(mm["fig3_large"][:, 0], mm["fig3_large"][:, 1], "kv", ms=4, mfc="none",
             label="M&M Fig. 3, a = 2.25 in")
    T = np.linspace(0, 9.5, 50)
    ax1.plot(T, 1 + 2 * T, "k:", lw=0.8, label="Ritter 2 c0 t (Z = 1 + 2T)")
    ax2.plot(mm["table_height"][:, 0], mm["table_height"][:, 1], "ks", ms=5, mfc="none",
             label="Martin & Moyce 1952, table")
    drew = False
    for mode in ("sph", "swe"):
        data = _ok(runs, "%s-martin-moyce" % mode)
        if data is None:
            continue
        drew = True
        style = STYLE[mode]
        front = data.front()
        if front is not None:
            t, x = front
            ax1.plot(t * math.sqrt(2 * ref.G / a), (x + a) / a, "-", color=style["color"],
                     label="%s (dx = %.2g a)" % (style["label"], data.run.meta["dx"] / a))
        times, series = data.gauges()
        if times is not None and "WALL" in series:
            ax2.plot(times * math.sqrt(ref.G / a), series["WALL"] / (2 * a), "-", color=style["color"],
                     label=style["label"] + " (at 0.25 a from the wall)")
    if not drew:
        plt.close(fig)
        return None
    ax1.set_xlim(0, 9.5)
    ax1.set_ylim(0, 15)
    ax1.set_xlabel("T = t sqrt(2 g / a)")
    ax1.set_ylabel("Z = z / a (front from the back wall)")
    ax1.grid(alpha=0.3)
    ax1.legend(fontsize=7)
    ax2.set_xlim(0, 8)
    ax2.set_ylim(0, 1.05)
    ax2.set_xlabel("tau = t sqrt(g / a)")
    ax2.set_ylabel("H = residual column height / (2a)")
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=7)
    return _save(fig, out_dir, "martin_moyce.png")


def janosi(runs, out_dir, jan):
    """SPHERIC Test 5 (Janosi et al. 2004): free surface at the eight photographed times."""
    fig, axes = plt.subplots(4, 2, figsize=(11.0, 9.5), sharex=True, sharey=True)
    axes = axes.ravel()
    drew = False
    d0, h0 = 0.15, 0.038
    for k, (t, pts) in enumerate(zip(jan["times"], jan["profiles"])):
        ax = axes[k]
        ax.plot(pts[:, 0], pts[:, 1], "k.", ms=3, label="experiment (digitised)")
        xe = np.linspace(0.30, 1.10, 400)
        ax.plot(xe * 100, ref.stoker_profile(xe - 0.38, t, d0, h0)[0] * 100, "k--", lw=0.8,
                label="Stoker (1957)")
        for mode in ("sph", "swe"):
            data = _ok(runs, "%s-janosi" % mode)
            if data is None:
                continue
            prof = janosi_profile(data, t)
            if prof is None:
                continue
            drew = True
            ax.plot(prof[0] * 100, prof[1] * 100, "-", color=STYLE[mode]["color"], lw=1.2,
                    label=STYLE[mode]["label"])
        ax.set_title("t = %.3f s" % t, fontsize=8.5)
        ax.grid(alpha=0.3)
        ax.set_xlim(30, 110)
        ax.set_ylim(0, 16)
    if not drew:
        plt.close(fig)
        return None
    axes[0].legend(fontsize=7)
    for ax in axes[-2:]:
        ax.set_xlabel("x (cm) from the back wall (gate at 38 cm)")
    for ax in axes[::2]:
        ax.set_ylabel("y (cm)")
    return _save(fig, out_dir, "janosi_test5_profiles.png")


def janosi_profile(data, t):
    """(x from the back wall (m), depth (m)) along the gauge line at the sample nearest to t."""
    times, series = data.gauges()
    if times is None:
        return None
    i = int(np.argmin(np.abs(times - t)))
    if abs(times[i] - t) > 1e-3:
        return None
    pos = data.gauge_positions()
    names = [n for n in series if n in pos]
    x = np.array([pos[n] for n in names]) + data.reservoir
    h = np.array([series[n][i] for n in names])
    order = np.argsort(x)
    return x[order], h[order]


def coupled_headline(runs, headline, out_dir):
    """Test 1 coupled at the seed's 5 mm spacing: the profile at its end time and the depth at
    US1, US4 and US7, against the coarse SPH-only and SWE runs of the suite and Ritter."""
    if headline is None or not headline.ok:
        return None
    d0 = plan.TESTS[1]["d0"]
    fig, axes = plt.subplots(2, 2, figsize=(10.0, 6.4))
    ax = axes[0, 0]
    prof, t = headline.profile(), headline.profile_time
    if prof is not None and t is not None:
        x, h = prof
        ax.plot(x, h, "-", color="tab:green", lw=1.4,
                label="tsunamix coupled, dx = 5 mm, t = %.1f s" % t)
        xe = np.linspace(max(-c0t(d0, t), x.min()), 14.0, 1500)
        ax.plot(xe, ref.stoker_profile(xe, t, d0, 0.0)[0], "k--", lw=0.9, label="Ritter at %.1f s" % t)
        ax.plot(xe, ref.chanson_profile(xe, t, d0, FRICTION), ":", color="tab:red", lw=1.1,
                label="friction front, f = %g" % FRICTION)
        ax.axvline(-1.2, color="tab:green", lw=0.7, ls="-.", label="interface x_i = -1.2 m")
    ax.set_xlim(-20, 14.2)
    ax.set_ylim(0, 1.05 * d0)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("h (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6.5)
    ax.set_title("Profile: SWE left of x_i, SPH right (coupled run: tsunamix %s)"
                 % headline.summary.get("version", "?"), fontsize=9)
    times, series = headline.gauges()
    sph, swe = _ok(runs, "sph-t1"), _ok(runs, "swe-t1")
    for ax, name in zip([axes[0, 1], axes[1, 0], axes[1, 1]], ["US1", "US4", "US7"]):
        xg = dict(plan.GAUGES)[name]
        if times is not None and name in series:
            ax.plot(times, series[name], "-", color="tab:green", lw=1.2, label="coupled, dx = 5 mm")
        for data, style, lab in ((sph, STYLE["sph"], "SPH-only, dx = 2 cm"), (swe, STYLE["swe"], "SWE")):
            if data is None:
                continue
            tt, ss = data.gauges()
            if tt is not None and name in ss:
                ax.plot(tt, ss[name], "-", color=style["color"], lw=0.9, alpha=0.8, label=lab)
        te = np.linspace(0, 10.0, 1000)
        ax.plot(te, ref.stoker_profile(xg, te, d0, 0.0)[0], "k--", lw=0.9, label="Ritter")
        ax.plot(te, ref.chanson_profile(xg, te, d0, FRICTION), ":", color="tab:red", lw=1.0,
                label="friction front, f = %g" % FRICTION)
        ax.axhline(plan.THRESHOLD, color="0.7", lw=0.5)
        ax.set_xlim(0, 10.0)
        ax.set_title("%s, x = %.2f m" % (name, xg), fontsize=9)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("h (m)")
        ax.grid(alpha=0.3)
    axes[0, 1].legend(fontsize=6.5)
    return _save(fig, out_dir, "coupled_test1_dx5mm.png")


def front_shapes(runs, out_dir):
    """Figs. 3 and 7 analogue: the particles near the front at plan.SHAPE_TIMES (rows: the
    shape runs; columns: the times), coloured by speed, with the theory's surface."""
    keys = ["sph-t%d%s" % (test, tag) for tag, test, _extra in plan.SHAPE_RUNS]
    rows = [(k, _ok(runs, k)) for k in keys]
    rows = [(k, d) for k, d in rows if d is not None and d.sph_particles(plan.SHAPE_TIMES[0])]
    if not rows:
        return None
    times = plan.SHAPE_TIMES
    fig, axes = plt.subplots(len(rows), len(times), figsize=(11.0, 2.5 * len(rows)), squeeze=False)
    vmax = 0.0
    clouds = {}
    for key, data in rows:
        for t in times:
            cloud = data.sph_particles(t)
            shape = measure.front_shape(data, t)
            clouds[key, t] = (cloud, shape)
            if cloud is not None:
                vmax = max(vmax, float(np.percentile(cloud[2], 99)))
    scatter = None
    for (key, data), ax_row in zip(rows, axes):
        d0, h0 = data.d0, data.h0
        for t, ax in zip(times, ax_row):
            cloud, shape = clouds[key, t]
            if cloud is None or shape is None:
                ax.set_visible(False)
                continue
            x, z, speed, tk = cloud
            xf = shape["x_front"]
            lo, hi = xf - 3.0, xf + 0.5
            sel = (x > lo) & (x < hi)
            scatter = ax.scatter(x[sel], z[sel], c=speed[sel], s=2.0, cmap="viridis", vmin=0.0,
                                 vmax=vmax, lw=0)
            xe = np.linspace(lo, hi, 600)
            ax.plot(xe, ref.stoker_profile(xe, tk, d0, h0)[0], "--", color="k", lw=0.9,
                    label="Stoker (1957)" if h0 > 0 else "Ritter (1892)")
            if h0 == 0.0:
                ax.plot(xe, ref.chanson_profile(xe, tk, d0, FRICTION), ":", color="tab:red", lw=1.1,
                        label="friction front, f = %g" % FRICTION)
            else:
                ax.axhline(ref.stoker_states(d0, h0)[0], color="0.5", lw=0.6, ls="-.",
                           label="Stoker plateau h2")
            # the body's top, not a drop in the air
            top = max(float(np.percentile(z[sel], 99.5)) if sel.any() else 0.0, 0.05)
            ax.set_xlim(lo, hi)
            ax.set_ylim(-0.005, 1.25 * top + 0.02)
            title = "%s, t = %.1f s" % (key, tk)
            if "face_width" in shape:
                title += ", face %.2f m" % shape["face_width"]
            ax.set_title(title, fontsize=7.5)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
            if t == times[0]:
                ax.set_ylabel("z (m)", fontsize=8)
                ax.legend(fontsize=6, loc="upper right")
    for ax in axes[-1]:
        ax.set_xlabel("x (m)", fontsize=8)
    if scatter is not None:
        fig.subplots_adjust(right=0.9, hspace=0.45, wspace=0.25)
        cax = fig.add_axes([0.92, 0.15, 0.012, 0.7])
        fig.colorbar(scatter, cax=cax).set_label("|u| (m/s)", fontsize=8)
    fig.savefig(os.path.join(out_dir, "fig3_fig7_front_shapes.png"), dpi=DPI)
    plt.close(fig)
    return "fig3_fig7_front_shapes.png"


def reflection_time(x, d0, h0, reservoir, t_max=60.0):
    """First time the back wall's reflection (reference.reflected_wave_position) reaches x."""
    lo, hi = reservoir / ref.c0_of(d0), t_max
    if ref.reflected_wave_position(hi, d0, h0, reservoir, dt=5e-3) < x:
        return None
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if ref.reflected_wave_position(mid, d0, h0, reservoir, dt=5e-3) < x:
            lo = mid
        else:
            hi = mid
    return hi


LONG_GAUGES = ("US1", "US4", "US7")
LONG_STYLE = {"coupled-t1-40s": dict(color="tab:green", lw=1.3, label="coupled (1D SWE + 2D SPH)"),
              "swe-t1-40s": dict(color="tab:orange", lw=1.0, label="SWE alone, f = 0"),
              "swe-t1-f002-40s": dict(color="tab:purple", lw=1.0, ls="-.", label="SWE alone, f = 0.02")}


def long_run(runs, out_dir):
    """Test 1 over the seed's 40 s: depth at three gauges, coupled and SWE, and Ritter until
    the back wall's reflection reaches the gauge."""
    if _ok(runs, "coupled-t1-40s") is None:
        return None
    d0 = plan.TESTS[1]["d0"]
    pos = dict(plan.GAUGES)
    fig, axes = plt.subplots(len(LONG_GAUGES), 1, figsize=(9.0, 2.4 * len(LONG_GAUGES)), sharex=True)
    for ax, name in zip(axes, LONG_GAUGES):
        for key, style in LONG_STYLE.items():
            data = _ok(runs, key)
            if data is None:
                continue
            times, series = data.gauges()
            if times is not None and name in series:
                ax.plot(times, series[name], **style)
        t_r = reflection_time(pos[name], d0, 0.0, 50.0)
        te = np.linspace(0.0, min(t_r or plan.LONG_END, plan.LONG_END), 800)
        ax.plot(te, ref.stoker_profile(pos[name], te, d0, 0.0)[0], "k--", lw=0.8,
                label="Ritter (1892)" + (", until the back wall's reflection"
                                         if t_r and t_r < plan.LONG_END else ""))
        if t_r and t_r < plan.LONG_END:
            ax.axvline(t_r, color="0.5", lw=0.7, ls=":")
            ax.text(t_r + 0.3, 0.9 * ax.get_ylim()[1], "back-wall reflection\narrives", fontsize=6.5,
                    va="top", color="0.35")
        ax.set_title("%s, x = %.2f m" % (name, pos[name]), fontsize=8.5)
        ax.set_ylabel("h (m)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=6.5, loc="upper right")
    axes[-1].set_xlabel("t (s)")
    axes[-1].set_xlim(0.0, plan.LONG_END)
    return _save(fig, out_dir, "long_test1_40s.png")


def moving_average(t, v, window):
    """Centred moving average over `window` s (as the solver's filtered peaks)."""
    t = np.asarray(t, float)
    v = np.asarray(v, float)
    csum = np.concatenate([[0.0], np.cumsum(v)])
    lo = np.searchsorted(t, t - 0.5 * window - 1e-12, side="left")
    hi = np.searchsorted(t, t + 0.5 * window + 1e-12, side="right")
    return (csum[hi] - csum[lo]) / np.maximum(hi - lo, 1)


LOAD_STYLE = {"coupled-block-n10": dict(color="tab:olive", lw=0.9),
              "coupled-block-n20": dict(color="tab:green", lw=1.0),
              "coupled-block-n30": dict(color="darkgreen", lw=1.3),
              "sph-block-n10": dict(color="tab:blue", lw=0.9, ls="--")}


# the block under test 3's surge and test 6's bore: {test: {key: style}}
LOAD_MORE_STYLE = {3: {"coupled-block-t3-n20": dict(color="tab:orange", lw=0.9),
                       "coupled-block-t3-n40": dict(color="tab:red", lw=1.2)},
                   6: {"coupled-block-t6-h2": dict(color="tab:cyan", lw=0.9),
                       "coupled-block-t6-h3": dict(color="tab:blue", lw=1.2)}}


def _load_column(axes, runs, style, window):
    """Fx (axes[0]) and face_low's pressure (axes[1]), filtered, of the runs in `style`,
    with the design-practice forces of the finest coupled run; False when none ran."""
    rows = [(k, _ok(runs, k)) for k in style]
    rows = [(k, d) for k, d in rows if d is not None]
    if not rows:
        return False
    finest = None
    for key, data in rows:
        forces = measure.read_table(os.path.join(data.dir, "forces.csv"))
        label = "%s (dx = %.3g m)" % (key, data.run.meta["dx"])
        if forces is not None:
            t, fx = forces[1][:, 0], forces[1][:, 1]
            axes[0].plot(t, moving_average(t, fx, window), label=label, **style[key])
        press = measure.read_table(os.path.join(data.dir, "pressures.csv"))
        if press is not None and "face_low" in press[0]:
            t, p = press[1][:, 0], press[1][:, press[0].index("face_low")]
            axes[1].plot(t, moving_average(t, p, window) / 1000.0, label=label, **style[key])
        if key.startswith("coupled") and (finest is None or data.run.meta["dx"] < finest.run.meta["dx"]):
            finest = data
    if finest is not None:
        dc = ((finest.summary.get("structures") or {}).get("block") or {}).get("design_checks") or {}
        top = 1.3 * max([abs(line.get_ydata()).max() for line in axes[0].get_lines()] +
                        [dc.get("hydrostatic_Fx") or 0.0, dc.get("hydrodynamic_Fx") or 0.0])
        for name, ls, text in (("hydrostatic_Fx", ":", "hydrostatic ½ρg h²"),
                               ("hydrodynamic_Fx", "--", "hydrodynamic ½ρ C_d (h u²)max"),
                               ("surge_Fx", "-.", "surge 4.5 ρ g h²")):
            if dc.get(name):
                if dc[name] > top:  # off the scale: named, not drawn
                    axes[0].plot([], [], color="0.3", lw=0.8, ls=ls,
                                 label="FEMA P-646 %s = %.0f N/m (off the scale)" % (text, dc[name]))
                else:
                    axes[0].axhline(dc[name], color="0.3", lw=0.8, ls=ls,
                                    label="FEMA P-646 %s = %.0f N/m, finest run's station" % (text, dc[name]))
        axes[0].set_ylim(top=top)
    axes[0].set_ylabel("Fx on the block (N/m), %.2g s average" % window)
    axes[1].set_ylabel("face_low pressure (kPa)")
    axes[1].set_xlabel("t (s)")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6.5, loc="upper left")
    return True


def loads(runs, out_dir, window=0.05):
    """The block hit by test 1's surge: Fx and the upstream face's low pressure, filtered,
    per run, with the design-practice forces of the finest run."""
    fig, axes = plt.subplots(2, 1, figsize=(9.0, 6.0), sharex=True)
    if not _load_column(axes, runs, LOAD_STYLE, window):
        plt.close(fig)
        return None
    return _save(fig, out_dir, "loads_block.png")


def loads_more(runs, out_dir, window=0.05):
    """The block under test 3's surge (left) and test 6's bore (right), as loads()."""
    fig, axes = plt.subplots(2, len(LOAD_MORE_STYLE), figsize=(13.0, 6.0), sharex=True)
    drawn = [_load_column(axes[:, i], runs, style, window)
             for i, style in enumerate(LOAD_MORE_STYLE.values())]
    if not any(drawn):
        plt.close(fig)
        return None
    for i, test in enumerate(LOAD_MORE_STYLE):
        t = plan.TESTS[test]
        axes[0][i].set_title("test %d: d0 = %.2f m, h0 = %.2f m" % (test, t["d0"], t["h0"]), fontsize=9)
    return _save(fig, out_dir, "loads_block_t3_t6.png")


def spheric(out_dir, results, window):
    """SPHERIC Test 2: P1-P8 and H1-H4 of each spacing (pressures filtered by `window` s, as
    the record drawn beside them) against the MARIN record. `results`: [(key, dx, end, res,
    series)] of spheric_test2.compare."""
    if not results:
        return None
    from . import spheric_test2 as st2
    colors = ["tab:blue", "tab:red", "tab:green"]
    fig, axes = plt.subplots(3, 4, figsize=(16, 10), sharex=True)
    t_max = max(end for _k, _dx, end, _r, _s in results)
    for j, (key, dx, end, res, series) in enumerate(results):
        tp, P, tg, H, te_p, EP, te_h, EH = series
        for i, n in enumerate(st2.PROBES):
            ax = axes[i // 4][i % 4]
            if j == 0:
                ax.plot(te_p, moving_average(te_p, EP[n], window) / 1e3, color="0.55", lw=0.7,
                        label="MARIN record, %g s mean" % window)
            ax.plot(tp, moving_average(tp, P[n], window) / 1e3, color=colors[j], lw=0.7,
                    label="dx = %.3g m, %g s mean" % (dx, window))
            ax.set_title(n, fontsize=9)
            ax.set_ylabel("p (kPa)")
        for i, n in enumerate(st2.GAUGES):
            ax = axes[2][i]
            if j == 0:
                ax.plot(te_h, EH[n], color="0.55", lw=0.8, label="MARIN record")
            ax.plot(tg, H[n], color=colors[j], lw=0.8, label="dx = %.3g m" % dx)
            ax.set_title(n, fontsize=9)
            ax.set_ylabel("h (m)")
            ax.set_xlabel("t (s)")
    for row in axes:
        for ax in row:
            ax.grid(alpha=0.3)
            ax.set_xlim(0, t_max)
    axes[0][0].legend(fontsize=7, loc="upper right")
    axes[2][0].legend(fontsize=7, loc="upper left")
    fig.suptitle("SPHERIC Test 2 (Kleefsman et al. 2005): pressures on the box (P1-P4 front face, "
                 "P5-P8 top) and water heights, per spacing, against the record")
    return _save(fig, out_dir, "spheric_test2.png")
