#!/usr/bin/env python3
"""Plot a tsunamix run against the exact dam-break solutions.

    scripts/plot_run.py RUN_DIR [-o PNG_DIR] [--d0 D0] [--h0 H0] [--friction F] [--gravity G]

Reads the output directory of `tsunamix run` (docs/user_guide.md, Output directory):

    run.prm       Dam break/Impoundment depth, Still water depth; Gauges/Names,
                  Positions, Arrival threshold; SWE/Darcy friction factor
    summary.json  profile_time (or arrival_times, to date profile.csv)
    gauges.csv    t,<gauge names...>   depth at each gauge
    front.csv     t,x_front
    profile.csv   x,h                  at the moment the front reaches the last gauge

and writes into PNG_DIR (default RUN_DIR/plots):

    gauges.png    depth time series at each gauge vs Ritter (dry bed) or Stoker (wet bed)
    profile.png   the profile vs Ritter / Stoker at its time
    front.png     front position vs 2 c0 t (Ritter) and U t (Stoker bore, wet bed)

With a Darcy friction factor f > 0 on a dry bed the Whitham/Chanson friction
front is drawn too. A missing file skips its plot with a message. The exact
solutions are small re-implementations of common/analytic.{h,cc}; see
docs/analytic.md for the formulas and references.

Needs python3, numpy and matplotlib only (Debian: python3-numpy,
python3-matplotlib).
"""

import argparse
import csv
import json
import math
import os
import sys


def _import_numpy_matplotlib():
    """numpy + matplotlib (Agg); re-run under Debian's python3 if this interpreter lacks them."""
    try:
        import numpy  # noqa: F401
        import matplotlib  # noqa: F401
    except ImportError:
        system_python = "/usr/bin/python3"
        if (os.path.exists(system_python) and os.path.realpath(sys.executable) !=
                os.path.realpath(system_python) and not os.environ.get("TSUNAMIX_PLOT_REEXEC")):
            os.environ["TSUNAMIX_PLOT_REEXEC"] = "1"
            os.execv(system_python, [system_python] + sys.argv)
        sys.exit("plot_run.py: needs numpy and matplotlib (apt-get install python3-numpy "
                 "python3-matplotlib)")


_import_numpy_matplotlib()

import numpy as np  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

G_DEFAULT = 9.81


# --------------------------------------------------------------------------- exact solutions
# Dam at x = 0, reservoir d0 for x < 0, still water h0 for x > 0 (docs/analytic.md).

def _fan(x, t, c0, g):
    """Ritter's rarefaction fan, seed eq. (9): h = (2 c0 - x/t)^2 / (9 g), u = 2/3 (c0 + x/t)."""
    xi = x / t
    c = (2.0 * c0 - xi) / 3.0
    return c * c / g, 2.0 / 3.0 * (c0 + xi)


