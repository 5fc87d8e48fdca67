"""Measurements on a tsunamix run directory, as the seed paper defines them.

* longitudinal profile when the front reaches US7 (profile.csv at
  summary.json "profile_time"; Figs. 4 and 8) and its RMS distance to Ritter
  (dry) or Stoker (wet) over the part of the channel the reference is valid
  in (see `profile_error`);
* gauge arrival times (depth > h0 + 1 cm) and the average front celerity
  eq. (10) relative to US1 at x = 2.0 m (Figs. 5 and 9), from summary.json;
* the plateau depth behind a bore: mean depth over US2..US4 (10.1-13.1 m)
  at the profile time (Fig. 8's h2);
* vertical velocity profiles at US7 (velocity_US7.csv, Figs. 6 and 10) and,
  for the SWE, the depth-averaged velocity from the HDF5 fields.
"""

import csv
import json
import math
import os
import re

import numpy as np

from . import reference as ref


def _load_json(path):
    try:
        with open(path, encoding="utf-8") as stream:
            return json.load(stream)
    except (OSError, ValueError):
        return None


def read_table(path):
    """(header, 2D array) of a CSV with a header line; None when missing or empty."""
    if not os.path.isfile(path):
        return None
    with open(path, newline="", encoding="utf-8", errors="replace") as stream:
        rows = [row for row in csv.reader(stream) if row and not row[0].startswith("#")]
    if len(rows) < 2:
        return None
    header = [h.strip() for h in rows[0]]
    data = []
    for row in rows[1:]:
        try:
            data.append([float(v) if v.strip() not in ("", "null", "nan") else math.nan
                         for v in row[:len(header)]])
        except ValueError:
            continue
    if not data:
        return None
    width = len(header)
    return header, np.array([r + [math.nan] * (width - len(r)) for r in data], float)


