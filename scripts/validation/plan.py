"""The runs of the validation suite, per resolution.

Every run is a case file (cases/dam_break/test*.prm or cases/validation/*.prm)
plus `-s` overrides, so that any run of the report can be repeated by hand
with the command that runs.md / the run's validate.json records.

Resolution levels (scripts/validate --resolution):

  coarse  SPH dry beds: 20 particles over d0 (dx = d0/20; 0.02 m for d0 = 0.40).
          SPH wet beds: dx = h0/2 = 0.025 m (the lattice holds round(h0/dx)
          layers of still water, so dx must divide h0: 2 layers).
          Speed of sound 10 x 2 sqrt(g d0); reservoir shortened to 8-10 m
          (see RESERVOIR). SWE: 1D, cells of 0.02 m, the paper's 50 m reservoir.
  medium  twice finer in SPH (40 particles over d0; dx = 0.0125 m wet) and SWE.
  paper   the seed paper's Table 1: dx = 0.005 m, c0 = 125 m/s, 50 m reservoir
          (a cluster job: about 10^5 core-seconds per test).
"""

import math

G = 9.81
GAUGES = [("US1", 2.0), ("US2", 10.10), ("US3", 12.10), ("US4", 13.10), ("US5", 13.35),
          ("US6", 13.60), ("US7", 13.85)]
THRESHOLD = 0.01  # m, Gauges/Arrival threshold (the seed's definition)

# Seed paper Table 2.
TESTS = {
    1: dict(d0=0.40, h0=0.00, case="cases/dam_break/test1_dry_d040.prm"),
    2: dict(d0=0.63, h0=0.00, case="cases/dam_break/test2_dry_d063.prm"),
    3: dict(d0=0.82, h0=0.00, case="cases/dam_break/test3_dry_d082.prm"),
    4: dict(d0=0.40, h0=0.05, case="cases/dam_break/test4_wet_d040.prm"),
    5: dict(d0=0.63, h0=0.05, case="cases/dam_break/test5_wet_d063.prm"),
    6: dict(d0=0.82, h0=0.05, case="cases/dam_break/test6_wet_d082.prm"),
}
# Vertical velocity profiles at US7 (seed Figs. 6 and 10).
VELOCITY_TIME = {3: 9.1, 6: 9.6}
# Fig. 9: still water depths of the experiment.
FIG9_H0 = [0.01, 0.03, 0.05, 0.10]

# SPH reservoir length (m) at coarse/medium. Checked with the SWE solver
# (cheap, scripts/validate runs the check as the "swe-tN-Lshort" runs): with
# 8 m the reflection of the negative wave from the back wall has not reached
# the channel (x >= 0) when the front reaches US7; tests 3 and 6 need 10 m so
# that it has not reached US7 at t = 9.1 / 9.6 s either. 4 m is enough for the
# arrival times alone (used for the extra Fig. 9 runs).
RESERVOIR = {1: 8.0, 2: 8.0, 3: 10.0, 4: 8.0, 5: 8.0, 6: 10.0}
RESERVOIR_CELERITY_ONLY = 4.0

# Wet beds: the channel is extended from 14 m to 24 m (gauges unchanged). With
# `Channel end = open` SPH removes the particles past the end, a free overfall:
# the still water drains and a negative wave runs upstream at sqrt(g h0)
# (0.7 m/s), which at 14 m lowered h0 at US4-US7 by half before the bore came
# (first coarse runs). At 24 m it reaches US7 after 14 s, past every end time.
# The seed's SPH channel was 64 m long for the same reason; its flume held the
# still water with a downstream weir.
WET_CHANNEL = 24.0

MM_A = 0.05715  # Martin & Moyce column width a (2.25 in), m

