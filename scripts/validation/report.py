"""Writes docs/validation/README.md: tables (metric, reference, tsunamix per mode, error,
the seed paper's verdict on its own SPH) and the figures."""

import datetime
import math
import os
import platform
import re
import subprocess

import numpy as np

from . import figures
from . import gci
from . import measure
from . import plan
from . import reference as ref

MODES = ("sph", "swe")
MODE_NAME = {"sph": "SPH (2D)", "swe": "SWE (1D)", "coupled": "coupled (2D SPH + 1D SWE)",
             "sph-loglaw": "SPH (2D), log-law wall"}
# SPHERIC Test 2: the centred moving average applied to run and record alike (s)
SPHERIC_FILTER = 0.01
# the series of the convergence section: SPH (no-slip), SWE, SPH with the log-law wall
CONV_MODES = ("sph", "swe", "sph-loglaw")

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


def gci_cells(g, exact, reading):
    """Cells of a GCI table row from gci.gci's result `g`: (observed order, phi_ext, GCI,
    verdict, inside) -- inside is None without an observable order. The verdict asks whether
    `exact` lies within the finest run +- (its GCI band + the gauges' reading resolution)."""
    if g["p"] is None:
        return (g["status"], "–", "–",
                "no observable order (%s): uncertainty not estimable" % g["status"], None)
    band = g["band"] + reading
    inside = abs(g["phi1"] - exact) <= band
    verdict = "exact value **%s** %.4g ± %.2g (GCI band + gauge reading %.1g)" % (
        "within" if inside else "outside", g["phi1"], band, reading)
    if not inside:
        verdict += ": the difference (%+.1f %%) is not discretisation error of this series" % (
            rel_err(g["phi1"], exact))
    if g["status"] == "oscillatory":
        verdict += " (oscillatory convergence: indicative)"
    return ("%.2f (%s)" % (g["p"], g["status"]), "%.4g" % g["phi_ext"], "%.1f %%" % (100 * g["gci"]),
            verdict, inside)


def git_describe(src):
    try:
        return subprocess.run(["git", "describe", "--always", "--dirty"], cwd=src, capture_output=True,
                              text=True, timeout=10).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


# Paths whose changes cannot change a run's results: the report's own drawing code, the
# docs, the tests and benchmarks. Everything else (the solver, the cases, the run plan)
# can, so runs of a commit that differs from the tree there are not the tree's runs.
REPORT_ONLY_PATHS = ("docs/", "tests/", "bench/", ".ci/", "README.md", "scripts/test",
                     "scripts/validate", "scripts/validation/")
# ... except this one, which decides how a run is made. The run plan (plan.py) is not in
# it: every run records its spec (mode, case, overrides) and scripts/validate refuses runs
# whose spec is not the plan's, so a plan that adds runs leaves the others valid.
RUN_PATHS = ("scripts/validation/runner.py",)


def _structure_file(base, value):
    """The structure files of a Structures/Files value, relative to the source tree (from a
    case file's relative paths, or a run.prm's absolute ones)."""
    out = []
    for item in value.split(","):
        path = os.path.normpath(os.path.join(base, item.strip())).replace(os.sep, "/")
        out.append(path[path.rfind("meshes/"):] if "meshes/" in path else path)
    return out


def case_matches_runs(src, case, runs_of_case):
    """True if every finished run of `case` recorded (its run.prm) the parameters that the
    tree's case file with the run's overrides gives: the runs read this content, even if the
    file changed (or was added) after the version that made them. `runs_of_case`: [(overrides
    {path: value}, run.prm {path: value})]."""
    if not runs_of_case:
        return False
    try:
        current = ref.plot_run.parse_prm(os.path.join(src, case))
    except OSError:
        return False
    for overrides, recorded in runs_of_case:
        want = dict(current)
        want.update(overrides)
        for key, value in want.items():
            got = recorded.get(key)
            if got is None:
                return False
            if key == "Structures/Files":
                if _structure_file(os.path.dirname(case), value) != _structure_file("", got):
                    return False
            elif str(got).strip() != str(value).strip():
                return False
    return True