class RunData:
    """Everything the report reads from one run directory."""

    def __init__(self, directory, run=None):
        self.dir = directory
        self.run = run
        self.record = _load_json(os.path.join(directory, "validate.json")) or {}
        self.summary = _load_json(os.path.join(directory, "summary.json")) or {}
        self.prm = {}
        prm_path = os.path.join(directory, "run.prm")
        if os.path.isfile(prm_path):
            self.prm = ref.plot_run.parse_prm(prm_path)
        self._gauges = None
        self._profile = None

    @property
    def ok(self):
        return self.record.get("status") == "ok" and bool(self.summary)

    @property
    def status(self):
        return self.record.get("status", "not run")

    def prm_float(self, path, default=None):
        return ref.plot_run.prm_float(self.prm, path, default)

    @property
    def d0(self):
        return self.prm_float("Dam break/Impoundment depth")

    @property
    def h0(self):
        return self.prm_float("Dam break/Still water depth", 0.0)

    @property
    def reservoir(self):
        return self.prm_float("Dam break/Reservoir length")

    @property
    def channel(self):
        return self.prm_float("Dam break/Channel length")

    @property
    def mode(self):
        return self.summary.get("mode", self.run.mode if self.run else "?")

    def gauge_positions(self):
        names = ref.plot_run.prm_list(self.prm, "Gauges/Names")
        positions = [float(v) for v in ref.plot_run.prm_list(self.prm, "Gauges/Positions")]
        return dict(zip(names, positions))

    def gauges(self):
        """(t, {name: depth array})."""
        if self._gauges is None:
            table = read_table(os.path.join(self.dir, "gauges.csv"))
            if table is None:
                self._gauges = (None, {})
            else:
                header, data = table
                self._gauges = (data[:, 0], {n: data[:, i + 1] for i, n in enumerate(header[1:])})
        return self._gauges

    def gauge_at(self, name, t):
        """Depth at a gauge at the sample nearest to t (None if no sample within 1e-6 s... or 0.6 interval)."""
        times, series = self.gauges()
        if times is None or name not in series:
            return None
        i = int(np.argmin(np.abs(times - t)))
        return float(series[name][i]), float(times[i])

    def profile(self):
        """(x, h) of profile.csv, or None."""
        if self._profile is None:
            table = read_table(os.path.join(self.dir, "profile.csv"))
            self._profile = (table[1][:, 0], table[1][:, 1]) if table else False
        return self._profile or None

    @property
    def profile_time(self):
        value = self.summary.get("profile_time")
        return float(value) if isinstance(value, (int, float)) else None

    def front(self):
        table = read_table(os.path.join(self.dir, "front.csv"))
        return (table[1][:, 0], table[1][:, 1]) if table else None

    def arrivals(self):
        return {k: v for k, v in (self.summary.get("arrival_times") or {}).items()}

    def celerities(self):
        return {k: v for k, v in (self.summary.get("front_celerity") or {}).items()}

    def sustained_arrivals(self, hold=0.1):
        """Arrival times with the depth above h0 + threshold for at least `hold` seconds after.

        The seed's (and summary.json's arrival_times) arrival is the first crossing. In coarse
        SPH a few isolated particles can run ahead of a dry-bed front and lift
        a gauge over 1 cm for one sample; requiring the depth to stay above the
        threshold for 0.1 s (about one sample of the flume's 12.5 Hz sensors)
        gives the arrival of the water body. Identical to the first crossing
        wherever the depth rises monotonically (SWE, wet-bed bores).
        """
        times, series = self.gauges()
        out = {}
        if times is None:
            return out
        level = self.h0 + self.prm_float("Gauges/Arrival threshold", 0.01)
        dt = float(np.median(np.diff(times))) if times.size > 1 else 0.0
        n_hold = max(1, int(round(hold / dt))) if dt > 0 else 1
        for name, h in series.items():
            above = h > level
            out[name] = None
            for i in range(1, len(h)):
                if above[i] and not above[i - 1] and above[i:i + n_hold].all() and i + n_hold <= len(h):
                    # interpolate the crossing between samples i-1 and i
                    f = (level - h[i - 1]) / (h[i] - h[i - 1]) if h[i] != h[i - 1] else 0.0
                    out[name] = float(times[i - 1] + f * (times[i] - times[i - 1]))
                    break
        return out

    def sustained_celerities(self, hold=0.1):
        """Eq. (10) relative to the first gauge with sustained_arrivals."""
        arr = self.sustained_arrivals(hold)
        pos = self.gauge_positions()
        names = list(pos)
        if not names or arr.get(names[0]) is None:
            return {}
        first = names[0]
        return {n: ref.celerity_eq10(pos[n], pos[first], arr.get(n), arr[first]) for n in names[1:]}

    def velocity_profile(self, gauge, t):
        """(z, u) of velocity_<gauge>.csv at the sample time nearest to t, and that time."""
        table = read_table(os.path.join(self.dir, "velocity_%s.csv" % gauge))
        if table is None:
            return None
        data = table[1]
        times = np.unique(data[:, 0])
        if times.size == 0:
            return None
        tk = times[int(np.argmin(np.abs(times - t)))]
        if abs(tk - t) > 0.051:
            return None
        rows = data[np.abs(data[:, 0] - tk) < 1e-9]
        rows = rows[np.argsort(rows[:, 1])]
        return rows[:, 1], rows[:, 2], float(tk)

    def _field_frame(self, index, pattern, t):
        """(HDF5 path, time) of the field frame nearest to t listed in fields/<index> (an XDMF
        file; `pattern` finds (time, file) pairs), or None: no index, no h5py, or no frame
        within 0.051 s of t."""
        path = os.path.join(self.dir, "fields", index)
        if not os.path.isfile(path):
            return None
        try:
            import h5py  # noqa: F401
        except ImportError:
            return None
        with open(path, encoding="utf-8") as stream:
            frames = re.findall(pattern, stream.read(), re.S)
        if not frames:
            return None
        times = np.array([float(v) for v, _ in frames])
        k = int(np.argmin(np.abs(times - t)))
        if abs(times[k] - t) > 0.051:
            return None
        return os.path.join(self.dir, "fields", frames[k][1]), float(times[k])

    def swe_field(self, t):
        """(x, h, u) of the SWE HDF5 field nearest to t (1D), or None."""
        frame = self._field_frame("swe.xdmf", r'<Time Value="([^"]+)"/>.*?(swe_\d+\.h5):/xyz?<', t)
        if frame is None:
            return None
        import h5py
        with h5py.File(frame[0], "r") as h5:
            # 1D runs are written as a strip of quadrilaterals (two nodes per x, "xyz"; older
            # files "xy" points): one value per x, the mean over the nodes at that x
            coords = np.array(h5["xyz"] if "xyz" in h5 else h5["xy"])
            depth = np.array(h5["depth"]).ravel()
            vel = np.array(h5["velocity"])
            u = vel[:, 0] if vel.ndim == 2 else vel
            x, inverse = np.unique(np.round(coords[:, 0], 12), return_inverse=True)
            count = np.bincount(inverse)
            return (x, np.bincount(inverse, depth) / count, np.bincount(inverse, u) / count,
                    frame[1])

    def sph_particles(self, t):
        """(x, z, speed, time) of the fluid particles in the SPH field nearest to t (2D), or None."""
        frame = self._field_frame("particles.xmf", r'<Time Value="([^"]+)"/>.*?(particles_\d+\.h5):', t)
        if frame is None:
            return None
        import h5py
        with h5py.File(frame[0], "r") as h5:
            pos = np.array(h5["position"])
            vel = np.array(h5["velocity"])
            fluid = np.array(h5["kind"]).ravel() == 0
        up = 1 if pos.shape[1] == 2 or np.allclose(pos[:, 2], pos[0, 2]) else 2
        speed = np.sqrt((vel[fluid] ** 2).sum(axis=1))
        return pos[fluid, 0], pos[fluid, up], speed, frame[1]

    def fluid_at_box(self, box, reach):
        """Per SPH field frame (2D): (t, fluid particles within `reach` of the box (x0, x1, z0,
        z1), those inside it, and the density and pressure range of those inside), or []."""
        path = os.path.join(self.dir, "fields", "particles.xmf")
        try:
            import h5py
            with open(path, encoding="utf-8") as stream:
                frames = re.findall(r'<Time Value="([^"]+)"/>.*?(particles_\d+\.h5):', stream.read(), re.S)
        except (ImportError, OSError):
            return []
        x0, x1, z0, z1 = box
        out = []
        for value, name in frames:
            with h5py.File(os.path.join(self.dir, "fields", name), "r") as h5:
                pos = np.array(h5["position"])
                fluid = np.array(h5["kind"]).ravel() == 0
                rho = np.array(h5["density"]).ravel()
                p = np.array(h5["pressure"]).ravel()
            up = 1 if pos.shape[1] == 2 or np.allclose(pos[:, 2], pos[0, 2]) else 2
            x, z = pos[:, 0], pos[:, up]
            near = fluid & (x > x0 - reach) & (x < x1 + reach) & (z > z0 - reach) & (z < z1 + reach)
            inside = fluid & (x > x0) & (x < x1) & (z > z0) & (z < z1)
            rng = lambda v: (float(v.min()), float(v.max())) if v.size else (None, None)
            out.append((float(value), int(near.sum()), int(inside.sum()), rng(rho[inside]), rng(p[inside])))
        return out

    def mass_imbalance(self):
        mass = self.summary.get("mass") or {}
        try:
            initial = float(mass["initial"])
            return (float(mass["final"]) + float(mass.get("outflow", 0.0)) -
                    float(mass.get("inflow", 0.0)) - initial) / initial
        except (KeyError, TypeError, ValueError, ZeroDivisionError):
            return None

    def cost(self):
        s = self.summary
        return dict(wall=s.get("wall_seconds"), particles=s.get("particles"), cells=s.get("cells"),
                    steps=s.get("steps"), throughput=s.get("particle_steps_per_second"))