# SPH/Wall condition = log-law runs of test 1: (tag, k_s in m); the first is the flume's
# smooth PVC bed (a few micrometres), the others rough beds.
WALL_LAW_RUNS = [("-loglaw", 2e-6), ("-ks01mm", 1e-4), ("-ks1mm", 1e-3), ("-ks5mm", 5e-3)]
# Test 1 with the log-law wall (smooth bed) at these particles over d0 besides the
# suite's 20: the resolution series of the wall-model issue (the no-slip one is
# conv_sph_layers)
LOGLAW_CONV_LAYERS = (10, 15)
# The log-law wall (smooth) with the mixing-length outer layer (SPH/Outer layer model,
# docs/theory.md W6): test 1, and tests 3 and 6 for the velocity profiles of Figs. 6 and 10.
OUTER_LAYER_TESTS = (1, 3, 6)

# The seed's SPH scheme as far as its text says (eqs. 1-7, explicit time integration,
# no density diffusion term, no-slip smooth floor), for the "seed scheme" column.
SEED_SCHEME = [("SPH/Time integrator", "symplectic euler"), ("SPH/Density diffusion", "false"),
               ("SPH/Wall condition", "no-slip"), ("SPH/Lone particle pressure floor", "false")]
SEED_SCHEME_TESTS = (1, 3, 4)  # 6 (36 min of one core, symplectic Euler) not on this machine this time
# The front shapes of the seed's Figs. 3 (dry bed) and 7 (wet bed, h0 = 0.05 m): the
# particles near the front at these times, from field output (the suite's other runs
# write none). (tag, test, extra overrides); each is its Table 2 run with fields, to 6 s.
SHAPE_TIMES = (2.0, 4.0, 6.0)
SHAPE_RUNS = [("-shape", 1, []), ("-loglaw-shape", 1, [("SPH/Wall condition", "log-law"),
                                                       ("SPH/Equivalent sand roughness", "2e-06")]),
              ("-shape", 4, [])]

# A wet-bed convergence series: the bore of d0 = 0.40 m on h0 = 0.10 m (a point of the
# seed's Fig. 9; celerity-only runs, 4 m reservoir) at these particles over d0. The spacing
# must divide d0 and h0 into whole layers, at least two of still water; 16 (dx = 0.025 m)
# is the Fig. 9 run itself. Cheap: the coarse end of what the bore needs.
WET_CONV = dict(test=4, h0=0.10, layers=[8, 12, 16, 20])

# Loads on a structure (the structures issue): the block of cases/structures/ hit by test
# 1's surge, in coupled mode at three spacings (the 50 m reservoir in the SWE keeps them
# cheap), and SPH-only at the case's own spacing beside the coarsest.
LOAD_CASES = dict(coupled="cases/structures/block_test1_coupled.prm",
                  sph="cases/structures/block_test1_dry_d040.prm")
LOAD_SPACINGS = (0.04, 0.02, 0.04 / 3)
LOAD_FIELDS_END = 5.8
LOAD_BLOCK = (11.0, 11.4, 0.0, 0.2)  # the block's outline in the cases (x0, x1, z0, z1), m
# The same block under the other two surges of the cases/structures/ README: test 3's dry
# surge (d0 = 0.82 m) and test 6's bore (d0 = 0.82 m on h0 = 0.05 m), coupled, each at two
# spacings: (test, case, spacings, key of a spacing). Test 6 at 2 and 3 layers of still
# water: its case's 5 (dx = 0.01 m) costs about an hour of one core.
LOAD_MORE = [(3, "cases/structures/block_test3_coupled.prm", (0.041, 0.0205),
              lambda dx: "n%d" % round(0.82 / dx)),
             (6, "cases/structures/block_test6_coupled.prm", (0.025, 0.05 / 3),
              lambda dx: "h%d" % round(0.05 / dx))]

