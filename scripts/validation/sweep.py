"""Parameter sweeps (`scripts/validate --sweep "SPH/Smagorinsky constant=0.1,0.17,0.25"`).

A sweep runs chosen tests of the validation suite (Table 2 tests 1-6 at the
chosen resolution, or the short quick-regression cases `regression_dry` and
`regression_wet`) once per value of one parameter (any parameter that
`tsunamix run -s` takes), measures each run with the report's own metrics
and writes, into REPORT/sweeps/:

* <slug>.md: a table of the metrics against the parameter, with the run
  keys and the version that made them;
* <slug>.png: each metric against the parameter, one panel per metric.

Metrics: dry beds: eq. (10) celerity of the first and last gauge from
sustained arrivals, its Chanson-equivalent Darcy f, the RMS distance to
Ritter at the profile time, the gap between first-crossing and sustained
arrivals; wet beds: the bore celerity (sustained arrivals) against Stoker,
the plateau depth against Stoker's h2 and its RMS to Stoker.
"""

import math
import os
import re

from . import measure, plan
from . import reference as ref

REGRESSION = {
    # end: past the arrival at R4 also on rough or slow variants
    "regression_dry": dict(case="cases/validation/regression_dry.prm", d0=0.40, h0=0.0, end=2.2),
    "regression_wet": dict(case="cases/validation/regression_wet.prm", d0=0.40, h0=0.05, end=2.3),
}


def parse(spec):
    """"PATH=v1,v2,..." -> (PATH, [values as given])."""
    if "=" not in spec:
        raise ValueError('--sweep wants "Section/Name=v1,v2,...", got %r' % spec)
    name, values = spec.split("=", 1)
    vals = [v.strip() for v in values.split(",") if v.strip()]
    if not name.strip() or len(vals) < 2:
        raise ValueError("--sweep %r: a parameter and at least two values" % spec)
    return name.strip(), vals


def slug(name):
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-")


def runs(name, values, tests, res):
    """The sweep's plan.Run objects (keys sweep-<slug>-<test>-<value>)."""
    out = []
    for test in tests:
        for v in values:
            tag = "-%s-%s" % (slug(name), slug(v) or "0")
            if test in REGRESSION:
                spec = REGRESSION[test]
                run = plan.Run("sweep-%s%s" % (test, tag), "sph", spec["case"],
                               [("Output/Checkpoint interval", "0"), ("End time", "%g" % spec["end"])],
                               dict(test=test, d0=spec["d0"], h0=spec["h0"], group="sweep", cost=1.0))
            else:
                run = plan.table2_sph(int(test), res, tag=tag)
                run.key = "sweep-t%s%s" % (test, tag)
                run.meta["group"] = "sweep"
            run.overrides.append((name, v))
            run.meta["sweep"] = (name, v)
            out.append(run)
    return out


def metrics(data):
    """The sweep's metrics of one run (None entries where the run lacks them)."""
    d0, h0 = data.d0, data.h0
    pos = data.gauge_positions()
    names = list(pos)
    first, last = names[0], names[-1]
    sus, arr = data.sustained_arrivals(), data.arrivals()
    m = {}
    if sus.get(first) is not None and sus.get(last) is not None:
        m["celerity"] = (pos[last] - pos[first]) / (sus[last] - sus[first])
    gaps = [abs(sus[g] - arr[g]) / arr[g] for g in names if sus.get(g) and arr.get(g)]
    m["arrival_gap_pct"] = 100 * max(gaps) if gaps else None
    err = measure.profile_error(data)
    m["profile_rms"] = err["rms"] if err else None
    if h0 > 0:
        m["plateau"] = measure.plateau_depth(data, pos[first], pos[last])
    elif "celerity" in m:
        m["darcy_f"] = ref.equivalent_friction(d0, pos[first], pos[last], sus[first], sus[last],
                                               plan.THRESHOLD)
    return m


LABELS = {"celerity": "eq. (10) celerity, sustained arrivals (m/s)",
          "darcy_f": "Chanson-equivalent Darcy f",
          "profile_rms": "RMS to Ritter/Stoker at the profile time (m)",
          "arrival_gap_pct": "max |sustained - first crossing| / arrival (%)",
          "plateau": "plateau depth behind the bore (m)"}


def write(name, values, tests, data, report_dir, version):
    """REPORT/sweeps/<slug>.md and .png; returns the markdown path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = os.path.join(report_dir, "sweeps")
    os.makedirs(out, exist_ok=True)
    s = slug(name)
    rows = []
    for test in tests:
        for v in values:
            key = [k for k, d in data.items() if d.run and d.run.meta.get("sweep") == (name, v)
                   and str(d.run.meta.get("test")) == str(test)]
            d = data[key[0]] if key else None
            rows.append((test, v, key[0] if key else "–", metrics(d) if d is not None and d.ok else {}))
    keys = [k for k in LABELS if any(r[3].get(k) is not None for r in rows)]
    md = ["# Sweep of `%s`" % name, "",
          "Made by `scripts/validate --sweep \"%s=%s\" --sweep-tests %s` at %s." % (
              name, ",".join(values), ",".join(str(t) for t in tests), version), "",
          "| test | %s | run | %s |" % (name, " | ".join(LABELS[k] for k in keys)),
          "|---|---|---|%s" % ("---|" * len(keys))]
    for test, v, key, m in rows:
        md.append("| %s | %s | %s | %s |" % (test, v, key, " | ".join(
            ("%.4g" % m[k]) if m.get(k) is not None else "–" for k in keys)))
    md += ["", "![%s](%s.png)" % (name, s), ""]
    if keys:
        fig, axes = plt.subplots(1, len(keys), figsize=(3.2 * len(keys), 3.0), squeeze=False)
        for ax, k in zip(axes[0], keys):
            for test in tests:
                pts = [(float(v), m[k]) for t, v, _key, m in rows
                       if t == test and m.get(k) is not None and _is_number(v)]
                if pts:
                    ax.plot(*zip(*pts), "o-", label="test %s" % test)
            ax.set_xlabel(name, fontsize=7)
            ax.set_title(LABELS[k], fontsize=7)
            ax.grid(alpha=0.3)
            ax.tick_params(labelsize=7)
        axes[0][0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, s + ".png"), dpi=110)
        plt.close(fig)
    path = os.path.join(out, s + ".md")
    with open(path, "w", encoding="utf-8") as stream:
        stream.write("\n".join(md))
    return path


def _is_number(v):
    try:
        return math.isfinite(float(v))
    except ValueError:
        return False