# --------------------------------------------------------------------------- metrics

def reference_range(data, t):
    """x-range where the ideal solution applies at time t and the run has data.

    Lower end: the head of the negative wave, -c0 t, or, with a short
    reservoir, the head of its reflection from the back wall (behind which
    the run's flow is no longer the infinite-reservoir one). Upper end, dry
    bed: 1.5 c0 t (beyond, Ritter's tip is a depth < d0/36 that no method
    resolves, docs/analytic.md); wet bed: the paper's channel, 14 m (the wet
    runs' channel is longer, plan.WET_CHANNEL).
    """
    d0, h0 = data.d0, data.h0
    c0 = ref.c0_of(d0)
    lo = max(-c0 * t, ref.reflected_wave_position(t, d0, h0, data.reservoir))
    hi = min(data.channel, 14.0) if h0 > 0.0 else min(1.5 * c0 * t, data.channel)
    return lo, hi


def profile_error(data):
    """RMS of h - h_ref (m) over reference_range at profile_time, and that range."""
    prof = data.profile()
    t = data.profile_time
    if prof is None or t is None or data.d0 is None:
        return None
    x, h = prof
    lo, hi = reference_range(data, t)
    mask = (x >= lo) & (x <= hi) & np.isfinite(h)
    if mask.sum() < 3:
        return None
    href = ref.stoker_profile(x[mask], t, data.d0, data.h0)[0]
    return dict(rms=float(np.sqrt(np.mean((h[mask] - href) ** 2))), lo=lo, hi=hi, t=t,
                l1=float(np.mean(np.abs(h[mask] - href))))