# SPHERIC Test 2 (Kleefsman et al. 2005; cases/structures/spheric_test2.prm), 3D: the
# case's 0.04 m over the record's 6 s, and 0.04 / 1.5 m (the box 6 lattice sites high, as
# 0.16 m is 4 at 0.04) over its first 2.5 s, which hold the first impact, the
# quasi-steady push and the return of the wave from the far wall. (spacing, end time).
SPHERIC_CASE = "cases/structures/spheric_test2.prm"
SPHERIC_RUNS = [(0.04, 6.0), (0.04 / 1.5, 2.5)]

# The seed's 40 s of flow (its runs' length; its figures stop at 10 s): test 1 in coupled
# mode, the 50 m reservoir in the SWE, the SPH over the channel, against the SWE alone
# (frictionless and with the flume's f = 0.02) over the same 40 s.
LONG_END = 40.0
LONG_CASE = "cases/multiscale/test1_dry_d040.prm"

RESOLUTIONS = {
    "coarse": dict(dry_layers=20, wet_dx=0.025, swe_cell=0.02,
                   conv_sph_layers=[10, 15], conv_swe_cells=[0.08, 0.04, 0.01],
                   # (d0, h0, dx): SPH runs of Fig. 9 besides h0 = 0.05 (dx divides h0)
                   fig9_sph=[(0.40, 0.10, 0.025), (0.63, 0.10, 0.025), (0.82, 0.10, 0.025),
                             (0.40, 0.03, 0.015)],
                   mm_dx=MM_A / 20, mm_cell=MM_A / 40, jan_dx=0.0075, jan_cell=0.0025,
                   paper=False),
    "medium": dict(dry_layers=40, wet_dx=0.0125, swe_cell=0.01,
                   conv_sph_layers=[10, 15, 20, 30], conv_swe_cells=[0.08, 0.04, 0.02, 0.005],
                   fig9_sph=[(0.40, 0.10, 0.025), (0.40, 0.03, 0.015), (0.82, 0.10, 0.025)],
                   mm_dx=MM_A / 40, mm_cell=MM_A / 80, jan_dx=0.00375, jan_cell=0.00125,
                   paper=False),
    "paper": dict(dry_layers=None, wet_dx=0.005, swe_cell=0.005,
                  conv_sph_layers=[20, 40], conv_swe_cells=[0.08, 0.04, 0.02, 0.01],
                  fig9_sph=[(d0, h0, 0.005) for d0 in (0.40, 0.63, 0.82) for h0 in (0.01, 0.03, 0.10)],
                  mm_dx=MM_A / 80, mm_cell=MM_A / 160, jan_dx=0.0025, jan_cell=0.000625,
                  paper=True),
}


class Run:
    """One tsunamix run: case file + overrides, and what the report needs to know about it."""

    def __init__(self, key, mode, case, overrides, meta, extend=False):
        self.key = key
        self.mode = mode
        self.case = case
        self.overrides = list(overrides)  # [(path, value)], applied in order
        self.meta = dict(meta)
        self.extend = extend  # resume with a later end time until the last gauge is reached

    def override(self, path, default=None):
        for name, value in reversed(self.overrides):
            if name == path:
                return value
        return default

    @property
    def end_time(self):
        return float(self.override("End time"))

    def effective_overrides(self):
        """The overrides with one entry per parameter (the last value given wins)."""
        last = {}
        for name, value in self.overrides:
            last[name] = str(value)
        seen, out = set(), []
        for name, _ in self.overrides:
            if name not in seen:
                seen.add(name)
                out.append((name, last[name]))
        return out

    def spec(self):
        return {"key": self.key, "mode": self.mode, "case": self.case,
                "overrides": [[k, v] for k, v in self.effective_overrides()]}

    def cost_estimate(self):
        """Rough relative cost (particle- or cell-steps) to order the queue: dearest first."""
        return float(self.meta.get("cost", 1.0))


def c0_of(d0):
    return math.sqrt(G * d0)


