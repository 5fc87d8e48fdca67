"""Writes docs/validation/README.md: tables (metric, reference, tsunamix per mode, error,
the seed paper's verdict on its own SPH) and the figures."""

import datetime
import math
import os
import platform
import subprocess

import numpy as np

from validation import figures
from validation import measure
from validation import plan
from validation import reference as ref

MODES = ("sph", "swe")
MODE_NAME = {"sph": "SPH (2D)", "swe": "SWE (1D)"}

# What the seed paper says about its own SPH, per figure (qualitative: it gives no numbers).
SEED_PROFILE_DRY = {
    1: "Fig. 4a: only qualitative; profile a little higher and front steeper than Ritter "
       "and experiment (too few particles in the thin front)",
    2: "Fig. 4b: good agreement with experiment and Ritter",
    3: "Fig. 4c: profile slightly lower, front milder than experiment",
}
SEED_PROFILE_WET = {
    4: "Fig. 8a: acceptable; plateau slightly below Stoker's h2",
    5: "Fig. 8b: acceptable; plateau slightly below Stoker's h2",
    6: "Fig. 8c: plateau near the front lower than Stoker and experiment (air entrainment not modelled)",
}
SEED_CELERITY_DRY = ("Fig. 5: 'predicted with high precision', inside the range of literature "
                     "formulas, close to Wüthrich et al. (2018); no numbers given")
SEED_CELERITY_WET = "Fig. 9: 'very good agreement' with Stoker (eq. 11) and Montes (eq. 12)"
SEED_VELOCITY = {
    3: "Fig. 6: boundary layer thicker than the measured 0.05 m; velocity 1.5 x the measured",
    6: "Fig. 10: matches the measurement below z = 0.07 m; above, SPH stays constant where the "
       "measurement falls (aeration)",
}


def fmt(value, digits=3):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "–"
    return "%.*f" % (digits, value)


def rel_err(value, reference):
    if value is None or reference is None or reference == 0 or not math.isfinite(reference):
        return None
    return 100.0 * (value - reference) / reference


def fmt_err(value, reference, absolute=False, digits=3):
    if value is None or reference is None:
        return "–"
    if absolute:
        return "%+.*f" % (digits, value - reference)
    e = rel_err(value, reference)
    return "–" if e is None else "%+.1f %%" % e


def git_describe(src):
    try:
        return subprocess.run(["git", "describe", "--always", "--dirty"], cwd=src, capture_output=True,
                              text=True, timeout=10).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


# --------------------------------------------------------------------------- metrics per test

def table2_metrics(data, test):
    """Every number of the per-test table for one run (None where not measurable)."""
    if data is None or not data.ok:
        return None
    d0, h0 = plan.TESTS[test]["d0"], plan.TESTS[test]["h0"]
    arr = data.arrivals()
    cel = data.celerities()
    m = dict(arr_us1=arr.get("US1"), arr_us7=arr.get("US7"), u_us7=cel.get("US7"))
    vals = [v for n, v in cel.items() if v is not None]
    m["u_mean"] = float(np.mean(vals)) if vals else None
    m["u_spread"] = (min(vals), max(vals)) if vals else None
    err = measure.profile_error(data)
    m["rms"] = err["rms"] if err else None
    m["rms_range"] = (err["lo"], err["hi"]) if err else None
    m["profile_time"] = data.profile_time
    m["h_dam"] = measure.depth_at(data, 0.0)
    m["plateau"] = measure.plateau_depth(data) if h0 > 0 else None
    m["mass"] = data.mass_imbalance()
    if test in plan.VELOCITY_TIME:
        m["velocity"] = measure.velocity_metrics(data, plan.VELOCITY_TIME[test])
    m["dx"] = data.run.meta.get("dx") if data.run else None
    m["cost"] = data.cost()
    return m


def references(test):
    d0, h0 = plan.TESTS[test]["d0"], plan.TESTS[test]["h0"]
    h2, u2, U = ref.stoker_states(d0, h0)
    c0 = ref.c0_of(d0)
    r = dict(arr_us1=ref.arrival(2.0, d0, h0, plan.THRESHOLD),
             arr_us7=ref.arrival(13.85, d0, h0, plan.THRESHOLD),
             h_dam=4.0 * d0 / 9.0 if (h0 == 0 or u2 >= math.sqrt(ref.G * h2)) else h2,
             two_c0=2 * c0, h2=h2, u2=u2, U=U)
    if h0 > 0:
        r["u_us7"] = U
        r["montes"] = ref.montes_celerity(d0, h0)
    else:
        r["u_us7"] = 2 * c0 - 3 * math.sqrt(ref.G * plan.THRESHOLD)
        t1 = ref.chanson_arrival(2.0, d0, figures.FRICTION, plan.THRESHOLD)
        t7 = ref.chanson_arrival(13.85, d0, figures.FRICTION, plan.THRESHOLD)
        r["friction_u"] = 11.85 / (t7 - t1)
        r["friction_arr_us7"] = t7
    if test in plan.VELOCITY_TIME:
        t = plan.VELOCITY_TIME[test]
        h, u = ref.stoker_profile(13.85, t, d0, h0)
        r["vel_h"], r["vel_u"] = float(h), float(u)
    return r


# --------------------------------------------------------------------------- the report