def depth_at(data, x0):
    prof = data.profile()
    if prof is None:
        return None
    x, h = prof
    return float(np.interp(x0, x, h))


def plateau_depth(data, x_lo=10.10, x_hi=13.10):
    """Mean depth over US2..US4 at the profile time (the bore's plateau h2 in Stoker's solution)."""
    prof = data.profile()
    if prof is None:
        return None
    x, h = prof
    mask = (x >= x_lo) & (x <= x_hi)
    return float(np.mean(h[mask])) if mask.any() else None


def velocity_metrics(data, t, gauge="US7"):
    """Depth-averaged u, the profile, the depth at the gauge; SWE from fields."""
    x_gauge = data.gauge_positions().get(gauge)
    if data.mode == "swe":
        field = data.swe_field(t)
        if field is None or x_gauge is None:
            return None
        x, h, u, tk = field
        return dict(t=tk, mean=float(np.interp(x_gauge, x, u)), depth=float(np.interp(x_gauge, x, h)),
                    z=None, u=None)
    prof = data.velocity_profile(gauge, t)
    if prof is None:
        return None
    z, u, tk = prof
    depth = data.gauge_at(gauge, tk)
    finite = np.isfinite(u)
    z, u = z[finite], u[finite]
    if z.size == 0:
        return None
    return dict(t=tk, mean=float(np.mean(u)), depth=depth[0] if depth else None, z=z, u=u,
                bottom=float(u[0]), top=float(u[-1]), umax=float(np.max(u)))


def bore_head(data, gauge, window=1.0):
    """Peak depth at a gauge within `window` s after its sustained arrival (the bore head
    that loads on a structure see), and the mean over the next `window` s (its plateau)."""
    times, series = data.gauges()
    arr = data.sustained_arrivals().get(gauge)
    if times is None or gauge not in series or arr is None:
        return None
    h = series[gauge]
    head = (times >= arr) & (times <= arr + window)
    after = (times > arr + window) & (times <= arr + 2 * window)
    if not head.any():
        return None
    return dict(peak=float(np.nanmax(h[head])), t_peak=float(times[head][np.nanargmax(h[head])]),
                after=float(np.nanmean(h[after])) if after.any() else None)


def still_water(data, gauge, before=0.5):
    """Depth a gauge reads on the still water: at t = 0 (the first sample) and averaged over
    the `before` s ending 0.1 s before its first crossing of h0 + threshold."""
    times, series = data.gauges()
    arr = data.arrivals().get(gauge)
    if times is None or gauge not in series or arr is None:
        return None
    h = series[gauge]
    mask = (times >= arr - 0.1 - before) & (times <= arr - 0.1)
    return dict(initial=float(h[0]), before=float(np.nanmean(h[mask])) if mask.any() else None)


def front_fallback(data):
    """Largest backward jump (m) of front.csv over one sample, and when; None without a front."""
    front = data.front()
    if front is None or front[0].size < 2:
        return None
    t, x = front
    dx = np.diff(x)
    k = int(np.argmin(dx))
    return dict(jump=float(-dx[k]) if dx[k] < 0 else 0.0, t=float(t[k + 1]))