def sound_speed(d0, paper):
    """Numerical speed of sound: the paper's 125 m/s, else 10 x 2 sqrt(g d0) rounded up."""
    return 125.0 if paper else float(math.ceil(10.0 * 2.0 * c0_of(d0)))


def stoker_celerity(d0, h0):
    from .reference import stoker_states
    return stoker_states(d0, h0)[2]


def sph_end_time(d0, h0, x_last, extra=0.0):
    """End time just past the expected arrival at the last gauge (runs are extended if short).

    Dry bed: the coarse SPH front decelerates to about half of 2 c0 on average
    over the 14 m (measured: test 1 at 20 particles over d0 reached US3 at
    5.6 s); wet bed: the bore runs at Stoker's U.
    """
    if h0 > 0.0:
        return round(1.08 * x_last / stoker_celerity(d0, h0) + 0.3 + extra, 2)
    speed = 0.5 * 2.0 * c0_of(d0)
    return round(1.05 * x_last / speed + 0.3 + extra, 2)


def lattice_dx(length, target):
    """Largest spacing <= target that divides `length` into whole layers."""
    return length / math.ceil(length / target - 1e-9)


def common_sph(dx, c0, reservoir, end):
    return [("SPH/Particle spacing", "%.10g" % dx), ("SPH/Speed of sound", "%g" % c0),
            ("Dam break/Reservoir length", "%g" % reservoir), ("End time", "%g" % end),
            ("Output/Field interval", "0"), ("Output/Checkpoint interval", "0")]


def table2_sph(test, res, dx=None, tag=""):
    spec = TESTS[test]
    d0, h0 = spec["d0"], spec["h0"]
    paper = res["paper"]
    if dx is None:
        if paper:
            dx = 0.005
        elif h0 > 0.0:
            dx = res["wet_dx"]
        else:
            dx = d0 / res["dry_layers"]
    reservoir = 50.0 if paper else RESERVOIR[test]
    end = sph_end_time(d0, h0, GAUGES[-1][1])
    if test in VELOCITY_TIME:
        end = max(end, VELOCITY_TIME[test] + 0.05)
    if paper:
        end = 10.0
    c0 = sound_speed(d0, paper)
    over = common_sph(dx, c0, reservoir, end) + [("Gauges/Velocity profile interval", "0.1")]
    if h0 > 0.0:
        over.append(("Dam break/Channel length", "%g" % WET_CHANNEL))
    n_fluid = (round(d0 / dx) * round(reservoir / dx) + round(h0 / dx) * round(WET_CHANNEL / dx))
    steps = end / (0.2 * 2.1 * dx / (c0 + 2.0 * c0_of(d0)))
    meta = dict(test=test, d0=d0, h0=h0, dx=dx, reservoir=reservoir, group="table2",
                cost=n_fluid * steps, layers=round(d0 / dx), still_layers=round(h0 / dx))
    key = "sph-t%d%s" % (test, tag)
    return Run(key, "sph", spec["case"], over, meta, extend=True)


def table2_swe(test, res, cell=None, reservoir=50.0, friction=0.0, tag=""):
    spec = TESTS[test]
    d0, h0 = spec["d0"], spec["h0"]
    cell = cell or res["swe_cell"]
    end = VELOCITY_TIME.get(test, 0.0) + 0.2
    end = max(end, 1.3 * GAUGES[-1][1] / (stoker_celerity(d0, h0) if h0 > 0 else
                                          (2.0 * c0_of(d0) - 3.0 * math.sqrt(G * THRESHOLD))))
    if friction > 0.0:
        end = max(end, 9.0)
    over = [("Mode", "swe"), ("Dimension", "1"), ("SWE/Cell size", "%g" % cell),
            ("SWE/Darcy friction factor", "%g" % friction),
            ("Dam break/Reservoir length", "%g" % reservoir), ("End time", "%g" % round(end, 1)),
            ("Output/Field interval", "0.1" if test in VELOCITY_TIME else "0"),
            ("Output/Checkpoint interval", "0")]
    if h0 > 0.0:
        over.append(("Dam break/Channel length", "%g" % WET_CHANNEL))
    meta = dict(test=test, d0=d0, h0=h0, dx=cell, reservoir=reservoir, friction=friction,
                group="table2", cost=(reservoir + 14.0) / cell * end / (0.5 * cell / 6.0))
    return Run("swe-t%d%s" % (test, tag), "swe", spec["case"], over, meta, extend=True)