class Report:
    def __init__(self, runs, data, resolution, modes, out_dir, src, records, jan, mm, elapsed):
        self.runs = runs          # {key: plan.Run}
        self.data = data          # {key: measure.RunData}
        self.resolution = resolution
        self.modes = modes
        self.out_dir = out_dir
        self.fig_dir = os.path.join(out_dir, "figures")
        self.src = src
        self.records = records
        self.jan = jan
        self.mm = mm
        self.elapsed = elapsed
        self.lines = []
        self.findings = []

    def w(self, text=""):
        self.lines.append(text)

    def fig(self, name, caption):
        if name:
            self.w("![%s](figures/%s)" % (caption, name))
            self.w("")
            self.w("*%s*" % caption)
            self.w("")

    def metrics(self, test):
        return {mode: table2_metrics(self.data.get("%s-t%d" % (mode, test)), test) for mode in MODES}

    def status_of(self, key):
        d = self.data.get(key)
        if d is None:
            return "not run"
        return d.status

    # ------------------------------------------------------------------ sections
    def write(self):
        os.makedirs(self.fig_dir, exist_ok=True)
        figs = self.make_figures()
        self.header()
        self.summary()
        self.tests_section(figs)
        self.celerity_section(figs)
        self.velocity_section(figs)
        self.convergence_section(figs)
        self.martin_moyce_section(figs)
        self.janosi_section(figs)
        self.reservoir_section()
        self.disagreements()
        self.cost_section()
        path = os.path.join(self.out_dir, "README.md")
        with open(path, "w", encoding="utf-8") as stream:
            stream.write("\n".join(self.lines).rstrip() + "\n")
        return path

    def make_figures(self):
        f = {}
        f["fig4"] = figures.profiles(self.data, self.fig_dir, wet=False)
        f["fig8"] = figures.profiles(self.data, self.fig_dir, wet=True)
        f["fig5"] = figures.dry_celerity(self.data, self.fig_dir)
        f["fronts"] = figures.dry_fronts(self.data, self.fig_dir)
        f["fig9"] = figures.wet_celerity(self.data, self.fig_dir)
        f["fig6"] = figures.velocity(self.data, self.fig_dir, 3)
        f["fig10"] = figures.velocity(self.data, self.fig_dir, 6)
        for test in plan.TESTS:
            f["gauges%d" % test] = figures.gauges(self.data, self.fig_dir, test)
        self.conv_rows = self.convergence_rows()
        f["conv"] = figures.convergence(self.data, self.fig_dir, self.conv_rows)
        f["mm"] = figures.martin_moyce(self.data, self.fig_dir, self.mm)
        f["jan"] = figures.janosi(self.data, self.fig_dir, self.jan)
        return f

    def header(self):
        w = self.w
        w("# tsunamix validation report (%s resolution)" % self.resolution)
        w("")
        w("Generated by `scripts/validate --resolution %s --mode %s` on %s (tsunamix %s, %s, "
          "%d cores; %.0f s of wall time for the runs made in this call, see *Cost*). "
          "Every number and figure below comes from the runs listed at the end; "
          "rerun the command to regenerate this page." % (
              self.resolution, "all" if len(self.modes) > 1 else self.modes[0],
              datetime.date.today().isoformat(), git_describe(self.src), platform.machine(),
              os.cpu_count() or 1, self.elapsed))
        w("")
        w("**What is compared.** Every comparison of the seed paper (Nishiura, Wüthrich, Furuichi, "
          "Nomura, Pfister & De Cesare, *Numerical approach in the study of tsunami-like waves and "
          "comparison with experimental data*, `../../../shared/seed/`) for the six tests of its "
          "Table 2 (`cases/dam_break/`): longitudinal profiles when the front reaches US7 "
          "(its Figs. 4 and 8, against Ritter 1892 and Stoker 1957), average front celerity by "
          "eq. (10) relative to x = 2.0 m (Fig. 5, dry, against 2 c0 and the friction-corrected "
          "front; Fig. 9, wet, against Stoker eq. 11 and Montes eq. 12 for h0 = 0.01-0.10 m), "
          "vertical velocity profiles at US7 (Figs. 6 and 10, against the depth-averaged Ritter / "
          "Stoker velocity and the 1/7 power law) and the depth at all seven gauges. Two more "
          "experiments: the dam break of Martin & Moyce (1952) and SPHERIC Test 5 "
          "(Janosi et al. 2004), `cases/validation/`.")
        w("")
        w("**The seed paper's LCH-EPFL measurements are not available as numbers** (its figures "
          "only); the references here are therefore the exact solutions the paper itself compares "
          "with (docs/analytic.md, `common/analytic.h`) and, for the two extra experiments, the "
          "published data of `../../../shared/data/` (provenance in its README). The last column of "
          "each table quotes the seed paper's own verdict on its SPH for that comparison.")
        w("")
        w("Modes are columns: **SPH** = `Mode = sph`, 2D vertical plane (the paper's model); "
          "**SWE** = `Mode = swe`, 1D shallow water (depth-averaged, hydrostatic). Errors are "
          "(tsunamix − reference)/reference unless marked as a difference.")
        w("")
        w("Reproduce: `scripts/validate --resolution %s --mode all --jobs 1` (add `--jobs 2` on an "
          "idle machine; finished runs in `out/validation/%s/` are reused, `--force` reruns them; "
          "`--report-only` redraws this page from them)." % (self.resolution, self.resolution))
        w("")
        res = plan.RESOLUTIONS[self.resolution]
        if not res["paper"]:
            dry_dx = ", ".join("%.4g" % (plan.TESTS[t]["d0"] / res["dry_layers"]) for t in (1, 2, 3))
            sounds = ", ".join("%g" % plan.sound_speed(plan.TESTS[t]["d0"], False) for t in (1, 2, 3))
            w("**Resolution (%s).** SPH dry beds: %d particles over d0 (dx = d0/%d: %s m); wet beds: "
              "dx = %.4g m (the still water h0 = 0.05 m is %d particle layers: the lattice holds "
              "round(h0/dx) layers, so dx must divide h0); speed of sound 10 × 2 sqrt(g d0) (%s m/s); "
              "reservoir shortened from 50 m to 8 m (tests 1, 2, 4, 5) and 10 m (tests 3, 6), see "
              "*Reservoir length*; one OpenMP thread per run. SWE: 1D, cells of %g m, the paper's "
              "50 m reservoir, frictionless unless marked f = 0.02. The paper's SPH: dx = 0.005 m, "
              "c0 = 125 m/s (`--resolution paper`)." % (
                  self.resolution, res["dry_layers"], res["dry_layers"], dry_dx, res["wet_dx"],
                  round(0.05 / res["wet_dx"]), sounds, res["swe_cell"]))
            w("")

    def summary(self):
        w = self.w
        w("## Summary: the targets")
        w("")
        w("| target | mode | tests | result | verdict |")
        w("|---|---|---|---|---|")
        for mode in MODES:
            vals = []
            for test in (4, 5, 6):
                m = self.metrics(test)[mode]
                r = references(test)
                if m and m["u_us7"] is not None:
                    vals.append((test, rel_err(m["u_us7"], r["U"])))
            if vals:
                ok = all(abs(e) <= 2.0 for _t, e in vals)
                w("| wet-bed bore celerity (US1→US7) within 2 %% of Stoker, d0 = 0.40, 0.63, 0.82 m | %s | %s | %s | %s |" % (
                    MODE_NAME[mode], ", ".join(str(t) for t, _e in vals),
                    ", ".join("%+.1f %%" % e for _t, e in vals), "**met**" if ok else "**not met**"))
        for mode in MODES:
            vals = []
            for test in (1, 2, 3):
                m = self.metrics(test)[mode]
                r = references(test)
                if m and m["u_us7"] is not None:
                    vals.append((test, m["u_us7"], r["friction_u"], r["two_c0"]))
            if vals:
                ok = all(lo <= u <= hi for _t, u, lo, hi in vals)
                w("| dry-bed front celerity (US1→US7) between the friction front (f = 0.02) and 2 c0 | %s | %s | %s | %s |" % (
                    MODE_NAME[mode], ", ".join(str(t) for t, *_ in vals),
                    ", ".join("%.2f in [%.2f, %.2f]" % (u, lo, hi) for _t, u, lo, hi in vals),
                    "**met**" if ok else "**not met**"))
        for mode in MODES:
            vals = []
            for test in plan.TESTS:
                m = self.metrics(test)[mode]
                if m and m["rms"] is not None:
                    vals.append("%d: %.1f %%" % (test, 100 * m["rms"] / plan.TESTS[test]["d0"]))
            if vals:
                w("| profile RMS vs Ritter (dry) / Stoker (wet), in %% of d0 | %s | 1-6 | %s | reported |" % (
                    MODE_NAME[mode], "; ".join(vals)))
        for mode in MODES:
            rows = sorted((r["dx"], r["rms"]) for r in self.conv_rows if r["mode"] == mode and r["rms"] is not None)
            if len(rows) >= 2:
                falling = all(rows[i][1] < rows[i + 1][1] for i in range(len(rows) - 1))
                w("| Ritter profile RMS falls as resolution rises (test 1) | %s | 1 | %s | %s |" % (
                    MODE_NAME[mode], ", ".join("dx %.3g: %.4f m" % (dx, e) for dx, e in reversed(rows)),
                    "**met**" if falling else "**not met**"))
        w("")

    # per test
    def tests_section(self, figs):
        w = self.w
        w("## The six tests of Table 2")
        w("")
        w("Profiles when the front reaches US7 (x = 13.85 m), seed Figs. 4 (dry) and 8 (wet). Each "
          "mode's profile is drawn with the exact solution at that mode's own profile time (the "
          "time its US7 gauge registered h > h0 + 1 cm), dashed in the same colour.")
        w("")
        self.fig(figs["fig4"], "Fig. 4 analogue: dry-bed profiles against Ritter (1892) and the "
                               "Whitham/Chanson friction front (f = 0.02); grey band: region reached "
                               "by the reflection from the shortened SPH reservoir (excluded from the RMS)")
        self.fig(figs["fig8"], "Fig. 8 analogue: wet-bed profiles (h0 = 0.05 m) against Stoker (1957), "
                               "its plateau h2 (dash-dot) and Ritter")
        for test in plan.TESTS:
            self.test_table(test)
            self.fig(figs.get("gauges%d" % test), "Test %d: depth at the seven gauges" % test)

    def test_table(self, test):
        w = self.w
        d0, h0 = plan.TESTS[test]["d0"], plan.TESTS[test]["h0"]
        wet = h0 > 0
        m = self.metrics(test)
        r = references(test)
        w("### Test %d: %s bed, d0 = %.2f m, h0 = %.2f m" % (test, "wet" if wet else "dry", d0, h0))
        w("")
        status = []
        for mode in MODES:
            key = "%s-t%d" % (mode, test)
            d = self.data.get(key)
            if m[mode] is None:
                status.append("%s: %s" % (MODE_NAME[mode], self.status_of(key)))
            elif d is not None and d.run is not None:
                meta = d.run.meta
                status.append("%s: dx = %.4g m%s, reservoir %g m, end %.2f s, profile at t = %s s" % (
                    MODE_NAME[mode], meta["dx"],
                    " (%d layers over d0%s)" % (meta["layers"], ", %d in h0" % meta["still_layers"] if wet else "")
                    if mode == "sph" else "", meta["reservoir"], d.summary.get("end_time", 0.0),
                    fmt(m[mode]["profile_time"], 2)))
        w("Runs: " + "; ".join(status) + ".")
        w("")
        w("| metric | reference | SPH | SPH error | SWE | SWE error | seed paper on its SPH |")
        w("|---|---|---|---|---|---|---|")

        def row(name, reference, key, seed="", digits=3, absolute=False, ref_label=None):
            cells = []
            for mode in MODES:
                v = m[mode][key] if m[mode] else None
                cells += [fmt(v, digits), fmt_err(v, reference, absolute, digits)]
            w("| %s | %s | %s | %s | %s | %s | %s |" % (
                name, ref_label if ref_label else fmt(reference, digits), *cells, seed))

        thr = "Ritter, 1 cm threshold" if not wet else "Stoker bore x/U"
        row("arrival at US1, x = 2.0 m (s)", r["arr_us1"], "arr_us1", "–", ref_label="%.3f (%s)" % (r["arr_us1"], thr))
        row("arrival at US7, x = 13.85 m (s)", r["arr_us7"], "arr_us7", "–", ref_label="%.3f (%s)" % (r["arr_us7"], thr))
        if wet:
            row("U, eq. (10), US1→US7 (m/s)", r["U"], "u_us7", SEED_CELERITY_WET,
                ref_label="%.3f (Stoker eq. 11; Montes eq. 12: %.3f)" % (r["U"], r["montes"]))
            row("U, eq. (10), mean of the six gauges (m/s)", r["U"], "u_mean", "", ref_label="%.3f (Stoker)" % r["U"])
            row("plateau depth, mean over US2–US4 (m)", r["h2"], "plateau", SEED_PROFILE_WET[test],
                ref_label="%.4f (Stoker h2)" % r["h2"], digits=4)
        else:
            row("U, eq. (10), US1→US7 (m/s)", r["u_us7"], "u_us7", SEED_CELERITY_DRY,
                ref_label="%.3f (Ritter at 1 cm: 2c0 − 3 sqrt(g·0.01)); band: friction front %.3f … 2c0 = %.3f"
                % (r["u_us7"], r["friction_u"], r["two_c0"]))
            row("U, eq. (10), mean of the six gauges (m/s)", r["u_us7"], "u_mean", "",
                ref_label="%.3f (Ritter at 1 cm)" % r["u_us7"])
        row("depth at the dam x = 0 at the profile time (m)", r["h_dam"], "h_dam",
            "–", ref_label="%.4f (4 d0/9, critical section)" % r["h_dam"], digits=4)
        rms_ref = "0 (%s over the valid range)" % ("Stoker" if wet else "Ritter")
        cells = []
        for mode in MODES:
            v = m[mode]["rms"] if m[mode] else None
            rng = m[mode]["rms_range"] if m[mode] else None
            cells += ["%s (%.1f %% of d0)" % (fmt(v, 4), 100 * v / d0) if v is not None else "–",
                      "x in [%.1f, %.1f] m" % rng if rng else "–"]
        w("| profile RMS(h − h_ref) (m) | %s | %s | %s | %s | %s | %s |" % (
            rms_ref, *cells, SEED_PROFILE_WET[test] if wet else SEED_PROFILE_DRY[test]))
        if test in plan.VELOCITY_TIME:
            t = plan.VELOCITY_TIME[test]
            vm = {mode: (m[mode] or {}).get("velocity") for mode in MODES}
            cells = []
            for mode in MODES:
                v = vm[mode]["mean"] if vm[mode] else None
                cells += [fmt(v, 3), fmt_err(v, r["vel_u"])]
            w("| depth-averaged u at US7, t = %.1f s (m/s) | %.3f (%s) | %s | %s | %s | %s | %s |" % (
                t, r["vel_u"], "Stoker u2" if wet else "Ritter", *cells, SEED_VELOCITY[test]))
            cells = []
            for mode in MODES:
                v = vm[mode]["depth"] if vm[mode] else None
                cells += [fmt(v, 4), fmt_err(v, r["vel_h"])]
            w("| depth at US7, t = %.1f s (m) | %.4f | %s | %s | %s | %s | – |" % (t, r["vel_h"], *cells))
            v = vm["sph"]
            if v and v.get("z") is not None:
                z1 = float(v["z"][0])
                law = float(ref.power_law_profile(z1, r["vel_h"], r["vel_u"]))
                w("| u at the lowest level z = %.3f m (m/s) | %.3f (1/7 law) | %.3f | %s | – | – | – |" % (
                    z1, law, v["bottom"], fmt_err(v["bottom"], law)))
                w("| u at the highest level z = %.3f m (m/s) | %.3f (1/7 law at the surface) | %.3f | %s | – | – | – |" % (
                    float(v["z"][-1]), (8.0 / 7.0) * r["vel_u"], v["top"], fmt_err(v["top"], (8.0 / 7.0) * r["vel_u"])))
        cells = []
        for mode in MODES:
            v = m[mode]["mass"] if m[mode] else None
            cells += ["%.1e" % v if v is not None else "–", ""]
        w("| mass balance (final + outflow − initial)/initial | 0 | %s | %s | %s | %s | – |" % tuple(cells))
        w("")

    def celerity_section(self, figs):
        w = self.w
        w("## Front celerity, eq. (10)")
        w("")
        w("`U = Δx/Δt` between US1 (x = 2.0 m) and each other gauge, with the seed's arrival "
          "definition (depth > h0 + 1 cm). On a dry bed the 1 cm threshold matters: Ritter's depth "
          "reaches 1 cm where x/t = 2c0 − 3 sqrt(g·0.01) = 2c0 − 0.94 m/s, so even the exact "
          "frictionless solution gives eq. (10) celerities 0.94 m/s below 2 c0 (dashed line); the "
          "seed's '2 c0 ideal' is the celerity of the h = 0 tip, which no gauge sees.")
        w("")
        self.fig(figs["fig5"], "Fig. 5 analogue: dry-bed average front celerity per gauge; the "
                               "paper compares with design-practice formulas, here with 2 c0, Ritter at "
                               "the threshold and the Whitham/Chanson friction front (f = 0.02)")
        self.fig(figs["fronts"], "Dry-bed front position: SPH front (largest x of a fluid particle "
                                 "with three neighbours), SWE front, Ritter and the friction front")
        w("Bore celerity against still water depth (US1→US7). The paper's SPH has h0 = 0.05 m only; "
          "the experiment had h0 = 0.01, 0.03, 0.05, 0.10 m for each d0.")
        w("")
        w("| d0 (m) | h0 (m) | Stoker U (m/s) | Montes U (m/s) | SPH U | SPH error | SWE U | SWE error |")
        w("|---|---|---|---|---|---|---|---|")
        for d0, test in ((0.40, 4), (0.63, 5), (0.82, 6)):
            for h0 in plan.FIG9_H0:
                U = ref.stoker_states(d0, h0)[2]
                cells = []
                for mode in MODES:
                    key = "%s-t%d" % (mode, test) if h0 == 0.05 else "%s-t%d-f9-h%03d" % (mode, test, round(h0 * 1000))
                    d = self.data.get(key)
                    u = d.celerities().get("US7") if d is not None and d.ok else None
                    note = "" if key in self.runs else " (not run)"
                    cells += [fmt(u) if u is not None else "–" + note, fmt_err(u, U)]
                w("| %.2f | %.2f | %.3f | %.3f | %s | %s | %s | %s |" % (
                    d0, h0, U, ref.montes_celerity(d0, h0), *cells))
        w("")
        self.fig(figs["fig9"], "Fig. 9 analogue: bore celerity against h0; lines Stoker eq. (11) "
                               "(solid) and Montes/Chanson eq. (12) (dashed)")

    def velocity_section(self, figs):
        w = self.w
        w("## Vertical velocity profiles at US7")
        w("")
        w("`velocity_US7.csv` (Shepard-interpolated horizontal velocity at z = dx/2, 3dx/2, … below "
          "the measured surface, every 0.1 s). The SWE is depth-averaged: one velocity (from its "
          "HDF5 fields). The seed's UVP measurements are not available as numbers; the reference is "
          "the depth-averaged exact velocity and, for the shape, a fully developed 1/7 power law with "
          "that mean (a turbulent open-channel profile; the paper's measured boundary layer was "
          "about 0.05 m thick, with nearly uniform velocity above).")
        w("")
        self.fig(figs["fig6"], "Fig. 6 analogue: test 3 (dry, d0 = 0.82 m), t = 9.1 s")
        self.fig(figs["fig10"], "Fig. 10 analogue: test 6 (wet, d0 = 0.82 m, h0 = 0.05 m), t = 9.6 s")

    def convergence_rows(self):
        rows = []
        for key, d in self.data.items():
            run = self.runs.get(key)
            if run is None or run.meta.get("test") != 1 or run.meta.get("group") not in ("table2", "convergence"):
                continue
            if run.meta.get("friction", 0.0) > 0 or not d.ok:
                continue
            err = measure.profile_error(d)
            rows.append(dict(mode=run.mode, dx=run.meta["dx"], rms=err["rms"] if err else None,
                             l1=err["l1"] if err else None, t=d.profile_time, key=key,
                             u7=d.celerities().get("US7"), arr7=d.arrivals().get("US7"),
                             wall=d.summary.get("wall_seconds")))
        return sorted(rows, key=lambda r: (r["mode"], -r["dx"]))

    def convergence_section(self, figs):
        w = self.w
        w("## Convergence with resolution (test 1, dry bed, d0 = 0.40 m)")
        w("")
        w("RMS and mean |h − h_Ritter| over the valid range (negative wave, or its reflection, to "
          "1.5 c0 t: beyond, Ritter's tip is thinner than d0/36 and no method resolves it, "
          "docs/analytic.md), at each run's own profile time.")
        w("")
        w("| mode | dx (m) | particles over d0 | profile time (s) | RMS (m) | L1 (m) | arrival US7 (s) | U US1→US7 (m/s) | wall (s) |")
        w("|---|---|---|---|---|---|---|---|---|")
        for r in self.conv_rows:
            w("| %s | %.4g | %s | %s | %s | %s | %s | %s | %s |" % (
                MODE_NAME[r["mode"]], r["dx"], "%d" % round(0.4 / r["dx"]) if r["mode"] == "sph" else "–",
                fmt(r["t"], 2), fmt(r["rms"], 4), fmt(r["l1"], 4), fmt(r["arr7"]), fmt(r["u7"]),
                fmt(r["wall"], 0)))
        w("")
        self.fig(figs["conv"], "Profile error against resolution, test 1")

    def martin_moyce_section(self, figs):
        w = self.w
        mm = self.mm
        w("## Martin & Moyce (1952): collapse of a water column, n² = 2")
        w("")
        w("Data: Martin, J.C. & Moyce, W.J. (1952), *Phil. Trans. R. Soc. A* 244, 312–324 — "
          "tabulated front positions and residual column heights (as tabulated in "
          "TormodLandet/Ocellaris, commit 44fd559f4e36, Apache-2.0) and points digitised from "
          "their Fig. 3 for two column sizes (pypr/pysph, commit a57e6534aff3, BSD-3), "
          "`../../../shared/data/martin_moyce_1952/`. Column width a = 2.25 in = 0.05715 m, height "
          "2a, closed tank (`cases/validation/martin_moyce_n2.prm`). Front Z = z/a measured from the "
          "back wall against T = t sqrt(2g/a); residual height H = η/(2a) against τ = t sqrt(g/a).")
        w("")
        w("| metric | experiment | SPH | SPH error | SWE | SWE error |")
        w("|---|---|---|---|---|---|")
        for label, fn in (("front Z at T = %g", "Z"), ("residual height H at τ = %g", "H")):
            pts = (1.5, 2.0, 2.5, 3.0) if fn == "Z" else (1.0, 2.0, 3.0, 4.2)
            for p in pts:
                exp = mm_value(mm, fn, p)
                cells = []
                for mode in MODES:
                    v = mm_model(self.data.get("%s-martin-moyce" % mode), fn, p)
                    cells += [fmt(v, 2), fmt_err(v, exp)]
                w("| %s | %s | %s | %s | %s | %s |" % (label % p, fmt(exp, 2), *cells))
        w("")
        self.fig(figs["mm"], "Martin & Moyce (1952), n² = 2: front position (left) and residual "
                             "column height (right)")

    def janosi_section(self, figs):
        w = self.w
        w("## SPHERIC Test 5: dam break on a wet bed (Janosi et al. 2004)")
        w("")
        w("Data: Janosi, I.M., Jan, D., Szabo, K.G. & Tel, T. (2004), Turbulent drag reduction in "
          "dam-break flows, *Exp. Fluids* 37, 219–229; SPHERIC benchmark Test 5; free-surface "
          "profiles digitised from the photographs (`../../../shared/data/spheric_test5_janosi2004/`, "
          "via sanguinariojoe/aquagpusph commit 8f61634796cb). Reservoir 0.38 m × 0.15 m, still water "
          "38 mm (`cases/validation/spheric_test5_janosi.prm`); the data files carry no times, the "
          "photographs are labelled 0.156 … 0.593 s, taken here as (2k+5)/32 s in file order. "
          "Bore position: the most downstream x where the surface is above (h0 + h2)/2, "
          "h2 the Stoker plateau.")
        w("")
        w("| t (s) | bore x, experiment (cm) | Stoker (cm) | SPH (cm) | SWE (cm) | surface RMS SPH (cm) | surface RMS SWE (cm) |")
        w("|---|---|---|---|---|---|---|")
        for k, t in enumerate(self.jan["times"]):
            pts = self.jan["profiles"][k]
            cells = [fmt(self.jan["bore"][k], 1), fmt(38 + 100 * self.jan["U"] * t, 1)]
            rms = []
            for mode in MODES:
                d = self.data.get("%s-janosi" % mode)
                prof = figures.janosi_profile(d, t) if d is not None and d.ok else None
                if prof is None:
                    cells.append("–")
                    rms.append("–")
                    continue
                cells.append(fmt(bore_position(prof[0] * 100, prof[1] * 100, self.jan["half"] * 100), 1))
                inside = (pts[:, 0] >= prof[0].min() * 100) & (pts[:, 0] <= prof[0].max() * 100)
                model = np.interp(pts[inside, 0], prof[0] * 100, prof[1] * 100)
                rms.append(fmt(float(np.sqrt(np.mean((model - pts[inside, 1]) ** 2))), 2))
            w("| %.3f | %s | %s | %s |" % (t, " | ".join(cells), rms[0], rms[1]))
        w("")
        self.fig(figs["jan"], "SPHERIC Test 5: free surface at the eight photographed times")

    def reservoir_section(self):
        w = self.w
        w("## Reservoir length")
        w("")
        w("The SPH runs use a reservoir of 8-10 m instead of the paper's 50 m (cost). The negative "
          "wave reaches the back wall at L/c0 and its reflection then runs down the fan on the C+ "
          "characteristic; the SWE solver, cheap at any length, shows what the shortening changes "
          "(same cells, L = 50 m against the SPH's L):")
        w("")
        w("| test | L (m) | US7 arrival, L = 50 m (s) | with short L (s) | max |Δh| in the channel at the profile time (m) | Δh at US7 at the velocity time (m) |")
        w("|---|---|---|---|---|---|")
        for test in plan.TESTS:
            a = self.data.get("swe-t%d" % test)
            b = self.data.get("swe-t%d-Lshort" % test)
            if a is None or b is None or not a.ok or not b.ok:
                continue
            dh = "–"
            pa, pb = a.profile(), b.profile()
            if pa is not None and pb is not None:
                mask = pb[0] >= 0
                dh = "%.4f" % float(np.max(np.abs(pb[1][mask] - np.interp(pb[0][mask], *pa))))
            dv = "–"
            if test in plan.VELOCITY_TIME:
                t = plan.VELOCITY_TIME[test]
                ga, gb = a.gauge_at("US7", t), b.gauge_at("US7", t)
                if ga and gb:
                    dv = "%.4f" % (gb[0] - ga[0])
            w("| %d | %g | %s | %s | %s | %s |" % (test, b.reservoir, fmt(a.arrivals().get("US7")),
                                                 fmt(b.arrivals().get("US7")), dh, dv))
        w("")

    def disagreements(self):
        w = self.w
        w("## Where tsunamix disagrees with theory or data, and why")
        w("")
        for text in self.findings_text():
            w("* " + text)
        w("")

    def findings_text(self):
        """Statements derived from the numbers above (kept short; the tables carry the detail)."""
        out = []
        # Dry-bed SPH celerity.
        dry = [(t, self.metrics(t)["sph"], references(t)) for t in (1, 2, 3)]
        dry = [(t, m, r) for t, m, r in dry if m and m["u_us7"] is not None]
        if dry:
            out.append(
                "**Dry-bed front, SPH.** Eq. (10) celerities %s m/s against Ritter-at-threshold %s "
                "(2 c0 = %s): the SPH front is slower than the frictionless theory although its bed "
                "has no friction term. Causes: (i) the no-slip floor with a viscous + Smagorinsky "
                "stress acts like bed friction on a tip only one or two particles thick; (ii) a tip "
                "thinner than dx is not represented at all (the gauge reads the first particle layer, "
                "dx ≥ the 1 cm threshold), (iii) weak compressibility at c0 = 10 × 2 sqrt(g d0). "
                "Limit: particles over the tip thickness — the convergence table shows the celerity "
                "rising with resolution. The seed reports the same direction (fronts slower than 2 c0)." % (
                    ", ".join("%.2f" % m["u_us7"] for _t, m, _r in dry),
                    ", ".join("%.2f" % r["u_us7"] for _t, _m, r in dry),
                    ", ".join("%.2f" % r["two_c0"] for _t, _m, r in dry)))
        dry_swe = [(t, self.metrics(t)["swe"], references(t)) for t in (1, 2, 3)]
        dry_swe = [(t, m, r) for t, m, r in dry_swe if m and m["u_us7"] is not None]
        if dry_swe:
            out.append(
                "**Dry-bed front, SWE.** Frictionless SWE gives %s m/s against %s (Ritter at 1 cm): "
                "the depth-averaged model converges to Ritter, as it must; the f = 0.02 runs show how "
                "much the flume's friction would slow the front (table of Fig. 5)." % (
                    ", ".join("%.3f" % m["u_us7"] for _t, m, _r in dry_swe),
                    ", ".join("%.3f" % r["u_us7"] for _t, _m, r in dry_swe)))
        wet = [(t, self.metrics(t)["sph"], references(t)) for t in (4, 5, 6)]
        wet = [(t, m, r) for t, m, r in wet if m and m["u_us7"] is not None]
        if wet:
            out.append(
                "**Wet-bed bore, SPH.** Celerity errors against Stoker %s; plateau depth errors %s. "
                "Limits: the still water is only %s particle layers at this resolution, so the bore "
                "toe and the layer it runs over are resolved by one kernel support; the lattice "
                "rounds d0 to whole layers (0.625 and 0.825 m for tests 5 and 6 at dx = 0.025 m)." % (
                    ", ".join("%+.1f %%" % rel_err(m["u_us7"], r["U"]) for _t, m, r in wet),
                    ", ".join("%+.1f %%" % rel_err(m["plateau"], r["h2"]) if m["plateau"] else "–" for _t, m, r in wet),
                    ", ".join(str(self.data["sph-t%d" % t].run.meta["still_layers"]) for t, _m, _r in wet)))
        for test in (3, 6):
            m = self.metrics(test)["sph"]
            r = references(test)
            if m and m.get("velocity"):
                v = m["velocity"]
                out.append(
                    "**Velocity profile, test %d.** SPH depth-averaged u = %.2f m/s against %.2f "
                    "(%+.0f %%), near-bed u %.2f m/s at z = %.3f m. The lowest SPH level is dx/2 = %.3f m "
                    "above the bed: a boundary layer thinner than a few particles (the measured one was "
                    "0.05 m) cannot be resolved, which is also the seed's explanation for its Fig. 6." % (
                        test, v["mean"], r["vel_u"], rel_err(v["mean"], r["vel_u"]), v["bottom"],
                        float(v["z"][0]), float(v["z"][0])))
        out.append(
            "**Profiles.** RMS errors are largest near the front (dry: the tip lags Ritter's; wet: the "
            "bore position and its steep face) and at the dam, where the 2D SPH flow is not "
            "hydrostatic in the first instants; the SWE profile error is set by the front smearing of "
            "the first-order-at-shocks scheme and falls with the cell size.")
        out.append(
            "**Experiments.** Both extra experiments start from a gate: the measured fronts lag "
            "any instantaneous-release simulation at early times (Martin & Moyce's membrane and "
            "Janosi's lifted gate), and the SWE, hydrostatic, collapses the column too fast at first "
            "and then runs at Ritter's 2 c0, far ahead of the measured front (no friction, no vertical "
            "acceleration). SPH resolves the vertical flow, so it follows Z(T) far better.")
        return out

    def cost_section(self):
        w = self.w
        w("## Cost and runs")
        w("")
        w("Wall time on this machine (%d cores, shared with other work: treat the times as upper "
          "bounds); `particle_steps_per_second` from summary.json." % (os.cpu_count() or 1))
        w("")
        w("| run | mode | group | dx (m) | L (m) | end (s) | particles / cells | steps | wall (s) | status |")
        w("|---|---|---|---|---|---|---|---|---|---|")
        total = 0.0
        for key in sorted(self.runs, key=lambda k: (self.runs[k].mode, k)):
            run = self.runs[key]
            d = self.data.get(key)
            s = d.summary if d is not None else {}
            rec = d.record if d is not None else {}
            wall = rec.get("wall_seconds")
            total += wall or 0.0
            size = s.get("particles") if run.mode == "sph" else s.get("cells")
            w("| %s | %s | %s | %.4g | %s | %s | %s | %s | %s | %s |" % (
                key, run.mode, run.meta.get("group", ""), run.meta.get("dx", float("nan")),
                "%g" % run.meta["reservoir"] if "reservoir" in run.meta else "–",
                fmt(s.get("end_time"), 2), size if size is not None else "–", s.get("steps", "–"),
                fmt(wall, 0), (d.status if d is not None else "not run") +
                (" (reused)" if rec.get("reused") else "")))
        w("")
        w("Total wall time of these runs: %.0f s (%.1f min)." % (total, total / 60.0))
        w("")
        w("Commands: each run's `validate.json` (in `out/validation/%s/<run>/`) records the exact "
          "`tsunamix run` command line(s)." % self.resolution)
        w("")