def same_solver(src, run_version, head, cases_used=None, case_runs=None):
    """True if the runs of `run_version` are the runs the tree at `head` would make.

    Either the same version, or both committed and every file that differs between them
    is in REPORT_ONLY_PATHS (the report was redrawn after the runs, nothing that runs
    changed). With `cases_used` (the case files the runs read, relative to src), a case
    or mesh under cases/ or meshes/ that none of them is, or names, does not count either
    (a new structure case does not change the dam-break runs); nor does a README there;
    nor does a case file that its runs read as it is now (`case_runs`, case_matches_runs).
    """
    if run_version == head:
        return True
    if run_version.endswith("-dirty") or head.endswith("-dirty") or "?" in run_version:
        return False
    try:
        out = subprocess.run(["git", "diff", "--name-only", run_version, "HEAD"], cwd=src,
                             capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return False
    if out.returncode != 0:
        return False
    changed = [f for f in out.stdout.split() if f]
    texts = []
    for case in cases_used or ():
        try:
            with open(os.path.join(src, case), encoding="utf-8") as stream:
                texts.append(stream.read())
        except OSError:
            texts.append("")

    def unused(f):
        if cases_used is not None and f in cases_used and case_runs is not None:
            return case_matches_runs(src, f, case_runs.get(f))
        if cases_used is None or not f.startswith(("cases/", "meshes/")) or f in cases_used:
            return False
        return f.endswith(".md") or not any(os.path.basename(f) in t for t in texts)
    return all((f.startswith(REPORT_ONLY_PATHS) and f not in RUN_PATHS) or unused(f)
               for f in changed)


HEADLINE_DIR = os.path.join("out", "headline", "coupled_t1_dx5mm")


def load_headline(src, head):
    """The headline coupled run (bench/coupled_headline.py) if it is there, finished, and made
    with the solver of this tree: {"data": RunData or None, "why": why not, "older": the run's
    version when it was made with another solver (shown, and marked so), else None}."""
    directory = os.path.join(src, HEADLINE_DIR)
    if not os.path.isfile(os.path.join(directory, "validate.json")):
        return {"data": None, "why": "not run here", "older": None}
    run = plan.Run("coupled-t1-dx5mm", "coupled", "cases/multiscale/test1_dry_d040.prm", [],
                   dict(test=1, d0=0.4, h0=0.0, dx=0.005, reservoir=50.0, layers=80, still_layers=0,
                        group="headline", cost=0.0))
    data = measure.RunData(directory, run)
    if not data.ok:
        return {"data": None, "why": "the run in %s did not finish (%s)" % (HEADLINE_DIR, data.status),
                "older": None}
    version = data.summary.get("version", "?")
    if version != head and not same_solver(src, version, head, {run.case}):
        # a 2 h run is not redone for every solver change: it is shown, marked as an
        # older version's result (`older`), never as this tree's
        return {"data": data, "why": "", "older": version}
    return {"data": data, "why": "", "older": None}


def interface_excess(data):
    """(x_i, x, h - h_Ritter) of the coupled test-1 run's profile between the interface x_i
    and the dam (the SPH side) at its profile time, or None (no profile, fewer than three
    points)."""
    prof, tp = data.profile(), data.profile_time
    if prof is None or tp is None:
        return None
    x, h = prof
    x_i = data.prm_float("Coupling/Interface position", -1.2)
    near = (x >= x_i) & (x <= 0.0) & np.isfinite(h)
    if near.sum() <= 2:
        return None
    return x_i, x[near], h[near] - ref.stoker_profile(x[near], tp, plan.TESTS[1]["d0"], 0.0)[0]


# --------------------------------------------------------------------------- metrics per test

def table2_metrics(data, test):
    """Every number of the per-test table for one run (None where not measurable)."""
    if data is None or not data.ok:
        return None
    h0 = plan.TESTS[test]["h0"]
    raw_arr = data.arrivals()
    raw_cel = data.celerities()
    arr = data.sustained_arrivals()
    cel = data.sustained_celerities()
    m = dict(arr_us1=arr.get("US1"), arr_us7=arr.get("US7"), u_us7=cel.get("US7"),
             arr_us7_raw=raw_arr.get("US7"), u_us7_raw=raw_cel.get("US7"))
    pos = dict(plan.GAUGES)
    order = [raw_arr.get(n) for n, _x in plan.GAUGES]
    m["non_monotonic"] = [n for (n, _x), t_prev, t in zip(plan.GAUGES[1:], order[:-1], order[1:])
                          if t is not None and t_prev is not None and t < t_prev]
    m["early"] = [n for n in pos if raw_arr.get(n) is not None and arr.get(n) is not None
                  and arr[n] - raw_arr[n] > 0.05]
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
    def __init__(self, runs, data, resolution, modes, out_dir, src, records, jan, mm, elapsed, shared=None):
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
        self.shared = shared      # the shared/ folder with data/ (SPHERIC Test 2's record)
        self.lines = []
        self.findings = []
        self.head = git_describe(src)  # before this report rewrites its own files
        self.headline = load_headline(src, self.head)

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
        self.headline_section(figs)
        self.celerity_section(figs)
        self.velocity_section(figs)
        self.shapes_section(figs)
        self.long_section(figs)
        self.loads_section(figs)
        self.loads_more_section(figs)
        self.spheric_section(figs)
        self.scheme_section()
        self.convergence_section(figs)
        self.sweeps_section()
        self.martin_moyce_section(figs)
        self.janosi_section(figs)
        self.reservoir_section()
        self.disagreements()
        self.missing_section()
        self.regression_section()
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
        self.gci = self.gci_rows()  # the summary and the convergence section both use them
        f["conv"] = figures.convergence(self.data, self.fig_dir, self.conv_rows)
        f["mm"] = figures.martin_moyce(self.data, self.fig_dir, self.mm)
        f["jan"] = figures.janosi(self.data, self.fig_dir, self.jan)
        f["headline"] = figures.coupled_headline(self.data, self.headline["data"], self.fig_dir)
        f["shapes"] = figures.front_shapes(self.data, self.fig_dir)
        f["long"] = figures.long_run(self.data, self.fig_dir)
        f["loads"] = figures.loads(self.data, self.fig_dir)
        f["loads_more"] = figures.loads_more(self.data, self.fig_dir)
        f["spheric"] = figures.spheric(self.fig_dir, self.spheric_results(), SPHERIC_FILTER)
        return f

    def header(self):
        w = self.w
        w("# tsunamix validation report (%s resolution)" % self.resolution)
        w("")
        walls = [d.record.get("wall_seconds") or 0.0 for d in self.data.values() if d.ok]
        versions = sorted({d.summary.get("version", "?") for d in self.data.values() if d.ok})
        head = self.head
        drawn = ("" if versions == [head] else
                 "; this page drawn at %s, which changes only the report's drawing code, docs, "
                 "tests, or case files that the runs read as they are now (scripts/validate "
                 "checks it)" % head)
        w("Generated by `scripts/validate --resolution %s --mode %s` on %s from %d runs "
          "(all made with tsunamix %s%s; %.0f min of wall time in all on this %s machine with %d "
          "cores, shared with other work, see *Cost*). Every number and figure below comes from "
          "those runs; rerun the command to regenerate this page." % (
              self.resolution, "all" if len(self.modes) > 1 else self.modes[0],
              datetime.date.today().isoformat(), len(walls), ", ".join(versions), drawn,
              sum(walls) / 60.0, platform.machine(), os.cpu_count() or 1))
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
        w("Modes are columns: **SPH** = `Mode = sph`, 2D vertical plane, with tsunamix's default "
          "scheme: the seed's equations (Wendland kernel, Tait EOS, laminar + Smagorinsky "
          "viscosity, eqs. 1–7) but a Verlet leapfrog instead of the seed's symplectic Euler, "
          "δ-SPH density diffusion (δ = 0.1) and the lone-particle pressure floor (docs/theory.md "
          "S2), which the seed does not have, and no-slip walls; "
          "*The seed's scheme against tsunamix's* compares with the seed's scheme as printed. "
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
        vals = []
        for test in (1, 2, 3):  # the same target with the wall model (docs/theory.md, Wall model)
            m = table2_metrics(self.data.get("sph-t%d-loglaw" % test), test)
            r = references(test)
            if m and m["u_us7"] is not None:
                vals.append((test, m["u_us7"], r["friction_u"], r["two_c0"]))
        if vals:
            ok = all(lo <= u <= hi for _t, u, lo, hi in vals)
            w("| dry-bed front celerity (US1→US7) between the friction front (f = 0.02) and 2 c0, "
              "log-law wall (k_s = 2 µm) | SPH (2D) | %s | %s | %s |" % (
                  ", ".join(str(t) for t, *_ in vals),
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
        for mode in CONV_MODES:
            rows = sorted((r["dx"], r["rms"]) for r in self.conv_rows if r["mode"] == mode and r["rms"] is not None)
            if len(rows) >= 2:
                falling = all(rows[i][1] < rows[i + 1][1] for i in range(len(rows) - 1))
                w("| Ritter profile RMS falls as resolution rises (test 1) | %s | 1 | %s | %s |" % (
                    MODE_NAME[mode], ", ".join("dx %.3g: %.4f m" % (dx, e) for dx, e in reversed(rows)),
                    "**met**" if falling else "**not met**"))
        for r in self.wet_gci_rows():
            g = r["g"]
            result = ("no observable order (%s)" % g["status"] if g["p"] is None else
                      "%.4g ± %.2g (p = %.2f, %s) against %.4g" % (g["phi1"], r["band"], g["p"],
                                                                 g["status"], r["exact"]))
            verdict = ("uncertainty not estimable" if g["p"] is None else
                       "**within**" if r["inside"] else "**outside**")
            w("| wet bed, d0 = %.2f m on h0 = %.2f m, %s: Stoker within the finest run ± GCI | SPH (2D) | "
              "%d (h0 = %.2f) | %s | %s |" % (plan.TESTS[plan.WET_CONV["test"]]["d0"], plan.WET_CONV["h0"],
                                            r["name"], plan.WET_CONV["test"], plan.WET_CONV["h0"],
                                            result, verdict))
        for g in self.gci:
            if g["status"] == "error norm":
                continue
            if g["p"] is None:
                result, verdict = "no observable order (%s)" % g["status"], "uncertainty not estimable"
            else:
                band = g["band"] + g["reading"]
                inside = abs(g["phi1"] - g["exact"]) <= band
                result = "%.4g ± %.2g (p = %.2f, %s) against %.4g" % (g["phi1"], band, g["p"],
                                                                     g["status"], g["exact"])
                verdict = "**within**" if inside else "**outside**"
            w("| test 1 %s: theory within the finest run ± GCI | %s | 1 | %s | %s |" % (
                g["name"], MODE_NAME[g["mode"]], result, verdict))
        hd = self.headline["data"]
        if hd is not None and hd.ok:
            hours = (hd.summary.get("wall_seconds") or 0.0) / 3600.0
            older = self.headline.get("older")
            w("| test 1 coupled at the seed's 5 mm spacing, 10 s of flow, on this machine in under 3 h "
              "| coupled (2D SPH + 1D SWE) | 1 | %.2f h on %d threads%s | %s |" % (
                  hours, hd.summary.get("threads_per_rank") or 0,
                  " (tsunamix %s, an older solver than this page's)" % older if older else "",
                  ("**met**" if hours < 3.0 else "**not met**") + (" at %s" % older if older else "")))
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
        row("arrival at US7, x = 13.85 m, first crossing (s)", r["arr_us7"], "arr_us7_raw", "–",
            ref_label="%.3f (%s)" % (r["arr_us7"], thr))
        row("arrival at US7, sustained ≥ 0.1 s (s)", r["arr_us7"], "arr_us7", "–",
            ref_label="%.3f (%s)" % (r["arr_us7"], thr))
        if not wet:
            row("arrival at US7 of the friction front, f = 0.02 (s)", r["friction_arr_us7"], "arr_us7", "–",
                ref_label="%.3f (Chanson, 1 cm)" % r["friction_arr_us7"])
        if wet:
            row("U, eq. (10), US1→US7, first crossings (m/s)", r["U"], "u_us7_raw", "",
                ref_label="%.3f (Stoker)" % r["U"])
            row("U, eq. (10), US1→US7, sustained (m/s)", r["U"], "u_us7", SEED_CELERITY_WET,
                ref_label="%.3f (Stoker eq. 11; Montes eq. 12: %.3f)" % (r["U"], r["montes"]))
            row("U, eq. (10), mean of the six gauges (m/s)", r["U"], "u_mean", "", ref_label="%.3f (Stoker)" % r["U"])
            row("plateau depth, mean over US2–US4 (m)", r["h2"], "plateau", SEED_PROFILE_WET[test],
                ref_label="%.4f (Stoker h2)" % r["h2"], digits=4)
        else:
            row("U, eq. (10), US1→US7, first crossings (m/s)", r["u_us7"], "u_us7_raw", "",
                ref_label="%.3f (Ritter at 1 cm)" % r["u_us7"])
            row("U, eq. (10), US1→US7, sustained (m/s)", r["u_us7"], "u_us7", SEED_CELERITY_DRY,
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
        for mode in MODES:
            mm = m[mode]
            if mm and (mm["early"] or mm["non_monotonic"]):
                w("%s: the first crossing of h0 + 1 cm came > 0.05 s before the sustained arrival at %s%s "
                  "— isolated particles ahead of the front (see *Where tsunamix disagrees*)." % (
                      MODE_NAME[mode], ", ".join(mm["early"]) or "–",
                      "; first crossings out of order (earlier downstream) at %s" % ", ".join(mm["non_monotonic"])
                      if mm["non_monotonic"] else ""))
                w("")

    def headline_section(self, figs):
        """Test 1 coupled at the seed's spacing (bench/coupled_headline.py)."""
        w = self.w
        hl = self.headline
        w("## Test 1 coupled at the seed's spacing")
        w("")
        d = hl["data"]
        if d is None or not d.ok:
            w("Not on this page: %s (`/usr/bin/python3 bench/coupled_headline.py` makes the run in "
              "`%s`, about 2 h on 2 cores)." % (hl["why"], HEADLINE_DIR))
            w("")
            return
        s = d.summary
        cpl = s.get("coupling") or {}
        sizes = s.get("sizes") or {}
        tm = cpl.get("time") or {}
        if hl.get("older"):
            page = sorted({x.summary.get("version", "?") for x in self.data.values() if x.ok}) or [self.head]
            inlet = d.prm.get("Coupling/Inlet condition")
            w("**This run is of an older solver (tsunamix %s) than the rest of this page (%s).** It "
              "takes 2 h on this machine and was not redone for the changes since (`git log %s..%s "
              "-- sph swe coupling common`)%s. Its numbers are that version's; `/usr/bin/python3 "
              "bench/coupled_headline.py` redoes it." % (
                  hl["older"], ", ".join(page), hl["older"], page[-1],
                  ", among them the coupled inlet: this run has `Coupling/Inlet condition = %s`, the "
                  "default is now `state` (docs/validation/interface_artefact.md)" % inlet
                  if inlet and inlet != "state" else ""))
            w("")
        w("`Mode = coupled` (`cases/multiscale/test1_dry_d040.prm`): the seed's 50 m reservoir in "
          "the 1D SWE (%g m cells), the 2D SPH from the interface x_i = -1.20 m (3 d0 upstream of "
          "the dam) over the dam and the whole 14 m channel, every gauge inside it; the seed's "
          "particle spacing dx = 5 mm (80 particles over d0), c0 = 40 m/s (the suite's rule; the seed "
          "took 125 m/s), no-slip floor, 10 s of flow. Made with tsunamix %s by "
          "`/usr/bin/python3 bench/coupled_headline.py` in **%.2f h** of wall time on %d OpenMP "
          "threads of this %d-core machine (shared with other work part of the time): %d SPH "
          "sub-steps in %d SWE steps, %s to %s fluid particles and %s wall particles, %.3g "
          "particle-steps/s; counted-once mass imbalance %.1e. The seed needed 12 h on 96 nodes of "
          "the K computer for 40 s at 2 million particles." % (
              d.prm_float("SWE/Cell size", 0.05), s.get("version", "?"),
              (s.get("wall_seconds") or 0.0) / 3600.0, s.get("threads_per_rank") or 0,
              os.cpu_count() or 1, tm.get("sph_substeps") or 0, tm.get("swe_steps") or 0,
              "{:,}".format(sizes.get("particles", 0)), "{:,}".format(sizes.get("particles_final", 0)),
              "{:,}".format(sizes.get("wall_particles", 0)), s.get("particle_steps_per_second") or 0.0,
              (cpl.get("counted_once") or {}).get("relative_imbalance") or 0.0))
        w("")
        m = table2_metrics(d, 1)
        sph = table2_metrics(self.data.get("sph-t1"), 1)
        swe = table2_metrics(self.data.get("swe-t1"), 1)
        r = references(1)
        w("| metric | reference | coupled, dx = 5 mm | coupled error | SPH-only, dx = 2 cm (the suite's) | "
          "SPH-only error |")
        w("|---|---|---|---|---|---|")

        def row(name, reference, key, ref_label, digits=3):
            a = m[key] if m else None
            b = sph[key] if sph else None
            w("| %s | %s | %s | %s | %s | %s |" % (name, ref_label, fmt(a, digits), fmt_err(a, reference, digits=digits),
                                                   fmt(b, digits), fmt_err(b, reference, digits=digits)))

        row("arrival at US1, x = 2.0 m (s)", r["arr_us1"], "arr_us1", "%.3f (Ritter, 1 cm)" % r["arr_us1"])
        row("arrival at US7, first crossing (s)", r["arr_us7"], "arr_us7_raw", "%.3f (Ritter, 1 cm)" % r["arr_us7"])
        row("arrival at US7, sustained ≥ 0.1 s (s)", r["arr_us7"], "arr_us7", "%.3f (Ritter, 1 cm)" % r["arr_us7"])
        row("arrival at US7 of the friction front, f = 0.02 (s)", r["friction_arr_us7"], "arr_us7",
            "%.3f (Chanson, 1 cm)" % r["friction_arr_us7"])
        row("U, eq. (10), US1→US7, sustained (m/s)", r["u_us7"], "u_us7",
            "%.3f (Ritter at 1 cm); band %.3f … %.3f" % (r["u_us7"], r["friction_u"], r["two_c0"]))
        row("U, eq. (10), mean of the six gauges (m/s)", r["u_us7"], "u_mean", "%.3f (Ritter at 1 cm)" % r["u_us7"])
        row("depth at the dam x = 0 at the profile time (m)", r["h_dam"], "h_dam",
            "%.4f (4 d0/9)" % r["h_dam"], digits=4)
        cells = []
        for mm in (m, sph):
            v = mm["rms"] if mm else None
            cells += ["%s (%.1f %% of d0)" % (fmt(v, 4), 100 * v / 0.4) if v is not None else "–",
                      ("t = %s s, x in [%.1f, %.1f] m" % ((fmt(mm["profile_time"], 2),) + mm["rms_range"]))
                      if mm and mm["rms_range"] else "–"]
        w("| profile RMS(h − h_Ritter) (m) | 0 | %s | %s | %s | %s |" % tuple(cells))
        w("")
        if m and sph and m["u_us7"] is not None and sph["u_us7"] is not None:
            inside = r["friction_u"] <= m["u_us7"] <= r["two_c0"]
            text = ("At the seed's spacing the coupled no-slip front runs at %.2f m/s (%s of Ritter's "
                    "%.2f at 1 cm), %s the band between the f = 0.02 friction front (%.2f) and 2 c0 (%.2f); "
                    "the suite's SPH-only run at 2 cm gives %.2f. " % (
                        m["u_us7"], "%+.1f %%" % rel_err(m["u_us7"], r["u_us7"]), r["u_us7"],
                        "inside" if inside else "outside", r["friction_u"], r["two_c0"], sph["u_us7"]))
            if swe and swe["u_us7"] is not None:
                text += "The SWE alone gives %.2f. " % swe["u_us7"]
            text += ("Refining from 2 cm to 5 mm does not bring the no-slip front to Ritter: the floor "
                     "friction of the no-slip wall stays (issue 11; *Where tsunamix disagrees*).")
            w(text)
            w("")
        near = interface_excess(d)
        if near is not None:
            x_i, xn, excess = near
            tp = d.profile_time
            inlet = d.prm.get("Coupling/Inlet condition", "state")
            if inlet != "discharge":
                k = int(np.argmax(np.abs(excess)))
                w("**Across the interface.** With `Coupling/Inlet condition = %s`, between the "
                  "interface x_i = %.2f m and the dam (the SPH side) the profile at t = %.2f s departs "
                  "from Ritter by at most %+.3f m (%+.1f %% of d0), at x = %.2f m; the depth at the dam "
                  "differs from 4 d0/9 by %s. The run of 9af6b35 with the `discharge` inlet stood up to "
                  "0.056 m (14 %% of d0) above Ritter there (docs/validation/interface_artefact.md)." % (
                      inlet, x_i, tp, excess[k], 100 * excess[k] / 0.4, xn[k],
                      fmt_err(m["h_dam"] if m else None, r["h_dam"])))
                w("")
            else:
                k = int(np.argmax(excess))
                w("**An interface artefact at this spacing.** Between the interface x_i = %.2f m and the "
                  "dam the SPH's profile at t = %.2f s stands up to %.3f m (%.0f %% of d0) above Ritter, "
                  "at x = %.2f m, with undulations; the SWE side of x_i follows Ritter, and the depth at "
                  "the dam is %s of 4 d0/9. Its cause (docs/validation/interface_artefact.md): with "
                  "`Coupling/Inlet condition = discharge`, the default when the run was made, the inlet "
                  "buffer's whole-spacing depth followed the SPH's own reading 6 dx inside, where the fluid "
                  "still carried the buffer's depth, and locked while the SWE's depth fell; the 2 cm runs "
                  "show it too (+0.023 m across x_i at 5.5-7 s). `state`, the default since, imposes the "
                  "SWE's depth and discharge and removes it at 2 cm (-0.0003 m); the 5 mm run has not been "
                  "repeated with it." % (
                      x_i, tp, excess[k], 100 * excess[k] / 0.4, xn[k],
                      fmt_err(m["h_dam"] if m else None, r["h_dam"])))
                w("")
        self.fig(figs.get("headline"), "Test 1 coupled at dx = 5 mm: the profile when the front reached "
                                       "US7 (SWE upstream of x_i, SPH downstream) and the depth at US1, US4, US7 "
                                       "against Ritter, the friction front and the suite's coarse SPH-only and SWE runs")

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
                    u = d.sustained_celerities().get("US7") if d is not None and d.ok else None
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

    def shapes_section(self, figs):
        """The front shapes of the seed's Figs. 3 (dry) and 7 (wet), from the shape runs."""
        keys = ["sph-t%d%s" % (test, tag) for tag, test, _extra in plan.SHAPE_RUNS]
        rows = []
        for key in keys:
            d = self.data.get(key)
            if d is None or not d.ok:
                continue
            for t in plan.SHAPE_TIMES:
                shape = measure.front_shape(d, t)
                if shape is not None:
                    rows.append((key, d, shape))
        if not rows:
            return
        w = self.w
        w("## Front shapes (Figs. 3 and 7)")
        w("")
        w("The seed's Figs. 3 and 7 are snapshots of the simulated and the filmed front, dry and "
          "wet (h0 = 0.05 m), judged by eye (\"good agreement\", \"very good agreement\"); the "
          "photographs are not available. Here: the particles near the front at t = %s s, from "
          "runs that are the suite's Table 2 runs with field output, to %g s (`%s`), against the "
          "theory's surface at the same time, and two numbers a reader can hold a photograph "
          "against: the depth at fixed distances behind the front (dry; Ritter's is nearly zero "
          "there, the friction front's is not), and for the bore the width of its face (the "
          "distance over which the depth falls from h0 + 90 %% to h0 + 10 %% of h2 − h0; "
          "Stoker's bore is a jump)." % (", ".join("%g" % t for t in plan.SHAPE_TIMES),
                                          plan.SHAPE_TIMES[-1], "`, `".join(keys)))
        w("")
        w("| run | t (s) | front x (m) | theory's front x (m) | depth 0.25 / 0.5 / 1.0 m behind (m) | "
          "theory's, behind its front (m) | bore: mean depth 0.5-1.5 m behind (m) / face width |")
        w("|---|---|---|---|---|---|---|")
        notes = []
        for key, d, sh in rows:
            d0, h0, t = d.d0, d.h0, sh["t"]
            behind = sh["depth_behind"]
            bs = sorted(behind)
            if h0 > 0.0:
                h2, _u2, U = ref.stoker_states(d0, h0)
                theory = "Stoker: h2 = %.3f" % h2
                face = "%s / %s" % (fmt(sh.get("plateau"), 3),
                                    "%.2f m (%.1f dx)" % (sh["face_width"], sh["face_width"] / sh["dx"])
                                    if "face_width" in sh else "–")
                ref_x = "%.2f (Stoker)" % (U * t)
                if "face_width" in sh and t == plan.SHAPE_TIMES[-1]:
                    notes.append("the bore of `%s` at %.0f s has a face %.2f m wide (%.1f dx) and a "
                                 "mean depth 0.5-1.5 m behind it of %.3f m against Stoker's h2 = %.3f m "
                                 "(%s: the dip behind the SPH bore's head, docs/validation/wet_plateau/); "
                                 "its front is at %.2f m against Stoker's %.2f m" % (
                                     key, t, sh["face_width"], sh["face_width"] / sh["dx"],
                                     sh.get("plateau") or float("nan"), h2,
                                     fmt_err(sh.get("plateau"), h2), sh["x_front"], U * t))
            else:
                x_ritter = 2.0 * math.sqrt(ref.G * d0) * t
                xs = np.linspace(0.0, x_ritter, 20001)
                hf = ref.chanson_profile(xs, t, d0, figures.FRICTION)
                wet_x = xs[hf > 1e-6]
                x_fric = float(wet_x.max()) if wet_x.size else None
                fr = [float(ref.chanson_profile(np.array([x_fric - b]), t, d0, figures.FRICTION)[0])
                      if x_fric else None for b in bs]
                ri = [(b / (3.0 * t)) ** 2 / ref.G for b in bs]
                theory = "Ritter %s; friction front %s" % (
                    " / ".join("%.3f" % v for v in ri),
                    " / ".join("%.3f" % v if v is not None else "–" for v in fr))
                face = "–"
                ref_x = "%.2f (Ritter), %s (friction front)" % (x_ritter, "%.2f" % x_fric if x_fric else "–")
                if t == plan.SHAPE_TIMES[-1] and fr[1] is not None:
                    notes.append("`%s` at %.0f s: %.3f m of water 0.5 m behind its front, against "
                                 "%.3f m behind Ritter's and %.3f m behind the friction front's; "
                                 "its front at %.2f m against %.2f and %.2f m" % (
                                     key, t, behind[bs[1]], ri[1], fr[1], sh["x_front"], x_ritter,
                                     x_fric))
            w("| %s | %.1f | %.2f | %s | %s | %s | %s |" % (
                key, t, sh["x_front"], ref_x, " / ".join("%.3f" % behind[b] for b in bs), theory, face))
        w("")
        w("Depths are per column of width dx: the top of its highest particle that has another "
          "less than 1.5 dx below it, plus dx/2 (a drop in the air does not count). At the last "
          "time: " + "; ".join(notes) + ".")
        w("")
        self.fig(figs.get("shapes"), "Figs. 3 and 7 analogue: particles near the front (colour: speed), "
                                     "with the theory's surface (dashed) and, dry, the friction front "
                                     "(dotted, f = 0.02)")

    def long_section(self, figs):
        """Test 1 over the seed's 40 s: coupled against the SWE alone."""
        runs = [(k, self.data.get(k)) for k in figures.LONG_STYLE]
        runs = [(k, d) for k, d in runs if d is not None and d.ok]
        if not runs:
            return
        cpl = self.data.get("coupled-t1-40s")
        if cpl is not None and not cpl.ok:
            cpl = None
        w = self.w
        d0 = plan.TESTS[1]["d0"]
        pos = dict(plan.GAUGES)
        s = cpl.summary if cpl else {}
        ledger = (s.get("coupling") or {}).get("counted_once") or {}
        sizes = s.get("sizes") or {}
        w("## The seed's 40 s (test 1, coupled)")
        w("")
        t_refl = {n: figures.reflection_time(pos[n], d0, 0.0, 50.0) for n in figures.LONG_GAUGES}
        first_refl = min((v for v in t_refl.values() if v), default=None)
        if cpl is None:
            w("The coupled run of this section (`coupled-t1-40s`) is not among this report's runs; "
              "the SWE alone over the seed's 40 s:")
            w("")
        else:
            self.long_intro(cpl, first_refl, ledger, sizes)
        self.long_table(runs, t_refl, d0, pos)
        if cpl is not None:
            self.long_reading(cpl, pos)
        self.fig(figs.get("long"), "Test 1 over 40 s: depth at US1, US4 and US7, coupled and the SWE "
                                   "alone (f = 0 and 0.02), and Ritter")

    def long_intro(self, cpl, first_refl, ledger, sizes):
        w = self.w
        w("The seed ran 40 s of flow with the 50 m reservoir and a 64 m channel (12 h on 96 nodes "
          "of the K computer); its figures stop at 10 s. Here test 1 runs 40 s in `Mode = coupled` "
          "(`%s`: the 50 m reservoir in the 1D SWE, the 2D SPH from x_i = -1.20 m over the dam and "
          "the 14 m channel, SPH dx = %g m, c0 = %g m/s), against the 1D SWE alone on the same "
          "geometry, frictionless and with the flume's f = 0.02. %s Wall time %.0f s (%.1f min) on "
          "%d thread%s, %s to %s fluid particles, counted-once mass imbalance of the ledger %.1e." % (
              plan.LONG_CASE, cpl.run.meta["dx"], cpl.prm_float("SPH/Speed of sound", 0.0),
              ("Ritter's solution holds at these gauges for the whole run: the negative wave "
               "reflected from the reservoir's back wall reaches US1 only at %.1f s." % first_refl
               if first_refl and first_refl > plan.LONG_END else
               "Ritter's solution holds at a gauge until the negative wave reflected from the "
               "reservoir's back wall reaches it (dotted line in the figure)."),
              cpl.record.get("wall_seconds") or 0.0, (cpl.record.get("wall_seconds") or 0.0) / 60.0,
              cpl.record.get("threads") or 1, "" if (cpl.record.get("threads") or 1) == 1 else "s",
              "{:,}".format(sizes.get("particles", 0)), "{:,}".format(sizes.get("particles_final", 0)),
              ledger.get("relative_imbalance") or 0.0))
        w("")

    def long_reading(self, cpl, pos):
        """What the 40 s comparison shows, from the numbers: the coupled depth at 40 s against
        Ritter and the SWE with f = 0.02 at each gauge."""
        swe = self.data.get("swe-t1-f002-40s")
        times, series = cpl.gauges()
        if swe is None or not swe.ok or times is None or times[-1] < plan.LONG_END - 1e-6:
            return
        st, ss = swe.gauges()
        d0 = plan.TESTS[1]["d0"]
        parts = []
        for name in figures.LONG_GAUGES:
            if name not in series or name not in ss:
                continue
            h = float(np.interp(plan.LONG_END, times, series[name]))
            hs = float(np.interp(plan.LONG_END, st, ss[name]))
            hr = float(ref.stoker_profile(pos[name], np.array([plan.LONG_END]), d0, 0.0)[0][0])
            parts.append("%s %.3f m (Ritter %.3f, SWE f = 0.02 %.3f)" % (name, h, hr, hs))
        if not parts:
            return
        self.w("At 40 s the coupled depths are %s. Where the coupled run lies above the "
               "frictionless flow, so does the SWE with bed friction, and the likely reading is "
               "friction: it thickens the decelerated flow behind the front, and the coarse "
               "SPH's no-slip bed acts like a "
               "larger Darcy f than the flume's 0.02 (the front fits of test 1 under *Where "
               "tsunamix disagrees*). US7 sits "
               "0.15 m upstream of the SPH channel's open end, a free overfall whose brink draws "
               "the depth down to the critical one; the SWE's outflow boundary does not. The "
               "seed's channel was 64 m long, so its flume had no brink there. Whether the "
               "interface adds to the rise at US1, 3.2 m downstream of x_i, is not separated "
               "here: an SPH-only 40 s run with the 50 m reservoir in particles would (about ten "
               "times this run's cost)." % "; ".join(parts))
        self.w("")

    def long_table(self, runs, t_refl, d0, pos):
        w = self.w
        # the run first: a row is named by its first cell (scripts/validation/compare_reports.py),
        # and a report drawn without the coupled run must name the SWE rows alike
        w("| run | gauge | arrival (s) | h at 10 s (m) | h at 20 s (m) | h at 30 s (m) | h at 40 s (m) | "
          "RMS against Ritter, 0-40 s (% of d0) | RMS against the SWE with f = 0.02, 10-40 s (% of d0) |")
        w("|---|---|---|---|---|---|---|---|---|")
        ref_key = "swe-t1-f002-40s"
        ref_data = self.data.get(ref_key)

        def rms_against(times, h, t0, t1, other):
            tt = np.linspace(t0, t1, 801)
            diff = np.interp(tt, times, h) - other(tt)
            return "%.1f %%" % (100.0 * math.sqrt(float(np.mean(diff ** 2))) / d0)
        for name in figures.LONG_GAUGES:
            t_r = t_refl[name]
            t_valid = min(plan.LONG_END, t_r) if t_r else plan.LONG_END
            w("| Ritter (1892)%s | %s | %.3f | %s | %s | %s | %s | – | – |" % (
                " (until the reflection at %.1f s)" % t_r if t_r and t_r < plan.LONG_END else "", name,
                ref.arrival(pos[name], d0, 0.0, plan.THRESHOLD),
                *["%.3f" % float(ref.stoker_profile(pos[name], np.array([t]), d0, 0.0)[0][0])
                  if t <= t_valid else "–" for t in (10.0, 20.0, 30.0, 40.0)]))
            for key, d in runs:
                times, series = d.gauges()
                if times is None or name not in series:
                    continue
                h = series[name]
                at = ["%.3f" % float(np.interp(t, times, h)) if times[-1] >= t - 1e-9 else "–"
                      for t in (10.0, 20.0, 30.0, 40.0)]
                rit = rms_against(times, h, 0.0, min(t_valid, float(times[-1])),
                                  lambda tt: ref.stoker_profile(pos[name], tt, d0, 0.0)[0])
                rms = "–"
                if key != ref_key and ref_data is not None and ref_data.ok:
                    rt, rs = ref_data.gauges()
                    if rt is not None and name in rs:
                        rms = rms_against(times, h, 10.0, min(plan.LONG_END, float(times[-1]), float(rt[-1])),
                                          lambda tt: np.interp(tt, rt, rs[name]))
                w("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    figures.LONG_STYLE[key]["label"] + " (`%s`)" % key, name,
                    fmt(d.arrivals().get(name), 3), *at, rit, rms))
        w("")

    def load_rows(self, keys=None):
        rows = []
        for key in (figures.LOAD_STYLE if keys is None else keys):
            d = self.data.get(key)
            if d is None or not d.ok:
                continue
            blk = (d.summary.get("structures") or {}).get("block") or {}
            dc = blk.get("design_checks") or {}
            forces = measure.read_table(os.path.join(d.dir, "forces.csv"))
            first = peak = t_peak = fpeak = t_fpeak = low = t_low = None
            if forces is not None and forces[1].shape[0] > 0:
                # the push downstream (the largest Fx, raw and filtered with the run's own
                # window) and the largest pull upstream, from the series: the solver's summary
                # gives the extreme by magnitude, which a pull can be
                t, fx = forces[1][:, 0], forces[1][:, 1]
                ff = figures.moving_average(t, fx, blk.get("filter_window") or 0.05)
                i, j, k = int(np.argmax(fx)), int(np.argmax(ff)), int(np.argmin(ff))
                peak, t_peak, fpeak, t_fpeak = float(fx[i]), float(t[i]), float(ff[j]), float(t[j])
                low, t_low = float(ff[k]), float(t[k])
                hit = np.nonzero(np.abs(fx) > 0.05 * abs(fpeak))[0] if fpeak > 0 else np.array([])
                first = float(t[hit[0]]) if hit.size else None
            press = measure.read_table(os.path.join(d.dir, "pressures.csv"))
            p_low = t_wet = None
            if press is not None and "face_low" in press[0]:
                t, p = press[1][:, 0], press[1][:, press[0].index("face_low")]
                p_low = float(np.max(figures.moving_average(t, p, 0.05)))
                wet = np.nonzero(p != 0.0)[0]
                t_wet = float(t[wet[0]]) if wet.size else None
            rows.append(dict(key=key, mode=d.mode, dx=d.run.meta["dx"], first=first,
                             test=d.run.meta.get("test"), t_wet=t_wet,
                             overlap=d.prm_float("Coupling/Overlap width") if d.mode == "coupled" else None,
                             peak=peak, t_peak=t_peak, fpeak=fpeak, t_fpeak=t_fpeak, low=low, t_low=t_low,
                             quasi=dc.get("simulated_quasi_steady_Fx"), Fh=dc.get("hydrostatic_Fx"),
                             Fd=dc.get("hydrodynamic_Fx"), Fs=dc.get("surge_Fx"),
                             h_max=dc.get("h_max"), hu2=dc.get("hu2_max"), p_low=p_low,
                             wall=d.record.get("wall_seconds")))
        return rows

    def load_table(self, rows):
        w = self.w
        w("| run | mode (overlap, m) | dx (m) | particles over the block's height | first load (s) | Fx peak, raw (N/m, at s) | "
          "Fx peak, filtered (N/m, at s) | lowest Fx, filtered (N/m, at s) | quasi-steady Fx (N/m) | "
          "station h_max (m) / (h u²)max (m³/s²) | "
          "F_h hydrostatic | F_d hydrodynamic | F_s surge | face_low peak, filtered (kPa) | wall (s) |")
        w("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            w("| %s | %s | %.4g | %d | %s | %s (%s) | %s (%s) | %s (%s) | %s | %s / %s | %s | %s | %s | %s | %s |" % (
                r["key"], MODE_NAME.get(r["mode"], r["mode"]) + (" (%g)" % r["overlap"] if r["overlap"] else ""),
                r["dx"], round(0.2 / r["dx"]),
                fmt(r["first"], 2), fmt(r["peak"], 0), fmt(r["t_peak"], 2), fmt(r["fpeak"], 0),
                fmt(r["t_fpeak"], 2), fmt(r["low"], 0), fmt(r["t_low"], 2),
                fmt(r["quasi"], 0), fmt(r["h_max"], 3), fmt(r["hu2"], 3),
                fmt(r["Fh"], 0), fmt(r["Fd"], 0), fmt(r["Fs"], 0),
                fmt(r["p_low"] / 1000.0 if r["p_low"] is not None else None, 2), fmt(r["wall"], 0)))
        w("")

    def loads_section(self, figs):
        """Loads on a structure: the block of cases/structures/ (the structures issue)."""
        rows = self.load_rows()
        if not rows:
            return
        w = self.w
        w("## Loads on a block (test 1's surge)")
        w("")
        w("No measurement exists for this set-up (the seed has no structure; SPHERIC Test 2, "
          "the measured 3D case, has its own section below): this section shows how the simulated load "
          "changes with the spacing and where it falls against the design-practice formulas "
          "that the run itself evaluates at its design station 0.5 m upstream of the block "
          "(docs/theory.md, *Design checks*; FEMA P-646 2019, ASCE 7-22, with the simulated "
          "water's density). The block is 0.4 m long and 0.2 m high at 11.0 ≤ x ≤ 11.4 m "
          "(`%s`, `%s`); test 1's surge reaches it dry. Fx is the force on the block per metre "
          "of width; *filtered* is the centred 0.05 s moving average (the raw series carries the "
          "weakly compressible model's acoustic spikes); *quasi-steady* the mean over the second "
          "half of the loading; the upstream face's pressure probe `face_low` is at z = 0.04 m. "
          "A coupled run's overlap must hold the kernel support and the inlet buffer, 2 l + 5 dx: "
          "the case's 0.3 m, widened where the spacing needs it." % (
              plan.LOAD_CASES["coupled"], plan.LOAD_CASES["sph"]))
        w("")
        self.load_table(rows)
        coupled = sorted((r for r in rows if r["mode"] == "coupled"), key=lambda r: r["dx"])
        if len(coupled) >= 3:
            w("Convergence over the three coupled spacings (observed order and GCI as for test 1; "
              "no exact value):")
            w("")
            w("| metric | spacings (m) | values | observed order p | φ_ext | GCI (fine) |")
            w("|---|---|---|---|---|---|")
            hs = [r["dx"] for r in coupled[:3]]
            for key, name in (("fpeak", "Fx peak, filtered (N/m)"), ("quasi", "quasi-steady Fx (N/m)"),
                              ("Fd", "F_d at the station (N/m)"), ("p_low", "face_low peak, filtered (Pa)")):
                vals = [r[key] for r in coupled[:3]]
                if any(v is None for v in vals):
                    continue
                g = gci.gci(hs, vals)
                w("| %s | %s | %s | %s | %s | %s |" % (
                    name, ", ".join("%.4g" % h for h in hs), ", ".join("%.4g" % v for v in vals),
                    "%.2f (%s)" % (g["p"], g["status"]) if g["p"] is not None else g["status"],
                    "%.4g" % g["phi_ext"] if g["phi_ext"] is not None else "–",
                    "%.1f %%" % (100 * g["gci"]) if g["gci"] is not None else "–"))
            w("")
        if len(coupled) == 2:
            a, b = coupled  # fine, coarse
            w("From dx = %.3g m to %.3g m (coupled) the filtered peak changes by %s, the quasi-steady "
              "Fx by %s, F_d at the station by %s and the face pressure's filtered peak by %s: two "
              "spacings give no observed order, so no uncertainty band (a third, dx = 0.0133 m, "
              "costs about 3.4 times the finer run)." % (
                  b["dx"], a["dx"], fmt_err(a["fpeak"], b["fpeak"]), fmt_err(a["quasi"], b["quasi"]),
                  fmt_err(a["Fd"], b["Fd"]), fmt_err(a["p_low"], b["p_low"])))
            w("")
        if coupled and all(coupled[0].get(k) for k in ("quasi", "fpeak", "Fh", "Fd", "Fs")):
            f = coupled[0]
            w("Against the design forces at its own station, the finest run's quasi-steady Fx is "
              "%.2f × the hydrostatic F_h and %.2f × the hydrodynamic F_d, and its filtered peak "
              "%.2f × F_h; FEMA's surge force F_s = 4.5 ρ g h² is %.1f × that peak, a bound this "
              "surge is far from." % (f["quasi"] / f["Fh"], f["quasi"] / f["Fd"], f["fpeak"] / f["Fh"],
                                      f["Fs"] / f["fpeak"]))
            w("")
        sph = [r for r in rows if r["mode"] == "sph"]
        same = [r for r in coupled if sph and abs(r["dx"] - sph[0]["dx"]) < 1e-9]
        if sph and same:
            a, b = same[0], sph[0]
            w("Coupled against SPH-only at dx = %.3g m (the SPH-only run carries the 50 m reservoir "
              "in particles): first load %s against %s s, filtered peak %s (%s), quasi-steady %s (%s), "
              "at %s of its wall time." % (
                  a["dx"], fmt(a["first"], 2), fmt(b["first"], 2), fmt(a["fpeak"], 0),
                  fmt_err(a["fpeak"], b["fpeak"]), fmt(a["quasi"], 0), fmt_err(a["quasi"], b["quasi"]),
                  "%.0f %%" % (100.0 * a["wall"] / b["wall"]) if a["wall"] and b["wall"] else "–"))
            w("")
        self.loads_spray(rows)
        self.fig(figs.get("loads"), "The block hit by test 1's surge: Fx (0.05 s average) and the "
                                    "upstream face's low pressure, per run; the design-practice "
                                    "forces at the finest run's station")

    def loads_spray(self, rows):
        """What loads the block before the front's body reaches it: the particles of the
        fields run (plan.load_runs) at the block, frame by frame."""
        dx = plan.LOAD_SPACINGS[-1]
        d = self.data.get("coupled-block-n%d-fields" % round(plan.TESTS[1]["d0"] / dx))
        if d is None or not d.ok:
            return
        press = measure.read_table(os.path.join(d.dir, "pressures.csv"))
        forces = measure.read_table(os.path.join(d.dir, "forces.csv"))
        if press is None or forces is None or "face_low" not in press[0]:
            return
        tp, pl = press[1][:, 0], press[1][:, press[0].index("face_low")]
        wet = np.nonzero(pl != 0.0)[0]
        tf, fx, fz = forces[1][:, 0], forces[1][:, 1], forces[1][:, 2]
        loaded = np.nonzero(np.abs(fx) + np.abs(fz) > 1.0)[0]
        if not loaded.size:
            return
        t_first = float(tf[loaded[0]])
        t_body = float(tp[wet[0]]) if wet.size else float(tf[-1])
        reach = 2 * 2.1 * dx
        frames = [f for f in d.fluid_at_box(plan.LOAD_BLOCK, reach) if t_first <= f[0] < t_body]
        if not frames:
            return
        m = (tf >= t_first) & (tf < t_body)
        inside = [f for f in frames if f[2] > 0]
        rho = [v for f in inside for v in f[3]]
        p = [v for f in inside for v in f[4]]
        w = self.w
        w("**What loads the block before the front's body arrives** (`%s`: the finest coupled run "
          "again to %g s with particle fields every 0.02 s; its output times shorten some steps, so "
          "its series differs from the run above in detail). From the first load at %.2f s until "
          "the upstream face's probe first reads water at %s, the block carries Fx from %.0f to "
          "%.0f N/m and Fz from %.0f to %.0f N/m, yet at most %d fluid particles are within the "
          "kernel support 2l = %.3f m of it (median %d over %d frames). %s" % (
              d.run.key, plan.LOAD_FIELDS_END, t_first,
              "%.2f s" % t_body if wet.size else "the run's end", float(fx[m].min()), float(fx[m].max()),
              float(fz[m].min()), float(fz[m].max()), max(f[1] for f in frames), reach,
              int(np.median([f[1] for f in frames])), len(frames),
              ("In %d of those frames some are inside the block's outline, that is inside its wall "
               "layer (its wall particles fill it to 2l from the surface), with densities %.0f–%.0f "
               "kg/m³ and pressures %.1f to %.1f kPa: lone spray particles ahead of the front, "
               "sliding in the wall layer where nothing damps their density, whose pressure the "
               "wall extrapolation hands to the block. The same lone-particle rattle on the floor is "
               "described in docs/performance.md (*Time to solution*); these spikes are an artefact "
               "of it, not a load." % (len(inside), min(rho), max(rho), min(p) / 1e3, max(p) / 1e3))
              if inside else "None is inside the block's outline."))
        early = [r for r in rows if r["t_wet"] is not None and r["t_fpeak"] is not None
                 and r["t_fpeak"] < r["t_wet"]]
        if early:
            w("")
            w("So in %s the filtered peak comes before water first reaches the face probe (%s): "
              "it is the spray's, and the GCI row of the filtered peak above measures that "
              "artefact, not the surge's impact." % (
                  ", ".join(r["key"] for r in early),
                  "; ".join("%.2f s against %.2f s" % (r["t_fpeak"], r["t_wet"]) for r in early)))
        w("")

    def loads_more_section(self, figs):
        """The same block under test 3's surge and test 6's bore (cases/structures/)."""
        rows = self.load_rows([k for style in figures.LOAD_MORE_STYLE.values() for k in style])
        if not rows:
            return
        w = self.w
        w("## Loads on the block under test 3's surge and test 6's bore")
        w("")
        w("The block of the section above, hit by the deepest dry surge (test 3, d0 = 0.82 m) "
          "and by the bore of the same reservoir on 0.05 m of still water (test 6), each in "
          "coupled mode at two spacings (`%s`; the reservoir in the SWE, the SPH from x_i = "
          "−2.46 m, fitted to the lattice). Columns as above; the *theory* arrival is the first "
          "time Ritter's (test 3) or Stoker's (test 6) depth at the block's face, x = 11.0 m, "
          "exceeds h0 + 0.01 m. Loads have no measurement here either: the comparisons are "
          "between spacings, between the two surges, and with the design formulas." %
          "`, `".join(case for _t, case, _dx, _tag in plan.LOAD_MORE))
        w("")
        self.load_table(rows)
        for test in figures.LOAD_MORE_STYLE:
            mine = sorted((r for r in rows if r["test"] == test), key=lambda r: r["dx"])
            if not mine:
                continue
            d0, h0 = plan.TESTS[test]["d0"], plan.TESTS[test]["h0"]
            t_theory = ref.arrival(11.0, d0, h0, 0.01)
            f = mine[0]
            text = ["**Test %d** (%s): first load at %s s on the finest spacing against the theory's "
                    "%.2f s at the face" % (test, "dry surge" if h0 == 0 else "bore on h0 = %.2f m" % h0,
                                             fmt(f["first"], 2), t_theory)]
            if len(mine) >= 2:
                c = mine[1]
                text.append("from dx = %.3g to %.3g m the filtered peak changes by %s, the quasi-steady "
                            "Fx by %s and the face pressure's filtered peak by %s" % (
                                c["dx"], f["dx"], fmt_err(f["fpeak"], c["fpeak"]),
                                fmt_err(f["quasi"], c["quasi"]), fmt_err(f["p_low"], c["p_low"])))
            if all(f.get(k) for k in ("quasi", "fpeak", "Fh", "Fd", "Fs")):
                text.append("on the finest spacing the quasi-steady Fx is %.2f × F_h and %.2f × F_d, the "
                            "filtered peak %.2f × F_h, and F_s is %.1f × that peak" % (
                                f["quasi"] / f["Fh"], f["quasi"] / f["Fd"], f["fpeak"] / f["Fh"],
                                f["Fs"] / f["fpeak"]))
            w("; ".join(text) + ".")
            w("")
        self.fig(figs.get("loads_more"), "The block under test 3's surge (left) and test 6's bore "
                                         "(right): Fx (0.05 s average) and face_low's pressure per "
                                         "run; the design forces at each test's finest run's station")

    def spheric_results(self):
        """SPHERIC Test 2's runs of the plan against the MARIN record: [(key, dx, end, res, series)]."""
        if getattr(self, "_spheric", None) is None:
            from . import spheric_test2 as st2
            self._spheric, self._spheric_full = [], []
            done = [(dx, end) for dx, end in plan.SPHERIC_RUNS
                    if getattr(self.data.get(plan.spheric_key(dx)), "ok", False) and self.shared]
            # the tables compare every spacing over the time they all cover; a longer run's
            # whole record is compared besides (spheric_section)
            common = min((end for _dx, end in done), default=0.0)
            for dx, end in done:
                d = self.data[plan.spheric_key(dx)]
                res, series = st2.compare(d.dir, self.shared, common, SPHERIC_FILTER, 500.0, 0.01)
                self._spheric.append((plan.spheric_key(dx), dx, end, res, series))
                if end > common + 1e-9:
                    full, _ = st2.compare(d.dir, self.shared, end, SPHERIC_FILTER, 500.0, 0.01)
                    self._spheric_full.append((plan.spheric_key(dx), dx, end, full))
        return self._spheric

    def spheric_section(self, figs):
        """SPHERIC Test 2 (the structures issue): pressures and heights against the record."""
        results = self.spheric_results()
        if not results:
            return
        from . import spheric_test2 as st2
        w = self.w
        w("## SPHERIC Test 2: the 3D dam break on a box (Kleefsman et al. 2005)")
        w("")
        w("The measured 3D structure case: 0.55 m of water behind a door in a 3.22 × 1.0 × 1.0 m tank "
          "run over the dry floor into a box 0.161 × 0.403 × 0.161 m (`%s`, whose header gives every "
          "coordinate and what the lattice rounds; the case runs the experiment mirrored in x; walls "
          "2 m high so the run-up on the far wall stays in). Measured at 1 kHz by MARIN "
          "(`../../../shared/data/spheric_test2_kleefsman2005/`, provenance in its README): "
          "pressures P1–P4 on the box's face towards the water, P5–P8 on its top, water heights H1–H3 "
          "in the tank and H4 in the reservoir. Both series are compared with the same %g s centred "
          "moving average (the acoustic noise of a weakly compressible impact is above it); first "
          "impact: the filtered pressure's first rise above 500 Pa; heights: the first rise above "
          "0.01 m (H4: the first fall by 0.01 m), and the RMS of the difference, the record "
          "interpolated to the run's samples. Spacings: %s." % (
              plan.SPHERIC_CASE, SPHERIC_FILTER,
              "; ".join("dx = %.3g m over the record's first %g s (%d fluid particles, %s s of wall time)" % (
                  dx, end, self.data[key].summary.get("particles", 0),
                  fmt(self.data[key].record.get("wall_seconds"), 0))
                  for key, dx, end, _r, _s in results)))
        w("")
        head = " | ".join("dx = %.3g m" % dx for _k, dx, _e, _r, _s in results)
        t_rec = results[0][3]["t_range"][1]
        w("| sensor | record (0–%g s): filtered peak (kPa, at s) | %s | record: first impact (s) | %s |" % (t_rec,
            head.replace("dx = ", "filtered peak, ratio to the record: dx = "),
            head.replace("dx = ", "first impact: dx = ")))
        w("|---|---|" + "---|" * len(results) + "---|" + "---|" * len(results))
        ref_res = results[0][3]
        for n in st2.PROBES:
            e = ref_res["pressures"][n]
            cells = ["%s (%s)" % (fmt(e["peak_filtered_exp"] / 1e3, 2), fmt(e["t_peak_filtered_exp"], 3))]
            for _k, _dx, _e, res, _s in results:
                r = res["pressures"][n]
                cells.append("%s (%s), %s" % (fmt(r["peak_filtered_run"] / 1e3, 2), fmt(r["t_peak_filtered_run"], 3),
                                              fmt(r.get("peak_filtered_ratio"), 2)))
            cells.append(fmt(e["t_impact_exp"], 3))
            cells += [fmt(res["pressures"][n]["t_impact_run"], 3) for _k, _dx, _e, res, _s in results]
            w("| %s | %s |" % (n, " | ".join(cells)))
        w("")
        w("| gauge | record (0–%g s): max (m, at s) | %s | record: arrival (s) | %s |" % (t_rec,
            head.replace("dx = ", "RMS difference (m), max (m, at s): dx = "),
            head.replace("dx = ", "arrival (s): dx = ")))
        w("|---|---|" + "---|" * len(results) + "---|" + "---|" * len(results))
        for n in st2.GAUGES:
            e = ref_res["heights"][n]
            cells = ["%s (%s)" % (fmt(e["max_exp"], 3), fmt(e["t_max_exp"], 3))]
            for _k, _dx, _e, res, _s in results:
                r = res["heights"][n]
                cells.append("%s over %g s; %s (%s)" % (fmt(r["rms_difference"], 3), res["t_range"][1],
                                                        fmt(r["max_run"], 3),
                                                        fmt(r["t_max_run"], 3)))
            cells.append(fmt(e["t_arrival_exp"], 3))
            cells += [fmt(res["heights"][n]["t_arrival_run"], 3) for _k, _dx, _e, res, _s in results]
            w("| %s | %s |" % (n, " | ".join(cells)))
        w("")
        # the findings, from the numbers above and the series
        lines = []
        front = ("P1", "P2", "P3")
        for _k, dx, end, res, series in results:
            tp, P, _tg, _H, te_p, EP, _te_h, _EH = series
            ratios = [res["pressures"][n].get("peak_filtered_ratio") for n in front]
            win = (tp >= 0.8) & (tp <= 1.2)
            wine = (te_p >= 0.8) & (te_p <= 1.2)
            quasi = ", ".join("%.1f/%.1f" % (np.mean(P[n][win]) / 1e3, np.mean(EP[n][wine]) / 1e3) for n in front)
            top = (tp <= end + 1e-9)
            low = min(float(np.min(figures.moving_average(tp[top], P[n][top], SPHERIC_FILTER)))
                      for n in ("P5", "P6", "P7"))
            lines.append("dx = %.3g m: the filtered first-impact peaks of P1–P3 are %s × the record's; "
                         "their means over 0.8–1.2 s (the quasi-steady push) %s kPa (run/record); the "
                         "lowest filtered pressure on the top (P5–P7) %.1f kPa, where the record stays "
                         "near zero" % (dx, "–".join(fmt(r, 2) for r in (min(ratios), max(ratios))),
                                        quasi, low / 1e3))
        for _k, dx, end, full in self._spheric_full:
            lines.append("dx = %.3g m over the record's whole %g s: height RMS differences %s m "
                         "(H1–H4), pressure filtered peaks of P5–P8 %s × the record's (the wave back "
                         "from the far wall over the box)" % (
                             dx, full["t_range"][1],
                             " / ".join(fmt(full["heights"][n]["rms_difference"], 3) for n in st2.GAUGES),
                             " / ".join(fmt(full["pressures"][n].get("peak_filtered_ratio"), 2)
                                        for n in ("P5", "P6", "P7", "P8"))))
        for text in lines:
            w("* " + text + ".")
        w("")
        self.fig(figs.get("spheric"), "SPHERIC Test 2: P1–P8 (%g s averages) and H1–H4 of each spacing "
                                      "against the MARIN record" % SPHERIC_FILTER)

    def scheme_section(self):
        """The seed's scheme as printed, tsunamix's default and the log-law wall."""
        w = self.w
        cols = [("-seed", "seed scheme"), ("", "tsunamix default"), ("-loglaw", "default + log-law wall")]
        # the outer layer's column once its runs exist (tests 1, 3, 6)
        if any(getattr(self.data.get("sph-t%d-loglaw-ml" % t), "ok", False)
               for t in plan.OUTER_LAYER_TESTS):
            cols.append(("-loglaw-ml", "log-law + mixing-length outer layer"))
        # the seed's tests and the outer layer's (test 6 keeps its default, log-law and
        # outer-layer columns when its seed-scheme run is left out)
        tests = [t for t in sorted(set(plan.SEED_SCHEME_TESTS) | set(plan.OUTER_LAYER_TESTS))
                 if any(self.data.get("sph-t%d%s" % (t, tag)) is not None for tag, _ in cols)]
        if not tests:
            return
        w("## The seed's scheme against tsunamix's")
        w("")
        w(("Three" if len(cols) == 3 else "Four") + " SPH columns at the same resolution: **seed scheme** = the seed's scheme as far as "
          "its text says (`SPH/Time integrator = symplectic euler`: kick, then drift; `SPH/Density "
          "diffusion = false`; `SPH/Lone particle pressure floor = false`; no-slip smooth floor), "
          "**tsunamix default** (Verlet leapfrog, δ-SPH δ = 0.1, lone-particle floor, no-slip), and the default with the wall model of docs/theory.md (`SPH/Wall "
          "condition = log-law`, k_s = 2 µm, the flume's smooth PVC)" +
          ("" if len(cols) == 3 else ", and that with the mixing-length outer layer (`SPH/Outer "
           "layer model = mixing-length`, docs/theory.md W6; tests %s)" %
           ", ".join(str(t) for t in plan.OUTER_LAYER_TESTS)) +
          ". Errors against Ritter (dry) / Stoker (wet); celerities from sustained arrivals.")
        w("")
        w("| test | metric | reference | %s |" % " | ".join("%s | error" % name for _t, name in cols))
        w("|---|---|---|" + "---|---|" * len(cols))
        self.scheme_rows = {}
        for test in tests:
            r = references(test)
            wet = plan.TESTS[test]["h0"] > 0
            ms = [table2_metrics(self.data.get("sph-t%d%s" % (test, tag)), test) for tag, _n in cols]
            self.scheme_rows[test] = ms

            def row(name, reference, getter, digits=3, ref_label=None, err=True, sci=False):
                cells = []
                for m in ms:
                    v = getter(m) if m else None
                    text = ("%.1e" % v if v is not None else "–") if sci else fmt(v, digits)
                    cells += [text, fmt_err(v, reference) if err else ""]
                w("| %d | %s | %s | %s |" % (test, name, ref_label or fmt(reference, digits),
                                            " | ".join(cells)))
            row("arrival at US7, sustained (s)", r["arr_us7"], lambda m: m["arr_us7"])
            row("U US1→US7 (m/s)", r["u_us7"], lambda m: m["u_us7"],
                ref_label="%.3f (%s)" % (r["u_us7"], "Stoker" if wet else "Ritter at 1 cm"))
            if wet:
                row("plateau US2–US4 (m)", r["h2"], lambda m: m["plateau"], digits=4)
            row("profile RMS (m)", None, lambda m: m["rms"], digits=4, ref_label="0", err=False)
            if test in plan.VELOCITY_TIME:
                row("depth-averaged u at US7, t = %.1f s (m/s)" % plan.VELOCITY_TIME[test], r["vel_u"],
                    lambda m: (m.get("velocity") or {}).get("mean"))
            row("mass balance", None, lambda m: m["mass"], ref_label="0", err=False, sci=True)
            cells = []
            for m in ms:
                c = (m or {}).get("cost") or {}
                cells += ["%s s" % fmt(c.get("wall"), 0) if c.get("wall") else "–",
                          "%.3g p-steps/s" % c["throughput"]
                          if c.get("throughput") else ""]
            w("| %d | wall time, throughput | – | %s |" % (test, " | ".join(cells)))
        w("")
        for text in self.scheme_findings(tests, cols):
            w("* " + text)
        w("")

    def scheme_findings(self, tests, cols):
        out = []
        for test in tests:
            seed, default, law = self.scheme_rows[test][:3]
            r = references(test)
            if not (seed and default):
                continue
            e = lambda m: rel_err(m["u_us7"], r["u_us7"]) if m and m["u_us7"] is not None else None  # noqa
            es, ed, el = e(seed), e(default), e(law)
            parts = []
            if es is not None and ed is not None:
                parts.append("celerity error %+.1f %% with the seed's scheme, %+.1f %% with "
                             "tsunamix's default%s" % (es, ed, ", %+.1f %% with the log-law wall" % el
                                                         if el is not None else ""))
            if seed["rms"] is not None and default["rms"] is not None:
                parts.append("profile RMS %.4f → %.4f m%s" % (
                    seed["rms"], default["rms"],
                    " → %.4f m" % law["rms"] if law and law["rms"] is not None else ""))
            if parts:
                out.append("**Test %d:** " % test + "; ".join(parts) + ".")
        pairs = [(self.scheme_rows[t][0], self.scheme_rows[t][1], t) for t in tests
                 if self.scheme_rows[t][0] and self.scheme_rows[t][1]]
        if pairs:
            def better(key, exact=None):
                n = 0
                for seed, default, t in pairs:
                    a, b = seed.get(key), default.get(key)
                    if a is None or b is None:
                        continue
                    if exact is not None:
                        a, b = abs(a - exact(t)), abs(b - exact(t))
                    n += b < a
                return n
            cel = better("u_us7", lambda t: references(t)["u_us7"])
            rms = better("rms")
            ratios = [d["cost"]["wall"] / s_["cost"]["wall"] for s_, d, _t in pairs
                      if s_["cost"].get("wall") and d["cost"].get("wall")]
            # force evaluations: two per step for the seed's symplectic Euler, one for the
            # leapfrog (machine-independent, unlike the wall times of a shared machine)
            evals = [d["cost"]["steps"] / (2.0 * s_["cost"]["steps"]) for s_, d, _t in pairs
                     if s_["cost"].get("steps") and d["cost"].get("steps")]
            out.append(
                "**What the departures buy, together.** Against the seed's scheme, tsunamix's default "
                "has the smaller celerity error in %d of %d tests and the smaller profile RMS in %d "
                "of %d, with %s of its force evaluations (%s of its wall time here, on a machine "
                "shared with other runs): the seed's symplectic Euler needs two force evaluations "
                "per step (its density update uses the updated velocity; with the old one the "
                "scheme is unstable, docs/theory.md), the leapfrog one. The integrator and δ-SPH "
                "were changed together here, so their separate shares are not measured; the wall "
                "model's share is the third column." % (
                    cel, len(pairs), rms, len(pairs),
                    ("%.0f %%" % (100 * min(evals)) if round(100 * min(evals)) == round(100 * max(evals))
                     else "%.0f–%.0f %%" % (100 * min(evals), 100 * max(evals))) if evals else "–",
                    "%.0f–%.0f %%" % (100 * min(ratios), 100 * max(ratios)) if ratios else "–"))
        return out

    def convergence_rows(self):
        rows = []
        for key, d in self.data.items():
            run = self.runs.get(key)
            loglaw = key == "sph-t1-loglaw" or (run is not None and
                                                run.meta.get("group") == "convergence_loglaw")
            if run is None or run.meta.get("test") != 1 or (
                    run.meta.get("group") not in ("table2", "convergence") and not loglaw):
                continue
            if run.meta.get("friction", 0.0) > 0 or not d.ok:
                continue
            err = measure.profile_error(d)
            rows.append(dict(mode="sph-loglaw" if loglaw else run.mode, dx=run.meta["dx"], rms=err["rms"] if err else None,
                             l1=err["l1"] if err else None, t=d.profile_time, key=key,
                             u7=d.sustained_celerities().get("US7"), arr7=d.sustained_arrivals().get("US7"),
                             arr1=d.sustained_arrivals().get("US1"),
                             sample=d.prm_float("Gauges/Output interval", 0.01),
                             wall=d.summary.get("wall_seconds")))
        return sorted(rows, key=lambda r: (r["mode"], -r["dx"]))

    def loglaw_convergence_text(self):
        """The log-law series' part of the profile-convergence bullet ('' without it)."""
        law = sorted((r["dx"], r["rms"]) for r in self.conv_rows
                     if r["mode"] == "sph-loglaw" and r["rms"] is not None)
        if len(law) < 2:
            return ""
        falling = all(law[i][1] < law[i + 1][1] for i in range(len(law) - 1))
        return (" With the log-law wall (smooth bed, k_s = 2 µm) the same RMS at %s particles over "
                "d0 is %s m: it %s (observed order %.2f, least squares)%s." % (
                    ", ".join("%d" % round(0.4 / dx) for dx, _e in reversed(law)),
                    ", ".join("%.4f" % e for _dx, e in reversed(law)),
                    "falls as the resolution rises" if falling else "does **not** fall monotonically",
                    gci.error_order([dx for dx, _e in law], [e for _dx, e in law]) or float("nan"),
                    ": once the wall shear is the wall law's, not the no-slip ghosts' viscous drag on "
                    "a tip one or two particles thick, the profile converges" if falling else ""))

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
                MODE_NAME[r["mode"]], r["dx"], "%d" % round(0.4 / r["dx"]) if r["mode"] != "swe" else "–",
                fmt(r["t"], 2), fmt(r["rms"], 4), fmt(r["l1"], 4), fmt(r["arr7"]), fmt(r["u7"]),
                fmt(r["wall"], 0)))
        w("")
        self.gci_table()
        self.fig(figs["conv"], "Profile error against resolution, test 1")
        self.wet_convergence()

    def wet_convergence_rows(self):
        """The wet-bed series (plan.WET_CONV): the bore of d0 = 0.40 m on h0 = 0.10 m."""
        test, h0 = plan.WET_CONV["test"], plan.WET_CONV["h0"]
        d0 = plan.TESTS[test]["d0"]
        base = "sph-t%d-f9-h%03d" % (test, round(h0 * 1000))
        rows = []
        for key, d in self.data.items():
            if not (key == base or key.startswith(base + "-n")) or d is None or not d.ok:
                continue
            dx = self.runs[key].meta["dx"]
            rows.append(dict(key=key, dx=dx, layers=round(d0 / dx), still=round(h0 / dx),
                             u7=d.sustained_celerities().get("US7"),
                             arr7=d.sustained_arrivals().get("US7"),
                             arr1=d.sustained_arrivals().get("US1"),
                             sample=d.prm_float("Gauges/Output interval", 0.01),
                             wall=d.record.get("wall_seconds")))
        return sorted(rows, key=lambda r: -r["dx"])

    def wet_convergence(self):
        rows = self.wet_convergence_rows()
        if len(rows) < 2:
            return
        w = self.w
        test, h0 = plan.WET_CONV["test"], plan.WET_CONV["h0"]
        d0 = plan.TESTS[test]["d0"]
        u_exact = ref.stoker_states(d0, h0)[2]
        arr_exact = ref.arrival(plan.GAUGES[-1][1], d0, h0, plan.THRESHOLD)
        w("### Wet bed: the bore of d0 = %.2f m on h0 = %.2f m" % (d0, h0))
        w("")
        w("A wet-bed series (a point of the seed's Fig. 9; %g m reservoir, celerity-only runs: "
          "the back wall's reflection can slow a bore, not speed one up): %s particles over d0, "
          "i.e. %s layers of still water (the spacing must divide d0 and h0 into whole layers). "
          "Test 4 itself (h0 = 0.05 m) has no series in this report: at its %d layers the next "
          "finer spacings hold %d and %d layers at %.1f and %.1f times its cost. Stoker: U = %.4g "
          "m/s, arrival at US7 %.4g s." % (
              plan.RESERVOIR_CELERITY_ONLY, ", ".join(str(r["layers"]) for r in rows),
              ", ".join(str(r["still"]) for r in rows), *self.wet_layer_costs(), u_exact, arr_exact))
        w("")
        w("| dx (m) | particles over d0 / h0 | U US1→US7 (m/s) | error | arrival US7 (s) | error | wall (s) |")
        w("|---|---|---|---|---|---|---|")
        for r in rows:
            w("| %.4g | %d / %d | %s | %s | %s | %s | %s |" % (
                r["dx"], r["layers"], r["still"], fmt(r["u7"]), fmt_err(r["u7"], u_exact),
                fmt(r["arr7"]), fmt_err(r["arr7"], arr_exact), fmt(r["wall"], 0)))
        w("")
        gs = self.wet_gci_rows(rows)
        if not gs:
            return
        w("| metric | spacings (m) | values | observed order p | φ_ext | GCI (fine) | exact | verdict |")
        w("|---|---|---|---|---|---|---|---|")
        for r in gs:
            p, ext, gtxt, verdict, _inside = gci_cells(r["g"], r["exact"], r["reading"])
            w("| %s | %s | %s | %s | %s | %s | %.4g | %s |" % (
                r["name"], ", ".join("%.4g" % h for h in r["hs"]), ", ".join("%.4g" % v for v in r["vals"]),
                p, ext, gtxt, r["exact"], verdict))
        w("")

    def wet_layer_costs(self):
        """Test 4's still-water layers at this resolution, the next two finer counts and their
        cost relative to its run (2D: (n'/n)^3, particles times steps)."""
        n = round(plan.TESTS[4]["h0"] / plan.RESOLUTIONS[self.resolution]["wet_dx"])
        return n, n + 1, n + 2, ((n + 1) / n) ** 3, ((n + 2) / n) ** 3

    def wet_gci_rows(self, rows=None):
        """Observed order and GCI of the wet series' celerity and US7 arrival (three finest)."""
        rows = self.wet_convergence_rows() if rows is None else rows
        fine = sorted(rows, key=lambda r: r["dx"])[:3]
        if len(fine) < 3:
            return []
        test, h0 = plan.WET_CONV["test"], plan.WET_CONV["h0"]
        d0 = plan.TESTS[test]["d0"]
        hs = [r["dx"] for r in fine]
        half = 0.5 * (fine[0]["sample"] or 0.01)
        out = []
        for key, name, exact in (("u7", "U US1→US7 (m/s)", ref.stoker_states(d0, h0)[2]),
                                 ("arr7", "arrival at US7 (s)",
                                  ref.arrival(plan.GAUGES[-1][1], d0, h0, plan.THRESHOLD))):
            vals = [r[key] for r in fine]
            if any(v is None for v in vals):
                continue
            g = gci.gci(hs, vals)
            span = (fine[0]["arr7"] or 0) - (fine[0]["arr1"] or 0)
            reading = half if key == "arr7" else (vals[0] * 2 * half / span if span > 0 else 0.0)
            band = (g["band"] + reading) if g["p"] is not None else None
            out.append(dict(name=name, hs=hs, vals=vals, exact=exact, reading=reading, g=g, band=band,
                            inside=band is not None and abs(g["phi1"] - exact) <= band))
        return out

    def gci_rows(self):
        """Observed order and GCI (Celik et al. 2008) of each test-1 metric, per mode, from the
        three finest spacings; the RMS against Ritter by its least-squares order."""
        rows = []
        for mode in CONV_MODES:
            runs = sorted((r for r in self.conv_rows if r["mode"] == mode), key=lambda r: r["dx"])
            if len(runs) < 3:
                continue
            fine = runs[:3]
            hs = [r["dx"] for r in fine]
            for key, name, exact in (("u7", "U US1→US7 (m/s)", references(1)["u_us7"]),
                                     ("arr7", "arrival at US7 (s)", references(1)["arr_us7"])):
                vals = [r[key] for r in fine]
                if any(v is None for v in vals):
                    continue
                g = gci.gci(hs, vals)
                # reading resolution of the finest run: half a gauge sample per arrival
                half = 0.5 * (fine[0]["sample"] or 0.01)
                if key == "arr7":
                    reading = half
                else:
                    span = (fine[0]["arr7"] or 0) - (fine[0]["arr1"] or 0)
                    reading = vals[0] * 2 * half / span if span > 0 else 0.0
                rows.append(dict(mode=mode, name=name, hs=hs, vals=vals, exact=exact,
                                 reading=reading, **g))
            errs = [r["rms"] for r in runs]
            if all(e is not None for e in errs):
                rows.append(dict(mode=mode, name="profile RMS vs Ritter (m)", hs=[r["dx"] for r in runs],
                                 vals=errs, exact=0.0, p=gci.error_order([r["dx"] for r in runs], errs),
                                 status="error norm", phi1=errs[0], phi_ext=None, gci=None, band=None))
        return rows

    def gci_table(self):
        w = self.w
        rows = self.gci
        if not rows:
            return
        w("Observed order and grid-convergence index (Roache; three-grid form with non-constant "
          "refinement ratios of Celik et al. 2008, J. Fluids Eng. 130, 078001; safety factor "
          "1.25; `scripts/validation/gci.py`, tested by `cli.validation_gci`) from the three "
          "finest spacings. φ_ext is the Richardson extrapolation; the verdict asks whether the "
          "exact value lies within the finest run ± its GCI band.")
        w("")
        w("| mode | metric | spacings (m) | values | observed order p | φ_ext | GCI (fine) | exact | verdict |")
        w("|---|---|---|---|---|---|---|---|---|")
        self.gci_verdicts = []
        for g in rows:
            if g["status"] == "error norm":
                verdict = "order of the error norm (least squares over %d spacings)" % len(g["hs"])
                p = "%.2f" % g["p"] if g["p"] is not None else "–"
                gtxt, ext = "–", "–"
            else:
                p, ext, gtxt, verdict, inside = gci_cells(g, g["exact"], g["reading"])
                if inside is not None:
                    self.gci_verdicts.append((g["mode"], g["name"], inside))
            w("| %s | %s | %s | %s | %s | %s | %s | %.4g | %s |" % (
                MODE_NAME[g["mode"]], g["name"], ", ".join("%.4g" % h for h in g["hs"]),
                ", ".join("%.4g" % v for v in g["vals"]), p, ext, gtxt, g["exact"], verdict))
        w("")

    def sweeps_section(self):
        """The committed sweeps (REPORT/sweeps/*.md, scripts/validate --sweep): each one's
        table and figure, with the version it was made at."""
        w = self.w
        folder = os.path.join(self.out_dir, "sweeps")
        files = sorted(f for f in os.listdir(folder) if f.endswith(".md")) if os.path.isdir(folder) else []
        w("## Sensitivity: parameter sweeps")
        w("")
        if not files:
            w("No sweep has been run for this report (`scripts/validate --sweep \"PATH=v1,v2,...\"`).")
            w("")
            return
        w("The seed's future work is \"the effects of spatial resolution and LES model "
          "parameters\". Each sweep below reruns the named tests once per value with everything "
          "else as in the suite (`scripts/validate --sweep`); the metric definitions are those of "
          "the tables above. The quick-regression cases (`regression_dry`, `regression_wet`: "
          "tests 1 and 4 shrunk to a 3 m reservoir, gauges at 2, 3, 4 m) are used where a sweep "
          "of the full tests would not fit the machine.")
        w("")
        # the spread of each metric over every sweep of the short dry case: its noise floor
        texts = {}
        for name in files:
            with open(os.path.join(folder, name), encoding="utf-8") as stream:
                texts[name] = stream.read().splitlines()
        dry = []
        for lines in texts.values():
            for line in lines:
                cells = [c.strip() for c in line.strip().strip("|").split("|")]
                if len(cells) > 3 and cells[0] == "regression_dry":
                    try:
                        dry.append(float(cells[3]))
                    except ValueError:
                        pass
        if len(dry) >= 3:
            mid = sorted(dry)[len(dry) // 2]
            w("**Read the dry-bed celerities of the short case with care.** Over all %d sweep runs "
              "of `regression_dry` the front celerity lies between %.2f and %.2f m/s (median %.2f): "
              "over its 2 m between the first and the last gauge one gauge sample (0.01 s) is "
              "about 1 %% of the travel time, and the rest of the spread is the thin front's "
              "particle-scale unsteadiness (tips detaching, docs/theory.md *Probes*): a change in "
              "that column smaller than the spread is not a trend. The wet bore, the plateau and "
              "the profile RMS are steadier." % (
                  len(dry), min(dry), max(dry), mid))
            w("")
        for name in files:
            lines = texts[name]
            title = lines[0].lstrip("# ").strip() if lines else name
            w("### %s" % title)
            w("")
            for line in lines[1:]:
                if line.startswith("!["):
                    link = re.search(r"\(([^)]+)\)", line)
                    if link:
                        line = line.replace(link.group(0), "(sweeps/%s)" % link.group(1))
                w(line)
            w("")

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
        """Statements built from the numbers of this report (each says what limits the number)."""
        out = []
        pct = lambda v, r: "%+.1f %%" % rel_err(v, r) if v is not None else "–"  # noqa: E731

        # --- dry bed, SPH: celerity, equivalent friction, free-slip comparison
        dry = []
        for t in (1, 2, 3):
            m, r = self.metrics(t)["sph"], references(t)
            if m and m["u_us7"] is not None and m["arr_us1"] is not None:
                f_eq = ref.equivalent_friction(plan.TESTS[t]["d0"], 2.0, 13.85, m["arr_us1"], m["arr_us7"],
                                               plan.THRESHOLD)
                dry.append((t, m, r, f_eq))
        if dry:
            text = ("**Dry-bed front, SPH: too slow.** Eq. (10) celerities US1→US7 (sustained arrivals) "
                    "%s m/s for tests %s, against %s m/s for Ritter at the 1 cm threshold (2 c0 = %s) "
                    "and %s m/s for the Whitham/Chanson front with the flume's f = 0.02. Read as a "
                    "friction front, the SPH fronts correspond to Darcy f = %s. The SPH bed has no "
                    "friction term; the retardation is the no-slip wall (Adami ghost velocities) "
                    "with the viscous + Smagorinsky stress acting on a tip only one or two particles "
                    "thick." % (
                        ", ".join("%.2f" % m["u_us7"] for _t, m, _r, _f in dry),
                        ", ".join(str(t) for t, *_ in dry),
                        ", ".join("%.2f" % r["u_us7"] for _t, _m, r, _f in dry),
                        ", ".join("%.2f" % r["two_c0"] for _t, _m, r, _f in dry),
                        ", ".join("%.2f" % r["friction_u"] for _t, _m, r, _f in dry),
                        ", ".join("%.3f" % f if f else "–" for *_x, f in dry)))
            fs = self.data.get("sph-t1-freeslip")
            if fs is not None and fs.ok:
                cel = fs.sustained_celerities().get("US7")
                err = measure.profile_error(fs)
                base = self.metrics(1)["sph"]
                text += (" Evidence: test 1 with `SPH/Wall condition = free-slip` (same resolution) "
                         "gives %.2f m/s (%s against Ritter at 1 cm, instead of %s) and a profile RMS "
                         "of %.4f m instead of %.4f m." % (
                             cel, pct(cel, references(1)["u_us7"]), pct(base["u_us7"], references(1)["u_us7"]),
                             err["rms"] if err else float("nan"), base["rms"] or float("nan")))
            law, smooth_u = [], None
            for tag, ks in plan.WALL_LAW_RUNS:
                run = self.data.get("sph-t1" + tag)
                if run is None or not run.ok:
                    continue
                sus, first = run.sustained_arrivals(), run.arrivals()
                if not (sus.get("US1") and sus.get("US7")):
                    continue
                f_eq = ref.equivalent_friction(plan.TESTS[1]["d0"], 2.0, 13.85, sus["US1"], sus["US7"],
                                               plan.THRESHOLD)
                gap = max(abs(sus[g] - first[g]) / first[g] for g in sus if sus.get(g) and first.get(g))
                err = measure.profile_error(run)
                u = 11.85 / (sus["US7"] - sus["US1"])
                if smooth_u is None or ks < smooth_u[0]:
                    smooth_u = (ks, u)
                law.append("k_s = %g mm: %.2f m/s, f = %s, profile RMS %.4f m, first-crossing and "
                           "sustained arrivals within %.1f %%" % (
                               1e3 * ks, u,
                               "%.4f" % f_eq if f_eq else "–", err["rms"] if err else float("nan"),
                               100 * gap))
            if law:
                own = [ref.wall_law_friction_factor(smooth_u[1], h, smooth_u[0]) for h in (0.02, 0.10)]
                text += (" With the log-law wall model (`SPH/Wall condition = log-law`, docs/theory.md) "
                         "test 1 gives: " + "; ".join(law) + ". The wall law's own Darcy f for a layer "
                         "2-10 cm deep at the front's speed (the tip region) is %.3f-%.3f at k_s = "
                         "%g mm." % (min(own), max(own), 1e3 * smooth_u[0]))
            outside = [t for t, m, r, _f in dry if not (r["friction_u"] <= m["u_us7"] <= r["two_c0"])]
            text += (" The seed reports measured and SPH fronts slower than 2 c0 as well, and calls its "
                     "SPH celerity 'precise' by comparison with design formulas.")
            if outside:
                text += (" Against theory the coarse tsunamix SPH front is below the band [friction "
                         "front, 2 c0] in test%s %s, so the dry-bed celerity target is not met there." % (
                             "s" if len(outside) > 1 else "", ", ".join(str(t) for t in outside)))
            out.append(text)
        early = [t for t in (1, 2, 3) if (self.metrics(t)["sph"] or {}).get("early")]
        if early:
            out.append(
                "**Dry-bed arrivals, SPH: single particles ahead of the front.** In tests %s the first "
                "crossing of 1 cm at some gauges came from a few isolated particles running ahead of "
                "the water body (one-sample spikes in the gauge plots; first crossings even out of "
                "order, a downstream gauge before an upstream one). The report therefore also gives "
                "*sustained* arrivals (depth above the threshold for ≥ 0.1 s, about one sample of the "
                "flume's 12.5 Hz sensors) and uses them for the celerities, Figs. 5 and 9 and the "
                "targets; the first-crossing values, the seed's and CONTRACT's definition, are in the "
                "tables. profile.csv is written at the first crossing at US7, i.e. before the water "
                "body gets there." % ", ".join(str(t) for t in early))
        conv = sorted((r["dx"], r["rms"]) for r in self.conv_rows if r["mode"] == "sph" and r["rms"] is not None)
        if len(conv) >= 2:
            falling = all(conv[i][1] < conv[i + 1][1] for i in range(len(conv) - 1))
            out.append(
                "**Profile convergence, SPH.** Test 1's RMS distance to Ritter at 10, 15, 20 particles "
                "over d0 is %s m: it %s. What limits it at these resolutions is not the upstream "
                "fan (x < 2 m, followed within a few mm, Fig. 4) but the lagging tip and the water piled up "
                "behind it (profile above Ritter between the dam and 8 m, below it beyond: the seed's "
                "own verdict for d0 = 0.40 m, 'a little higher, front steeper'), i.e. the wall "
                "shear above, which does not fall with dx at 10-20 particles over d0. The SWE, "
                "frictionless, converges at first order (table). The paper's resolution is 80 "
                "particles over d0 (`--resolution paper`, a cluster job).%s" % (
                    ", ".join("%.4f" % e for _dx, e in reversed(conv)),
                    "falls as the resolution rises" if falling else "does **not** fall as the resolution rises",
                    self.loglaw_convergence_text()))
        # --- wet bed
        wet = [(t, self.metrics(t)["sph"], references(t)) for t in (4, 5, 6)]
        wet = [(t, m, r) for t, m, r in wet if m and m["u_us7"] is not None]
        if wet:
            out.append(
                "**Wet-bed bore, SPH.** Celerity US1→US7 against Stoker: %s (tests %s; target 2 %%); "
                "plateau (mean over US2–US4) against h2: %s. Limits: the still water is %s particle "
                "layers, so the bore toe and the layer it runs over lie within one kernel support "
                "(2l = 4.2 dx); the lattice rounds d0 to whole layers (%s m). The seed found its "
                "plateau 'slightly lower than theory, especially for d0 = 0.82 m'." % (
                    ", ".join(pct(m["u_us7"], r["U"]) for _t, m, r in wet),
                    ", ".join(str(t) for t, *_ in wet),
                    ", ".join(pct(m["plateau"], r["h2"]) for _t, m, r in wet),
                    ", ".join(str(self.data["sph-t%d" % t].run.meta["still_layers"]) for t, _m, _r in wet),
                    ", ".join("%.3f" % (self.data["sph-t%d" % t].run.meta["layers"] *
                                        self.data["sph-t%d" % t].run.meta["dx"]) for t, _m, _r in wet)))
        heads = []
        for t in (4, 5, 6):
            d = self.data.get("sph-t%d" % t)
            if d is None or not d.ok:
                continue
            h2 = references(t)["h2"]
            bh = [measure.bore_head(d, g) for g in ("US2", "US3", "US4", "US7")]
            bh = [b for b in bh if b and b["after"] is not None]
            sw = [measure.still_water(d, g) for g in ("US2", "US3", "US4", "US7")]
            sw = [v for v in sw if v and v["before"] is not None]
            if bh:
                heads.append((t, h2, bh, sw))
        if heads:
            out.append(
                "**Wet-bed bore head, SPH: above the plateau.** The peak depth within 1 s of the "
                "bore's arrival at US2–US7 is %s against Stoker's h2 (%s); the mean over the "
                "second after that is %s. Stoker's bore is a jump with no head; the SPH bore "
                "carries a head above its own plateau that does not decay between US2 and "
                "US7 (a breaking bore's roller: bore Froude numbers U/sqrt(g h0) of %s here, "
                "resolved with 2 particle layers of still water). Wave loads depend on it: the "
                "structures' design checks (docs/theory.md) use the simulated depth, so they see "
                "the head, where a Stoker-based design value would not. The seed found its "
                "plateau slightly *below* theory near the front for d0 = 0.82 m; without its "
                "data this report cannot say which is nearer the flume." % (
                    "; ".join("test %d: %.3f–%.3f m" % (t, min(b["peak"] for b in bh),
                                                       max(b["peak"] for b in bh)) for t, _h2, bh, _s in heads),
                    ", ".join("%.3f" % h2 for _t, h2, _b, _s in heads),
                    "; ".join("%.3f–%.3f m" % (min(b["after"] for b in bh), max(b["after"] for b in bh))
                              for _t, _h2, bh, _s in heads),
                    ", ".join("%.1f" % (references(t)["U"] / math.sqrt(ref.G * plan.TESTS[t]["h0"]))
                              for t, *_r in heads)))
            sw_all = [(t, s_) for t, _h2, _b, s_ in heads if s_]
            if sw_all:
                out.append(
                    "**Still water before the bore, SPH: a few millimetres high.** The gauges read "
                    "%s m at t = 0 and %s m in the 0.5 s before the bore arrives (US2–US7), against "
                    "h0 = 0.05 m: the two-layer still water slowly thickens while it waits. The cause "
                    "is not established; the likely one is that the lattice starts with "
                    "hydrostatic densities for a continuum, while with two layers on the wall "
                    "particles the kernel sums at the free surface and the wall are not the "
                    "continuum's, so the layer relaxes to a slightly lower density (an "
                    "initial relaxation run, or a layer of 4+ particles, would show it). The arrival threshold h0 + 1 cm is measured from the nominal h0, so "
                    "the rise brings the crossing forward by a fraction of the bore's rise time "
                    "(< 0.01 s at these bore speeds)." % (
                        "%.4f" % min(v["initial"] for _t, s_ in sw_all for v in s_),
                        "%.4f–%.4f" % (min(v["before"] for _t, s_ in sw_all for v in s_),
                                       max(v["before"] for _t, s_ in sw_all for v in s_))))
        f9 = []
        for d0, test in ((0.40, 4), (0.63, 5), (0.82, 6)):
            for h0 in plan.FIG9_H0:
                key = "-t%d" % test if h0 == 0.05 else "-t%d-f9-h%03d" % (test, round(h0 * 1000))
                ds, dw = self.data.get("sph" + key), self.data.get("swe" + key)
                if ds is None or not ds.ok:
                    continue
                U = ref.stoker_states(d0, h0)[2]
                us = ds.sustained_celerities().get("US7")
                uw = dw.sustained_celerities().get("US7") if dw is not None and dw.ok else None
                if us is not None:
                    f9.append((d0, h0, rel_err(us, U), rel_err(uw, U) if uw else None, ds))
        if f9:
            worst = max(f9, key=lambda r: abs(r[2]))
            d0, h0, es, ew, ds = worst
            meta = ds.run.meta if ds.run else {}
            out.append(
                "**Fig. 9, SPH: the largest deviation.** Among the %d SPH bores of Fig. 9 the "
                "largest celerity error against Stoker is d0 = %.2f m, h0 = %.2f m: %+.1f %% "
                "(SWE at the same point %s; the other SPH points %s). That run has dx = %.3g m "
                "(%d layers of still water), a %g m reservoir%s and h0/d0 = %.3f%s; %s" % (
                    len(f9), d0, h0, es, "%+.1f %%" % ew if ew is not None else "–",
                    ", ".join("%+.1f %%" % r[2] for r in f9 if r is not worst) or "–",
                    meta.get("dx", float("nan")), round(h0 / meta["dx"]) if meta.get("dx") else 0,
                    meta.get("reservoir", float("nan")),
                    " (a celerity-only run: the reflection from the back wall can slow a bore, "
                    "not speed one up)" if meta.get("group") == "fig9" else "", h0 / d0,
                    ", close to 0.138 where the flow at the dam turns from critical to subcritical"
                    if h0 / d0 > 0.09 else "",
                    "its resolution series is under *Convergence* (wet bed)."
                    if (abs(d0 - plan.TESTS[plan.WET_CONV["test"]]["d0"]) < 1e-9 and
                        abs(h0 - plan.WET_CONV["h0"]) < 1e-9) else
                    "no convergence series exists for it (the wet series under *Convergence* is "
                    "d0 = %.2f m on h0 = %.2f m), so whether the %+.1f %% is discretisation error "
                    "is not established by this report." % (
                        plan.TESTS[plan.WET_CONV["test"]]["d0"], plan.WET_CONV["h0"], es)))
        falls = []
        for t in (1, 2, 3):
            for tag in ("", "-loglaw"):
                d = self.data.get("sph-t%d%s" % (t, tag))
                fb = measure.front_fallback(d) if d is not None and d.ok else None
                if fb:
                    falls.append((t, tag, fb))
        if falls:
            out.append(
                "**Dry fronts in `front.csv`.** The front is the downstream end of the main water "
                "body (fluid particles with ≥ 5 fluid neighbours, no gap > 2l behind them; "
                "docs/theory.md, *Probes*). Particles that leave the body as spray are not the "
                "front, so the front may step back when a thin tip detaches: the largest step "
                "back in one sample is %s. Earlier tsunamix versions took the largest x of any "
                "particle with three neighbours and jumped back by up to 1.15 m." % (
                    ", ".join("%.3f m (test %d%s, t = %.2f s)" % (fb["jump"], t, tag and " " + tag[1:], fb["t"])
                              for t, tag, fb in falls)))
        short = table2_metrics(self.data.get("sph-t6-ch14"), 6)
        longer = self.metrics(6)["sph"]
        if short and longer:
            r6 = references(6)
            h_short = short["velocity"]["depth"] if short.get("velocity") else None
            h_long = longer["velocity"]["depth"] if longer.get("velocity") else None
            out.append(
                "**Wet-bed channel end.** With `Channel end = open` at 14 m, as in "
                "cases/dam_break/test4-6, the SPH still water drains over the end (a free overfall) "
                "and a negative wave runs upstream at sqrt(g h0) = 0.7 m/s: h0 falls to about half at "
                "US4–US7 before the bore arrives. Test 6 on the 14 m channel (run sph-t6-ch14): "
                "celerity %s, depth at US7 at 9.6 s %s against Stoker; on the %g m channel used for "
                "all wet runs here (gauges unchanged, both modes): %s and %s. The SWE's outflow "
                "boundary keeps still water at rest, so it does not show the effect; the seed's SPH "
                "channel was 64 m long." % (
                    pct(short["u_us7"], r6["U"]), pct(h_short, r6["vel_h"]), plan.WET_CHANNEL,
                    pct(longer["u_us7"], r6["U"]), pct(h_long, r6["vel_h"])))
        for test in (3, 6):
            m = self.metrics(test)["sph"]
            r = references(test)
            if m and m.get("velocity"):
                v = m["velocity"]
                seed = ("the flume's boundary layer was 0.05 m thick with a nearly uniform velocity "
                        "above (seed Fig. 6)" if test == 3 else
                        "the seed's SPH matched the measured profile below z = 0.07 m (Fig. 10)")
                out.append(
                    "**Velocity profile, test %d.** SPH depth-averaged u at US7 = %.2f m/s against "
                    "%.2f (%s), depth %s against theory, %d levels over the depth; near-bed u = "
                    "%.2f m/s at z = %.3f m, surface u = %.2f m/s: the sheared layer fills the whole "
                    "depth, where %s. A boundary layer a few particles thick cannot be resolved with "
                    "dx = %.3g m, and the no-slip wall's shear (see the dry-bed front) keeps growing "
                    "it; the seed gives resolution as the reason for its own mismatch." % (
                        test, v["mean"], r["vel_u"], pct(v["mean"], r["vel_u"]),
                        pct(v["depth"], r["vel_h"]), len(v["z"]), v["bottom"], float(v["z"][0]),
                        v["top"], seed, 2 * float(v["z"][0])))
        # --- SWE
        swe = [(t, self.metrics(t)["swe"], references(t)) for t in plan.TESTS]
        swe = [(t, m, r) for t, m, r in swe if m and m["u_us7"] is not None]
        if swe:
            worst = max(abs(rel_err(m["u_us7"], r["U"] if plan.TESTS[t]["h0"] else r["u_us7"])) for t, m, r in swe)
            out.append(
                "**SWE.** The 1D shallow-water solver reproduces Ritter and Stoker to %.2f %% in "
                "celerity and < 0.5 %% of d0 in profile RMS, converging with the cell size: it solves "
                "exactly the equations those solutions solve. With f = 0.02 its dry-bed fronts agree "
                "with the Whitham/Chanson friction model (Fig. 5), an independent check of both. Its "
                "limits are physical, not numerical: depth-averaged (no velocity profile, one u at "
                "US7) and hydrostatic (the column collapse of Martin & Moyce runs far ahead of the "
                "data)." % worst)
        # --- experiments
        mm_rows = [(p, mm_value(self.mm, "Z", p), mm_model(self.data.get("sph-martin-moyce"), "Z", p))
                   for p in (1.5, 3.0)]
        h_rows = [(p, mm_value(self.mm, "H", p), mm_model(self.data.get("sph-martin-moyce"), "H", p))
                  for p in (1.0, 2.0, 3.0, 4.2)]
        if all(v is not None for _p, _e, v in mm_rows):
            out.append(
                "**Martin & Moyce.** SPH front ahead of the measured one by %s at T = 1.5 and 3: the "
                "simulated release is instantaneous, the membrane of the experiment is not (an offset "
                "also seen in published simulations of this test). The residual column height, "
                "which the release hardly affects, agrees within %.0f %%." % (
                    ", ".join(pct(v, e) for _p, e, v in mm_rows),
                    max(abs(rel_err(v, e)) for _p, e, v in h_rows if v is not None and e)))
        jan = self.data.get("sph-janosi")
        if jan is not None and jan.ok:
            lags, stoker_lead = [], []
            for k, t in enumerate(self.jan["times"]):
                if self.jan["bore"][k] is not None:
                    stoker_lead.append(38 + 100 * self.jan["U"] * t - self.jan["bore"][k])
                prof = figures.janosi_profile(jan, t)
                if prof is not None and self.jan["bore"][k] is not None:
                    b = bore_position(prof[0] * 100, prof[1] * 100, self.jan["half"] * 100)
                    if b is not None:
                        lags.append(b - self.jan["bore"][k])
            if lags:
                out.append(
                    "**SPHERIC Test 5.** The SPH bore is %.0f–%.0f cm ahead of the photographed one "
                    "(Stoker: %.0f–%.0f cm ahead), about %.2f s of gate opening at the bore speed: the "
                    "experiment's gate is lifted in a finite time. The SPH surface has a hump behind "
                    "the bore front as the photographs have; a gauge line sees one surface per x, so "
                    "the overturning jet of the photographs cannot be matched point by point." % (
                        min(lags), max(lags), min(stoker_lead), max(stoker_lead),
                        np.mean(lags) / 100.0 / self.jan["U"]))
        return out

    def missing_section(self):
        w = self.w
        res = plan.RESOLUTIONS[self.resolution]
        w("## Not covered, or weak")
        w("")
        items = [
            "The seed's LCH-EPFL measurements (its Figs. 4-10) are not available as numbers: "
            "tsunamix is compared with the theory the paper uses, and with two other experiments.",
            "Fig. 5 of the seed compares with design-practice celerity formulas (Wüthrich et al. 2018 "
            "and others) whose coefficients and depth definitions it does not print; they are not "
            "reproduced.",
        ]
        if not res["paper"]:
            items.append(
                "Resolution: coarse only in this report (SPH 16-33 particles over d0; the paper has "
                "80-164). `--resolution medium` (twice finer) and `paper` (dx = 0.005 m, 50 m "
                "reservoir, c0 = 125 m/s; about 10^5 core-seconds per test) are defined but were not run.")
        fig9 = sorted((d0, h0) for d0, h0, _dx in res["fig9_sph"])
        items.append(
            "Fig. 9 in SPH: h0 = 0.05 m for all d0 (as the seed), plus %s. h0 = 0.01 m needs "
            "dx ≤ 0.01 m (one layer) — about 8 times the cost of a coarse test — and h0 = 0.03 m for "
            "d0 = 0.63, 0.82 m dx = 0.015 m; SWE covers all twelve." % ", ".join(
                "d0 = %.2f/h0 = %.2f m" % p for p in fig9))
        if len(self.wet_convergence_rows()) >= 3:
            n, n1, n2, c1, c2 = self.wet_layer_costs()
            items.append("The wet-bed resolution series is the bore on h0 = %.2f m at %s particles "
                         "over d0 (celerity only); test 4 itself (h0 = 0.05 m, %d layers) has no "
                         "series: %d and %d layers of still water cost %.1f and %.1f times its run." % (
                             plan.WET_CONV["h0"], ", ".join(str(r["layers"]) for r in self.wet_convergence_rows()),
                             n, n1, n2, c1, c2))
        else:
            items.append("The resolution series is for test 1 (dry) only; no wet-bed convergence series.")
        levels = []
        for test in (3, 6):
            v = (self.metrics(test)["sph"] or {}).get("velocity") or {}
            levels.append("%d (test %d)" % (len(v["z"]) if v.get("z") is not None else 0, test))
        left_out = [t for t in (1, 3, 4, 6) if t not in plan.SEED_SCHEME_TESTS]
        if left_out:
            items.append("The seed's scheme as printed is run for tests %s only: test %s in "
                         "symplectic Euler (two force evaluations per step, about 36 min of one "
                         "core for test 6) was left out of this report's plan." % (
                             ", ".join(str(t) for t in plan.SEED_SCHEME_TESTS),
                             ", ".join(str(t) for t in left_out)))
        items.append("The SPH velocity profiles have %s levels over the depth at this resolution." %
                     " and ".join(levels))
        items.append("SPH runs use a shortened reservoir (8-10 m); its effect is quantified with the "
                     "SWE (*Reservoir length*) and masked out of the profile RMS.")
        items.append("The Table 2 comparisons are 2D (the seed's model); the 3D SPH is exercised here "
                     "by SPHERIC Test 2 only%s, and the 2D (plan-view) SWE not at all (its tests: "
                     "docs/swe.md §6)." % ("" if self.spheric_results() else " (not run for this page)"))
        vr = os.path.join(self.out_dir, "vertical_release.json")
        if os.path.isfile(vr):
            try:
                import json
                with open(vr, encoding="utf-8") as stream:
                    vr_version = json.load(stream).get("version", "?")
            except (OSError, ValueError):
                vr_version = "?"
            items.append("The vertical release (the flume's generation, seed eq. 8) is compared with "
                         "the dam break on its own page, [vertical_release.md](vertical_release.md), "
                         "made by `scripts/validation/vertical_release.py` at tsunamix %s, not at "
                         "this report's version." % vr_version)
        for _k, dx, _e, res, _s in self.spheric_results():
            t_run = res["t_range"][1]
            if t_run < 6.0 - 1e-9:
                wall = self.data[_k].record.get("wall_seconds")
                items.append("SPHERIC Test 2 at dx = %.3g m covers the record's first %g s of 6 s (the "
                             "first impact, the quasi-steady push and the water's return from the far "
                             "wall%s); two spacings give no observed order, so its loads carry no "
                             "uncertainty band." % (
                                 dx, t_run, "; the 6 s would take about %.1f h of one core here" %
                                 (wall / t_run * 6.0 / 3600.0) if wall else ""))
        sweeps_dir = os.path.join(self.out_dir, "sweeps")
        have_sweeps = os.path.isdir(sweeps_dir) and any(f.endswith(".md") for f in os.listdir(sweeps_dir))
        hd = self.headline["data"]
        long_ok = getattr(self.data.get("coupled-t1-40s"), "ok", False)
        shapes_ok = any(getattr(self.data.get("sph-t%d%s" % (test, tag)), "ok", False)
                        for tag, test, _extra in plan.SHAPE_RUNS)
        missing = [m for m, have in (("the seed's 40 s runs", long_ok),
                                     ("the front shapes of its Figs. 3 and 7", shapes_ok)) if not have]
        loads_ok = any(getattr(self.data.get(k), "ok", False) for k in figures.LOAD_STYLE)
        bore_ok = any(getattr(self.data.get(k), "ok", False) for k in figures.LOAD_MORE_STYLE[6])
        if loads_ok:
            if not bore_ok:
                missing.append("wet-bed bores on a structure")
        else:
            missing.insert(0, "the 2D bore on a block (cases/structures/)")
        items.append("Not in this report yet: %s%s%s." % (
                         "the coupled SWE–SPH mode's Table 2 comparisons beyond test 1 (at 5 mm%s%s; the "
                         "other tests coupled: their own tests and docs/performance.md), " % (
                             " and over 40 s" if long_ok else "",
                             "; tests 3 and 6 coupled appear only as the block's loads" if bore_ok else "")
                         if hd is not None and hd.ok else
                         "the coupled SWE–SPH mode (its own tests and docs/performance.md), ",
                         "sweeps of the full Table 2 tests (those above use the quick-regression "
                         "cases)" if have_sweeps else
                         "parameter sweeps (`scripts/validate --sweep`; none committed under sweeps/)",
                         "".join(", " + m for m in missing)))
        if long_ok:
            items.append("The 40 s run is test 1 only, at the coarse spacing, on the 14 m channel "
                         "(the seed's was 64 m): beyond the gauges the flow leaves the SPH through "
                         "its open end.")
        for text in items:
            w("* " + text)
        w("")

    def regression_section(self):
        w = self.w
        w("## Quick regression")
        w("")
        w("`tests/cli/validation_regression.sh` (ctest `cli.validation_regression`, label quick, "
          "about 30 s on one core) runs `cases/validation/regression_{dry,wet}.prm` — tests 1 and 4 "
          "shrunk to a 3 m reservoir and gauges at 2, 3, 4 m, dx = 0.025 m — and checks arrival "
          "times (±(2 % + 0.02 s)) and eq. (10) celerities (±3 %) against "
          "`tests/cli/validation_regression.json`, the wet bore against Stoker within 5 %, the dry "
          "front below 2 c0, and mass. Regenerate the stored values with "
          "`TSUNAMIX_UPDATE_REFERENCE=1` after an intended change of the SPH results.")
        w("")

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
            size = s.get("particles") if run.mode != "swe" else s.get("cells")
            w("| %s | %s | %s | %.4g | %s | %s | %s | %s | %s | %s |" % (
                key, run.mode, run.meta.get("group", ""), run.meta.get("dx", float("nan")),
                "%g" % run.meta["reservoir"] if "reservoir" in run.meta else "–",
                fmt(s.get("end_time"), 2), size if size is not None else "–", s.get("steps", "–"),
                fmt(wall, 0), (d.status if d is not None else "not run") +
                (" (reused)" if rec.get("reused") else "")))
        w("")
        walls = sorted(((d.record.get("wall_seconds") or 0.0, k) for k, d in self.data.items()
                        if d is not None and d.ok), reverse=True)[:4]
        w("Total wall time of these runs: %.0f s (%.1f min). The dearest: %s; `--only KEY,...` "
          "runs a subset, `--list` names them." % (
              total, total / 60.0, ", ".join("`%s` (%.0f s)" % (k, t) for t, k in walls)))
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