def wet_celerity_run(mode, d0, h0, res, dx=None):
    """Extra wet-bed run of Fig. 9 (arrival times only: short reservoir in SPH)."""
    test = {0.40: 4, 0.63: 5, 0.82: 6}[d0]
    tag = "-f9-h%03d" % round(h0 * 1000)
    if mode == "swe":
        run = table2_swe(test, res, tag=tag)
        run.overrides += [("Dam break/Still water depth", "%g" % h0), ("Output/Field interval", "0"),
                          ("End time", "%g" % round(1.3 * 13.85 / stoker_celerity(d0, h0), 1))]
    else:
        run = table2_sph(test, res, dx=dx, tag=tag)
        reservoir = 50.0 if res["paper"] else RESERVOIR_CELERITY_ONLY
        run.overrides += [("Dam break/Still water depth", "%g" % h0),
                          ("Dam break/Reservoir length", "%g" % reservoir),
                          ("Gauges/Velocity profile interval", "0"),
                          ("End time", "%g" % sph_end_time(d0, h0, GAUGES[-1][1]))]
        run.meta["reservoir"] = reservoir
        n_fluid = round(d0 / dx) * round(reservoir / dx) + round(h0 / dx) * round(WET_CHANNEL / dx)
        run.meta["cost"] = n_fluid * run.end_time / (0.2 * 2.1 * dx / (sound_speed(d0, res["paper"]) + 6))
    run.meta.update(h0=h0, group="fig9")
    return run