def column_depth(x, z, dx, x_lo, x_hi):
    """Depth on columns of width dx from particles (x, z): the top of the highest particle
    (+ dx/2) that has another one less than 1.5 dx below it in its column, so that a drop in
    the air does not lift the surface; 0 where a column holds none. The gauges' depth is
    likewise the top of the water body (docs/theory.md, Probes)."""
    edges = np.arange(x_lo, x_hi + dx, dx)
    centres = 0.5 * (edges[:-1] + edges[1:])
    k = np.floor((x - x_lo) / dx).astype(int)
    keep = (k >= 0) & (k < centres.size)
    k, zz = k[keep], z[keep]
    order = np.lexsort((-zz, k))  # by column, highest first
    k, zz = k[order], zz[order]
    depth = np.zeros(centres.size)
    starts = np.searchsorted(k, np.arange(centres.size))
    ends = np.searchsorted(k, np.arange(centres.size), side="right")
    for c in range(centres.size):
        col = zz[starts[c]:ends[c]]
        if col.size == 0:
            continue
        gaps = col[:-1] - col[1:]
        close = np.nonzero(gaps < 1.5 * dx)[0]
        depth[c] = (col[close[0]] if close.size else col[-1]) + 0.5 * dx
    return centres, depth


def _crossing(xc, h, level, i_from, step):
    """x where h crosses `level`, walking from column i_from by step (+1/-1), interpolated."""
    i = i_from
    while 0 <= i + step < h.size:
        a, b = h[i], h[i + step]
        if (a - level) * (b - level) <= 0.0 and a != b:
            return float(xc[i] + (level - a) / (b - a) * (xc[i + step] - xc[i]))
        i += step
    return None


def front_shape(data, t, behind=(0.25, 0.5, 1.0)):
    """The shape of the front at t (seed Figs. 3 and 7) from the SPH field nearest to t.

    Depths are column depths (`column_depth`: the top of the water body, not of a drop).
    Dry bed: the front x_f (front.csv at t) and the depth `behind` metres behind it.
    Wet bed: the bore x_f, where the depth first rises through h0 + (h2 - h0)/2 walking
    upstream from the still water at the channel's end (Stoker's h2 only sets that
    mid-level); the run's own plateau h_p, the mean depth 0.5-1.5 m behind x_f; and the face
    width, the distance between the crossings of h0 + 10 % and h0 + 90 % of (h_p - h0)
    (Stoker's bore is a jump; here at least a few dx, the columns' smoothing included).
    None without fields.
    """
    cloud = data.sph_particles(t)
    dx = data.prm_float("SPH/Particle spacing")
    if cloud is None or dx is None:
        return None
    x, z, _speed, tk = cloud
    h0, d0 = data.h0, data.d0
    out = dict(t=tk, dx=dx)
    if h0 > 0.0:
        end = data.channel or float(np.max(x))
        xc, h = column_depth(x, z, dx, 0.0, end)
        h2 = ref.stoker_states(d0, h0)[0]
        mid = h0 + 0.5 * (h2 - h0)
        # walk upstream from 1 m before the channel's end (past any drain at the end)
        start = int(np.searchsorted(xc, end - 1.0))
        above = [i for i in range(min(start, h.size - 1), -1, -1) if h[i] >= mid]
        if not above:
            return None
        i_mid = above[0]
        xf = _crossing(xc, h, mid, i_mid, +1)
        if xf is None:
            return None
        sel = (xc > xf - 1.5) & (xc < xf - 0.5)
        if not sel.any():
            return None
        hp = float(np.mean(h[sel]))
        lo, hi = h0 + 0.1 * (hp - h0), h0 + 0.9 * (hp - h0)
        x_lo = _crossing(xc, h, lo, i_mid, +1)
        x_hi = _crossing(xc, h, hi, i_mid, -1) if h[i_mid] < hi else _crossing(xc, h, hi, i_mid, +1)
        out["plateau"] = hp
        if x_lo is not None and x_hi is not None:
            out["face_width"] = abs(x_lo - x_hi)
    else:
        table = read_table(os.path.join(data.dir, "front.csv"))
        if table is None:
            return None
        ft = table[1]
        xf = float(ft[int(np.argmin(np.abs(ft[:, 0] - tk))), 1])
        xc, h = column_depth(x, z, dx, xf - 6.0, xf + 1.0)
    out["x_front"] = xf
    out["depth_behind"] = {b: float(np.interp(xf - b, xc, h)) for b in behind}
    return out