def stoker_states(d0, h0, g=G_DEFAULT):
    """(h2, u2, U) of Stoker's wet-bed solution; (0, 2 c0, 2 c0) for h0 = 0 (Ritter).

    Bisection on y = c2/c0 of 2 (1 - y) - (U/c0) (1 - r/y^2), r = h0/d0, with
    U/c0 = y sqrt((y^2 + r)/(2 r)) (Bélanger, seed eq. 11) and u2 = 2 (c0 - c2).
    """
    if d0 <= 0.0:
        raise ValueError("impoundment depth d0 must be > 0, got %g" % d0)
    if h0 < 0.0 or h0 >= d0:
        raise ValueError("still water depth must satisfy 0 <= h0 < d0, got h0=%g, d0=%g" % (h0, d0))
    c0 = math.sqrt(g * d0)
    if h0 == 0.0:
        return 0.0, 2.0 * c0, 2.0 * c0
    r = h0 / d0

    def residual(y):
        return 2.0 * (1.0 - y) - y * math.sqrt((y * y + r) / (2.0 * r)) * (1.0 - r / (y * y))

    lo, hi = math.sqrt(r), 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid <= lo or mid >= hi:
            break
        if residual(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    y = 0.5 * (lo + hi)
    return y * y * d0, 2.0 * c0 * (1.0 - y), c0 * y * math.sqrt((y * y + r) / (2.0 * r))


def stoker_profile(x, t, d0, h0, g=G_DEFAULT):
    """Depth and velocity of the Stoker (h0 > 0) or Ritter (h0 = 0) solution; x, t broadcast."""
    x, t = np.broadcast_arrays(np.asarray(x, float), np.asarray(t, float))
    h2, u2, U = stoker_states(d0, h0, g)
    c0, c2 = math.sqrt(g * d0), math.sqrt(g * h2)
    h = np.where(x < 0.0, d0, h0).astype(float)
    u = np.zeros_like(h)
    moving = t > 0.0
    ts = np.where(moving, t, 1.0)
    fan_h, fan_u = _fan(x, ts, c0, g)
    in_fan = moving & (x > -c0 * ts) & (x < (u2 - c2) * ts)
    plateau = moving & (x >= (u2 - c2) * ts) & (x < U * ts)
    ahead = moving & (x >= U * ts)
    h = np.where(moving & (x <= -c0 * ts), d0, h)
    u = np.where(moving & (x <= -c0 * ts), 0.0, u)
    h = np.where(in_fan, fan_h, h)
    u = np.where(in_fan, fan_u, u)
    h = np.where(plateau, h2, h)
    u = np.where(plateau, u2, u)
    h = np.where(ahead, h0, h)
    u = np.where(ahead, 0.0, u)
    return h, u


def chanson_celerity(t, d0, f, g=G_DEFAULT):
    """Front celerity U(t) with Darcy friction f (Chanson's cubic): (2 - u)^3 = 3 f T u^2."""
    t = np.asarray(t, float)
    c0 = math.sqrt(g * d0)
    a = 3.0 * f * np.maximum(t, 0.0) * math.sqrt(g / d0)
    lo, hi = np.zeros_like(a), np.full_like(a, 2.0)
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        positive = (2.0 - mid) ** 3 - a * mid * mid > 0.0
        lo = np.where(positive, mid, lo)
        hi = np.where(positive, hi, mid)
    u = np.where(a == 0.0, 2.0, 0.5 * (lo + hi))
    return c0 * u


def chanson_front(t, d0, f, g=G_DEFAULT):
    """Front position x_s(t) = (c0/2 + 3 U/4) t of the friction front."""
    t = np.asarray(t, float)
    c0 = math.sqrt(g * d0)
    return np.where(t > 0.0, (0.5 * c0 + 0.75 * chanson_celerity(t, d0, f, g)) * t, 0.0)


def chanson_profile(x, t, d0, f, g=G_DEFAULT):
    """Depth of the Whitham/Chanson dry-bed friction solution; x, t broadcast."""
    x, t = np.broadcast_arrays(np.asarray(x, float), np.asarray(t, float))
    c0 = math.sqrt(g * d0)
    h = np.where(x < 0.0, d0, 0.0).astype(float)
    moving = t > 0.0
    ts = np.where(moving, t, 1.0)
    U = chanson_celerity(ts, d0, f, g)
    xs = (0.5 * c0 + 0.75 * U) * ts
    x1 = (1.5 * U - c0) * ts
    fan_h, _ = _fan(x, ts, c0, g)
    tip_h = np.sqrt(np.maximum(0.25 * f * U * U / g * (xs - x), 0.0))
    h = np.where(moving & (x <= -c0 * ts), d0, h)
    h = np.where(moving & (x > -c0 * ts) & (x < x1), fan_h, h)
    h = np.where(moving & (x >= x1) & (x < xs), tip_h, h)
    h = np.where(moving & (x >= xs), 0.0, h)
    return h


def ideal_arrival_time(x, d0, h0, threshold=0.0, g=G_DEFAULT):
    """First time the exact depth at x > 0 exceeds h0 + threshold (inf if never)."""
    h2, _, U = stoker_states(d0, h0, g)
    if x <= 0.0:
        return 0.0
    if h2 - h0 > threshold:
        return x / U
    speed = 2.0 * math.sqrt(g * d0) - 3.0 * math.sqrt(g * (h0 + max(threshold, 0.0)))
    return x / speed if speed > 0.0 else math.inf


# --------------------------------------------------------------------------- reading a run

def parse_prm(path):
    """deal.II .prm file -> {"Section/Sub/Name": "value"} (comments and `end` handled)."""
    values, stack = {}, []
    with open(path, encoding="utf-8", errors="replace") as stream:
        for raw in stream:
            line = raw.split("#", 1)[0].strip()
            if not line:
                continue
            words = line.split(None, 1)
            keyword = words[0].lower()
            if keyword == "subsection" and len(words) > 1:
                stack.append(words[1].strip())
            elif keyword == "end":
                if stack:
                    stack.pop()
            elif keyword == "set" and len(words) > 1 and "=" in words[1]:
                name, value = words[1].split("=", 1)
                values["/".join(stack + [name.strip()])] = value.strip()
    return values


def prm_get(prm, path, default=None):
    """Value at the full path, else the first entry with that final name."""
    if path in prm:
        return prm[path]
    name = path.split("/")[-1].lower()
    for key, value in prm.items():
        if key.split("/")[-1].lower() == name:
            return value
    return default


def prm_float(prm, path, default=None):
    value = prm_get(prm, path)
    if value is None or value == "":
        return default
    try:
        return float(value)
    except ValueError:
        print("plot_run.py: %s = %r is not a number, using %r" % (path, value, default))
        return default


def prm_list(prm, path):
    value = prm_get(prm, path)
    if not value:
        return []
    return [item.strip() for item in value.split(",") if item.strip()]


def read_csv(path):
    """(header list, 2D float array with one row per line); None if missing or empty."""
    if not os.path.isfile(path):
        print("plot_run.py: no %s, skipping its plot" % path)
        return None
    with open(path, newline="", encoding="utf-8", errors="replace") as stream:
        rows = [row for row in csv.reader(stream) if row and not row[0].startswith("#")]
    if len(rows) < 2:
        print("plot_run.py: %s has no data rows, skipping its plot" % path)
        return None
    header = [name.strip() for name in rows[0]]
    data = []
    for row in rows[1:]:
        try:
            data.append([float(v) if v.strip() not in ("", "null") else math.nan for v in row])
        except ValueError:
            print("plot_run.py: %s: unreadable line %r, ignored" % (path, ",".join(row)))
            continue
    width = len(header)
    data = [r[:width] + [math.nan] * (width - len(r)) for r in data]
    if not data:
        print("plot_run.py: %s has no numeric rows, skipping its plot" % path)
        return None
    return header, np.array(data, dtype=float)


class Run:
    """What the plots need from a run directory, with the exact-solution parameters."""

    def __init__(self, run_dir, args):
        self.dir = run_dir
        self.prm = {}
        prm_path = os.path.join(run_dir, "run.prm")
        if os.path.isfile(prm_path):
            self.prm = parse_prm(prm_path)
        else:
            print("plot_run.py: no %s: depths for the exact solutions must come from --d0/--h0"
                  % prm_path)
        self.summary = {}
        summary_path = os.path.join(run_dir, "summary.json")
        if os.path.isfile(summary_path):
            try:
                with open(summary_path, encoding="utf-8") as stream:
                    self.summary = json.load(stream)
            except (OSError, ValueError) as error:
                print("plot_run.py: cannot read %s (%s), ignoring it" % (summary_path, error))
        else:
            print("plot_run.py: no %s" % summary_path)

        self.g = args.gravity if args.gravity is not None else \
            prm_float(self.prm, "SPH/Gravity", G_DEFAULT)
        self.d0 = args.d0 if args.d0 is not None else \
            prm_float(self.prm, "Dam break/Impoundment depth")
        self.h0 = args.h0 if args.h0 is not None else \
            prm_float(self.prm, "Dam break/Still water depth", 0.0)
        self.f = args.friction if args.friction is not None else \
            prm_float(self.prm, "SWE/Darcy friction factor", 0.0)
        self.threshold = prm_float(self.prm, "Gauges/Arrival threshold", 0.01)
        self.mode = str(self.summary.get("mode", prm_get(self.prm, "Mode", "?")))
        self.gauge_names = prm_list(self.prm, "Gauges/Names")
        self.gauge_positions = {}
        positions = prm_list(self.prm, "Gauges/Positions")
        if self.gauge_names and len(positions) == len(self.gauge_names):
            try:
                self.gauge_positions = dict(zip(self.gauge_names, map(float, positions)))
            except ValueError:
                print("plot_run.py: Gauges/Positions is not a list of numbers")
        elif self.gauge_names or positions:
            print("plot_run.py: %d gauge names but %d positions in run.prm"
                  % (len(self.gauge_names), len(positions)))

        self.exact = None
        if self.d0 is not None:
            try:
                self.exact = stoker_states(self.d0, self.h0, self.g)
            except ValueError as error:
                print("plot_run.py: no exact solution: %s" % error)

    @property
    def wet(self):
        return self.h0 > 0.0

    @property
    def c0(self):
        return math.sqrt(self.g * self.d0)

    def title(self):
        text = "%s run %s" % (self.mode, os.path.basename(os.path.normpath(self.dir)))
        if self.d0 is not None:
            text += ": d0 = %g m, h0 = %g m" % (self.d0, self.h0)
        if self.f > 0.0:
            text += ", f = %g" % self.f
        return text

    def exact_depth(self, x, t):
        """The reference depth: Stoker (wet) or Ritter (dry)."""
        return stoker_profile(x, t, self.d0, self.h0, self.g)[0]

    def exact_label(self):
        return "Stoker (1957)" if self.wet else "Ritter (1892)"

    def last_gauge(self):
        if self.gauge_positions:
            return max(self.gauge_positions, key=self.gauge_positions.get)
        return self.gauge_names[-1] if self.gauge_names else None

    def profile_time(self):
        """profile.csv's time: summary profile_time, else the last gauge's arrival."""
        value = self.summary.get("profile_time")
        if isinstance(value, (int, float)):
            return float(value), "summary.json profile_time"
        arrivals = self.summary.get("arrival_times") or {}
        last = self.last_gauge()
        if last is not None and isinstance(arrivals.get(last), (int, float)):
            return float(arrivals[last]), "arrival at %s (summary.json)" % last
        known = {k: v for k, v in arrivals.items() if isinstance(v, (int, float))}
        if known:
            name = max(known, key=lambda k: self.gauge_positions.get(k, known[k]))
            return float(known[name]), "arrival at %s (summary.json)" % name
        if last is not None and last in self.gauge_positions and self.exact is not None:
            t = ideal_arrival_time(self.gauge_positions[last], self.d0, self.h0, self.threshold,
                                   self.g)
            if math.isfinite(t):
                return t, "exact arrival at %s (no time in summary.json)" % last
        return None, None


# --------------------------------------------------------------------------- plots

def plot_gauges(run, out_dir):
    table = read_csv(os.path.join(run.dir, "gauges.csv"))
    if table is None:
        return None
    header, data = table
    if len(header) < 2 or header[0].lower() != "t":
        print("plot_run.py: gauges.csv header should be t,<names>, got %s; skipping"
              % ",".join(header))
        return None
    t = data[:, 0]
    names = header[1:]
    n = len(names)
    ncols = 2 if n > 3 else 1
    nrows = int(math.ceil(n / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(6.0 * ncols, 2.2 * nrows + 0.8),
                             sharex=True, squeeze=False)
    t_exact = np.linspace(0.0, max(float(np.nanmax(t)), 1e-9), 1000)
    rows = []
    for k, name in enumerate(names):
        ax = axes[k // ncols][k % ncols]
        ax.plot(t, data[:, k + 1], "-", color="tab:blue", lw=1.2, label="simulated")
        x = run.gauge_positions.get(name)
        if x is not None and run.exact is not None:
            ax.plot(t_exact, run.exact_depth(x, t_exact), "--", color="k", lw=1.0,
                    label=run.exact_label())
            if not run.wet and run.f > 0.0:
                ax.plot(t_exact, chanson_profile(x, t_exact, run.d0, run.f, run.g), ":",
                        color="tab:red", lw=1.2, label="friction (Chanson), f = %g" % run.f)
            t_arr = ideal_arrival_time(x, run.d0, run.h0, run.threshold, run.g)
            sim = (run.summary.get("arrival_times") or {}).get(name)
            rows.append((name, x, sim, t_arr))
        ax.set_title("%s%s" % (name, "" if x is None else "  (x = %g m)" % x), fontsize=9)
        ax.set_ylabel("h (m)")
        ax.grid(alpha=0.3)
        if k == 0:
            ax.legend(fontsize=7, loc="best")
    for k in range(n, nrows * ncols):
        axes[k // ncols][k % ncols].set_visible(False)
    for col in range(ncols):
        axes[-1][col].set_xlabel("t (s)")
    fig.suptitle(run.title(), fontsize=10)
    fig.tight_layout()
    path = os.path.join(out_dir, "gauges.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    if rows:
        print("arrival times (depth > h0 + %g m):" % run.threshold)
        print("  %-6s %8s %12s %12s" % ("gauge", "x (m)", "run (s)", "exact (s)"))
        for name, x, sim, exact in rows:
            sim_text = "%.3f" % sim if isinstance(sim, (int, float)) else "-"
            print("  %-6s %8.3f %12s %12.3f" % (name, x, sim_text, exact))
    return path


def plot_profile(run, out_dir):
    table = read_csv(os.path.join(run.dir, "profile.csv"))
    if table is None:
        return None
    header, data = table
    if data.shape[1] < 2:
        print("plot_run.py: profile.csv needs columns x,h; skipping")
        return None
    x, h = data[:, 0], data[:, 1]
    t, source = run.profile_time()
    fig, ax = plt.subplots(figsize=(9.0, 4.0))
    ax.plot(x, h, "-", color="tab:blue", lw=1.2, label="simulated")
    if t is not None and run.exact is not None:
        xe = np.linspace(min(float(np.nanmin(x)), -run.c0 * t * 1.05),
                         float(np.nanmax(x)), 2000)
        xe = xe[xe >= float(np.nanmin(x))]
        ax.plot(xe, stoker_profile(xe, t, run.d0, 0.0, run.g)[0], "--", color="0.5", lw=1.0,
                label="Ritter (1892)")
        if run.wet:
            ax.plot(xe, run.exact_depth(xe, t), "--", color="k", lw=1.0, label="Stoker (1957)")
            ax.axhline(run.exact[0], color="k", lw=0.5, ls=":")
        elif run.f > 0.0:
            ax.plot(xe, chanson_profile(xe, t, run.d0, run.f, run.g), ":", color="tab:red",
                    lw=1.2, label="friction (Chanson), f = %g" % run.f)
        ax.set_title("%s\nt = %.3f s (%s)" % (run.title(), t, source), fontsize=9)
    else:
        ax.set_title("%s\n(time of profile unknown: no exact solution drawn)" % run.title(),
                     fontsize=9)
        if t is None:
            print("plot_run.py: profile time unknown (no profile_time or arrival_times in "
                  "summary.json); plotting profile.csv alone")
    for name, xg in run.gauge_positions.items():
        ax.axvline(xg, color="0.85", lw=0.6, zorder=0)
    ax.set_xlabel("x (m), dam at x = 0")
    ax.set_ylabel("h (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(out_dir, "profile.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_front(run, out_dir):
    table = read_csv(os.path.join(run.dir, "front.csv"))
    if table is None:
        return None
    header, data = table
    if data.shape[1] < 2:
        print("plot_run.py: front.csv needs columns t,x_front; skipping")
        return None
    t, x = data[:, 0], data[:, 1]
    fig, ax = plt.subplots(figsize=(7.0, 4.5))
    ax.plot(t, x, "-", color="tab:blue", lw=1.4, label="simulated front")
    if run.exact is not None:
        te = np.linspace(0.0, max(float(np.nanmax(t)), 1e-9), 500)
        ax.plot(te, 2.0 * run.c0 * te, "--", color="0.4", lw=1.0,
                label="Ritter 2 c0 t (2 c0 = %.3f m/s)" % (2.0 * run.c0))
        if run.wet:
            ax.plot(te, run.exact[2] * te, "--", color="k", lw=1.0,
                    label="Stoker U t (U = %.3f m/s)" % run.exact[2])
        elif run.f > 0.0:
            ax.plot(te, chanson_front(te, run.d0, run.f, run.g), ":", color="tab:red", lw=1.2,
                    label="friction (Chanson), f = %g" % run.f)
    for name, xg in run.gauge_positions.items():
        ax.axhline(xg, color="0.85", lw=0.6, zorder=0)
    # Keep the channel in view: the exact lines run on past its end.
    top = max([float(np.nanmax(x))] + list(run.gauge_positions.values()) +
              [prm_float(run.prm, "Dam break/Channel length", 0.0)])
    if top > 0.0:
        ax.set_ylim(min(0.0, float(np.nanmin(x))), 1.1 * top)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("front position x (m)")
    ax.set_title(run.title(), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    path = os.path.join(out_dir, "front.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Plot a tsunamix run (gauges, profile, front) against Ritter/Stoker.")
    parser.add_argument("run_dir", metavar="RUN_DIR", help="output directory of tsunamix run")
    parser.add_argument("-o", "--output", metavar="PNG_DIR",
                        help="where to write the PNG files (default RUN_DIR/plots)")
    parser.add_argument("--d0", type=float, help="impoundment depth, m (default: run.prm)")
    parser.add_argument("--h0", type=float, help="still water depth, m (default: run.prm)")
    parser.add_argument("--friction", type=float,
                        help="Darcy friction factor for the dry-bed friction front "
                             "(default: run.prm SWE/Darcy friction factor)")
    parser.add_argument("--gravity", type=float, help="g, m/s^2 (default 9.81)")
    args = parser.parse_args(argv)

    if not os.path.isdir(args.run_dir):
        print("plot_run.py: %s is not a directory" % args.run_dir, file=sys.stderr)
        return 2
    out_dir = args.output or os.path.join(args.run_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)

    run = Run(args.run_dir, args)
    written = []
    for plot in (plot_gauges, plot_profile, plot_front):
        try:
            path = plot(run, out_dir)
        except Exception as error:  # one broken file must not stop the other plots
            print("plot_run.py: %s failed: %s" % (plot.__name__, error))
            path = None
        if path:
            written.append(path)
    for path in written:
        print("wrote %s" % path)
    if not written:
        print("plot_run.py: nothing to plot in %s" % args.run_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