def build(resolution, modes):
    """All runs of one resolution for the modes asked for ('sph', 'swe')."""
    res = RESOLUTIONS[resolution]
    runs = []
    if "swe" in modes:
        for test in TESTS:
            runs.append(table2_swe(test, res))
            # The SPH runs' shortened reservoir, to show what it changes.
            runs.append(table2_swe(test, res, reservoir=(50.0 if res["paper"] else RESERVOIR[test]),
                                   tag="-Lshort"))
            runs[-1].meta["group"] = "reservoir"
            if TESTS[test]["h0"] == 0.0:
                # Bed friction of the flume, f = 0.02 (seed: "f approximately 0.02").
                runs.append(table2_swe(test, res, friction=0.02, tag="-f002"))
                runs[-1].meta["group"] = "friction"
        for cell in res["conv_swe_cells"]:
            run = table2_swe(1, res, cell=cell, tag="-dx%g" % cell)
            run.overrides.append(("Output/Field interval", "0"))
            run.meta["group"] = "convergence"
            runs.append(run)
        for d0 in (0.40, 0.63, 0.82):
            for h0 in FIG9_H0:
                if h0 != 0.05:
                    runs.append(wet_celerity_run("swe", d0, h0, res))
        runs.append(martin_moyce("swe", res))
        runs.append(janosi("swe", res))
    if "sph" in modes:
        for test in TESTS:
            runs.append(table2_sph(test, res))
        if res["dry_layers"]:
            layers = res["conv_sph_layers"]
        else:
            layers = res["conv_sph_layers"]
        for n in layers:
            if not res["paper"] and n == res["dry_layers"]:
                continue
            run = table2_sph(1, res, dx=TESTS[1]["d0"] / n, tag="-n%d" % n)
            run.meta["group"] = "convergence"
            runs.append(run)
        for d0, h0, dx in res["fig9_sph"]:
            runs.append(wet_celerity_run("sph", d0, h0, res, dx=dx))
        if not res["paper"]:
            d0, h0 = TESTS[WET_CONV["test"]]["d0"], WET_CONV["h0"]
            have = {round(d0 / dx) for dd, hh, dx in res["fig9_sph"] if dd == d0 and hh == h0}
            for n in WET_CONV["layers"]:
                if n in have:
                    continue
                run = wet_celerity_run("sph", d0, h0, res, dx=d0 / n)
                run.key += "-n%d" % n
                run.meta["group"] = "convergence_wet"
                runs.append(run)
        # Test 6 on the case's own 14 m open channel: the still water drains over the end
        # (see WET_CHANNEL); kept to show the effect.
        run = table2_sph(6, res, tag="-ch14")
        run.overrides.append(("Dam break/Channel length", "14"))
        run.meta["group"] = "channel"
        runs.append(run)
        # Test 1 with free-slip walls (SPH/Wall condition, no wall shear): how much of the dry
        # front's lag is the no-slip bed.
        run = table2_sph(1, res, tag="-freeslip")
        run.overrides.append(("SPH/Wall condition", "free-slip"))
        run.meta["group"] = "wall"
        runs.append(run)
        # The log-law wall model (docs/theory.md, Wall model): test 1 on a smooth PVC bed (k_s = 2 um) and on
        # rough beds (k_s = 1, 5 mm), and tests 3, 4, 6 on the smooth bed.
        for tag, ks in WALL_LAW_RUNS:
            run = table2_sph(1, res, tag=tag)
            run.overrides += [("SPH/Wall condition", "log-law"),
                              ("SPH/Equivalent sand roughness", "%g" % ks)]
            run.meta["group"] = "wall"
            run.meta["ks"] = ks
            runs.append(run)
        if not res["paper"]:
            for n in LOGLAW_CONV_LAYERS:
                run = table2_sph(1, res, dx=TESTS[1]["d0"] / n, tag="-loglaw-n%d" % n)
                run.overrides += [("SPH/Wall condition", "log-law"),
                                  ("SPH/Equivalent sand roughness", "%g" % WALL_LAW_RUNS[0][1])]
                run.meta["group"] = "convergence_loglaw"
                runs.append(run)
        for test in (3, 4, 6):  # 3 and 6: the velocity profiles of Figs. 6 and 10
            run = table2_sph(test, res, tag="-loglaw")
            run.overrides += [("SPH/Wall condition", "log-law"),
                              ("SPH/Equivalent sand roughness", "%g" % WALL_LAW_RUNS[0][1])]
            run.meta["group"] = "wall"
            runs.append(run)
        for test in OUTER_LAYER_TESTS:
            run = table2_sph(test, res, tag="-loglaw-ml")
            run.overrides += [("SPH/Wall condition", "log-law"),
                              ("SPH/Equivalent sand roughness", "%g" % WALL_LAW_RUNS[0][1]),
                              ("SPH/Outer layer model", "mixing-length")]
            run.meta["group"] = "wall"
            runs.append(run)
        # The seed's scheme as printed (the report's "The seed's scheme against
        # tsunamix's"): its symplectic-Euler integrator (kick, then drift), no density
        # diffusion (the seed has none), its no-slip smooth floor; the same tests as the default column, so the table shows what each of
        # tsunamix's departures (Verlet leapfrog, delta-SPH) buys.
        for test in SEED_SCHEME_TESTS:
            run = table2_sph(test, res, tag="-seed")
            run.overrides += SEED_SCHEME
            run.meta["group"] = "seed_scheme"
            runs.append(run)
        for tag, test, extra in SHAPE_RUNS:
            run = table2_sph(test, res, tag=tag)
            run.meta["cost"] *= SHAPE_TIMES[-1] / run.end_time
            run.overrides += extra + [("End time", "%g" % SHAPE_TIMES[-1]),
                                      ("Output/Field interval", "0.5")]
            run.extend = False
            run.meta["group"] = "shape"
            runs.append(run)
        runs.append(martin_moyce("sph", res))
        runs.append(janosi("sph", res))
    if "sph" in modes and not res["paper"]:
        runs += load_runs()
    if not res["paper"]:
        # the SWE's 40 s runs with the SWE runs, the coupled one with the SPH runs
        runs += [r for r in long_runs(res) if ("swe" if r.mode == "swe" else "sph") in modes]
    return runs