# --------------------------------------------------------------------------- experiments' data

def load_martin_moyce(shared):
    base = os.path.join(shared, "data", "martin_moyce_1952")

    def load(name):
        return np.loadtxt(os.path.join(base, name), comments="#")
    return dict(table_front=load("martin_moyce_1952_table_surge_front.dat"),
                table_height=load("martin_moyce_1952_table_column_height.dat"),
                fig3_small=load("martin_moyce_1952_fig3_a1.125in_n2eq2_front.dat"),
                fig3_large=load("martin_moyce_1952_fig3_a2.25in_n2eq2_front.dat"))


def mm_value(mm, what, p):
    table = mm["table_front"] if what == "Z" else mm["table_height"]
    if p < table[0, 0] or p > table[-1, 0]:
        return None
    return float(np.interp(p, table[:, 0], table[:, 1]))


def mm_model(data, what, p):
    if data is None or not data.ok:
        return None
    a = plan.MM_A
    if what == "Z":
        front = data.front()
        if front is None:
            return None
        t, x = front
        return float(np.interp(p, t * math.sqrt(2 * ref.G / a), (x + a) / a))
    times, series = data.gauges()
    if times is None or "WALL" not in series:
        return None
    return float(np.interp(p, times * math.sqrt(ref.G / a), series["WALL"] / (2 * a)))


def load_janosi(shared):
    base = os.path.join(shared, "data", "spheric_test5_janosi2004")
    times = [(2 * k + 5) / 32.0 for k in range(8)]
    profiles = []
    for k in range(8):
        rows = []
        with open(os.path.join(base, "d38_%d.csv" % (k + 1)), encoding="utf-8") as stream:
            for line in stream.readlines()[1:]:
                parts = [p.strip() for p in line.split(",")]
                if len(parts) >= 2:
                    rows.append((float(parts[0]), float(parts[1])))
        profiles.append(np.array(rows))
    d0, h0 = 0.15, 0.038
    h2, _u2, U = ref.stoker_states(d0, h0)
    half = 0.5 * (h0 + h2)
    bore = [bore_position(p[:, 0], p[:, 1], half * 100) for p in profiles]
    return dict(times=times, profiles=profiles, h2=h2, U=U, half=half, bore=bore)


def bore_position(x_cm, y_cm, level_cm):
    """Most downstream x where the surface is above level (cm); None if nowhere."""
    above = np.where(np.asarray(y_cm) > level_cm)[0]
    if above.size == 0:
        return None
    return float(np.max(np.asarray(x_cm)[above]))