def spheric_key(dx):
    return "sph-spheric-dx%03d" % round(1000 * dx)


def _overlap_fit(dx, interface=None):
    """Overrides that fit a coupled case's overlap to the spacing dx: the overlap must hold
    the kernel support and the inlet buffer, 2 l + 5 dx (the cases' 0.3 m is enough down to
    dx = 0.024 m), and the interface x_i (the case's, when given) must be a whole number of
    spacings from the dam (the nearest such point is taken)."""
    need = (2 * 2.1 + 5) * dx
    out = [("Coupling/Overlap width", "%g" % (math.ceil(need / 0.1 - 1e-9) * 0.1))] if need > 0.3 else []
    if interface is not None:
        fitted = round(interface / dx) * dx
        if abs(fitted - interface) > 1e-9:
            out.append(("Coupling/Interface position", "%.10g" % fitted))
    return out


def load_runs():
    """The block of cases/structures/: coupled at LOAD_SPACINGS, SPH-only at 0.04 m."""
    out = []
    common = [("End time", "8"), ("Output/Field interval", "0"), ("Output/Checkpoint interval", "0")]
    for dx in LOAD_SPACINGS:
        n = round(TESTS[1]["d0"] / dx)
        out.append(Run("coupled-block-n%d" % n, "coupled", LOAD_CASES["coupled"],
                       [("SPH/Particle spacing", "%.10g" % dx)] + _overlap_fit(dx) + common,
                       dict(test=1, d0=TESTS[1]["d0"], h0=0.0, dx=dx, group="loads",
                            cost=(TESTS[1]["d0"] / dx) * (16.0 / dx) * 8.0 / (0.2 * 2.1 * dx / 44.0))))
    # the finest one again to LOAD_FIELDS_END with particle fields every 0.02 s: what loads the
    # block before the front's body reaches it (the report reads the particles near the block)
    dx = LOAD_SPACINGS[-1]
    n = round(TESTS[1]["d0"] / dx)
    out.append(Run("coupled-block-n%d-fields" % n, "coupled", LOAD_CASES["coupled"],
                   [("SPH/Particle spacing", "%.10g" % dx)] + _overlap_fit(dx) +
                   [("End time", "%g" % LOAD_FIELDS_END), ("Output/Field interval", "0.02"),
                    ("Output/Checkpoint interval", "0")],
                   dict(test=1, d0=TESTS[1]["d0"], h0=0.0, dx=dx, group="loads-fields",
                        cost=(TESTS[1]["d0"] / dx) * (16.0 / dx) * LOAD_FIELDS_END / (0.2 * 2.1 * dx / 44.0))))
    out.append(Run("sph-block-n10", "sph", LOAD_CASES["sph"], common,
                   dict(test=1, d0=TESTS[1]["d0"], h0=0.0, dx=0.04, group="loads", reservoir=50.0,
                        cost=10 * 1250 * 8.0 / (0.2 * 2.1 * 0.04 / 44.0))))
    for test, case, spacings, tag in LOAD_MORE:
        d0, h0 = TESTS[test]["d0"], TESTS[test]["h0"]
        for dx in spacings:
            out.append(Run("coupled-block-t%d-%s" % (test, tag(dx)), "coupled", case,
                           [("SPH/Particle spacing", "%.10g" % dx)] + _overlap_fit(dx, -2.46) + common,
                           dict(test=test, d0=d0, h0=h0, dx=dx, group="loads-more",
                                cost=(d0 / dx) * (16.0 / dx) * 8.0 / (0.2 * 2.1 * dx / 66.0))))
    for dx, end in SPHERIC_RUNS:
        out.append(Run(spheric_key(dx), "sph", SPHERIC_CASE,
                       [("SPH/Particle spacing", "%.10g" % dx), ("End time", "%g" % end),
                        ("Output/Field interval", "0"), ("Output/Checkpoint interval", "0")],
                       dict(dx=dx, group="spheric",
                            cost=1.3 * 0.55 / dx ** 3 * end / (0.2 * 2.1 * dx / 50.0))))
    return out


def long_runs(res):
    """Test 1 to the seed's 40 s: coupled, and the SWE alone (f = 0 and 0.02)."""
    d0 = TESTS[1]["d0"]
    dx = d0 / res["dry_layers"]
    over = [("SPH/Particle spacing", "%.10g" % dx), ("SPH/Speed of sound", "%g" % sound_speed(d0, False)),
            ("End time", "%g" % LONG_END), ("Output/Field interval", "0"),
            ("Output/Checkpoint interval", "0")]
    steps = LONG_END / (0.2 * 2.1 * dx / (sound_speed(d0, False) + 2.0 * c0_of(d0)))
    out = [Run("coupled-t1-40s", "coupled", LONG_CASE, over,
               dict(test=1, d0=d0, h0=0.0, dx=dx, reservoir=50.0, group="long",
                    cost=round(d0 / dx) * round(4.0 / dx) * steps))]
    for friction, tag in ((0.0, "-40s"), (0.02, "-f002-40s")):
        run = table2_swe(1, res, friction=friction, tag=tag)
        run.overrides += [("End time", "%g" % LONG_END), ("Output/Field interval", "0")]
        run.extend = False
        run.meta["group"] = "long"
        out.append(run)
    return out


def martin_moyce(mode, res):
    case = "cases/validation/martin_moyce_n2.prm"
    if mode == "swe":
        over = [("Mode", "swe"), ("Dimension", "1"), ("SWE/Cell size", "%.10g" % res["mm_cell"]),
                ("Output/Checkpoint interval", "0"), ("End time", "0.6")]
        dx = res["mm_cell"]
        cost = 1.5 / dx * 0.6 / (0.5 * dx / 3.0)
    else:
        dx = res["mm_dx"]
        over = [("SPH/Particle spacing", "%.10g" % dx), ("Output/Checkpoint interval", "0"),
                ("End time", "0.6")]
        cost = 2 * (MM_A / dx) ** 2 * 0.6 / (0.2 * 2.1 * dx / 27.0)
    return Run("%s-martin-moyce" % mode, mode, case, over,
               dict(group="martin_moyce", dx=dx, a=MM_A, cost=cost))


def janosi(mode, res):
    case = "cases/validation/spheric_test5_janosi.prm"
    if mode == "swe":
        dx = res["jan_cell"]
        over = [("Mode", "swe"), ("Dimension", "1"), ("SWE/Cell size", "%.10g" % dx),
                ("Output/Checkpoint interval", "0"), ("End time", "0.6")]
        cost = 1.9 / dx * 0.6 / (0.5 * dx / 2.0)
        h0 = 0.038
    else:
        dx = res["jan_dx"]
        over = [("SPH/Particle spacing", "%.10g" % dx), ("Output/Checkpoint interval", "0"),
                ("End time", "0.6")]
        cost = (0.38 * 0.15 + 1.5 * 0.038) / dx ** 2 * 0.6 / (0.2 * 2.1 * dx / 27.0)
        h0 = round(0.038 / dx) * dx
    return Run("%s-janosi" % mode, mode, case, over,
               dict(group="janosi", dx=dx, d0=round(0.15 / dx) * dx if mode == "sph" else 0.15,
                    h0=h0, cost=cost))
