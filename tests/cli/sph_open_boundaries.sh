#!/usr/bin/env bash
# SPH open boundaries (docs/theory.md, Open boundaries): inlet and outlet buffers on a 1 m channel.
#  - still water with an inlet and an outlet at its own depth: surface drift
#    < 0.5 dx over 10 s, no net creation;
#  - uniform subcritical (Fr 0.3) and supercritical (Fr 2) flow on a
#    free-slip bed, 10 flow-throughs: after the transient, depth within 1 dx and discharge
#    within 2 % at every gauge, inflow = outflow (no trend in the fluid mass);
#  - the mass ledger closes: fluid = initial + inflow - outflow;
#  - a wet dam break whose bore leaves through the outlet against the same
#    dam break in a long closed channel: reflected height < 5 % of the bore,
#    gauge depths within 3 % of d0 RMS;
#  - a dam break with a 0.5 m reservoir backed by an inlet at rest against the
#    same with a 3 m reservoir: the negative wave and the reflected bore leave
#    through the inlet (gauge depths within 3 % of d0 RMS, 5 % of d0 at most).
set -u
source "$(dirname "$(readlink -f "$0")")/../tools/cli_common.sh"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
cp "$src/tests/cli/open_channel.prm" oc.prm

run() { local d=$1; shift; "$exe" run oc.prm -o "$d" "$@" > "$d.log" 2>&1 || fail "$d: exit $?"; }
run still -s "End time=10"
run sub -s "End time=20" -s "Inflow/Velocity=0.3" -s "Outflow/Reference velocity=0.3" \
    -s "Dam break/Reservoir length=0.3" -s "Dam break/Channel length=0.3" \
    -s "Gauges/Positions=-0.2, -0.1, 0.1, 0.2"
# supercritical: the inflow enters a dry 1 m channel (no jump to wash out)
run super -s "End time=5" -s "Inflow/Velocity=2.0" -s "Outflow/Reference velocity=2.0" \
    -s "Outflow/Reference depth=0.1" -s "SPH/Speed of sound=30" -s "Dam break/Reservoir length=0" \
    -s "Dam break/Channel length=1.0" -s "Dam break/Still water depth=0" \
    -s "Gauges/Positions=0.2, 0.4, 0.6, 0.8"

# a bore leaving through the outlet, against the same dam break in a channel
# long enough to need none
# pair NAME CASE ARGS...: NAME_short = the case as it is, NAME_long = with ARGS
pair() {
  local name=$1 case=$2; shift 2
  cp "$src/tests/cli/$case" "$name.prm"
  "$exe" run "$name.prm" -o "${name}_short" > "${name}_short.log" 2>&1 || fail "${name}_short: exit $?"
  "$exe" run "$name.prm" -o "${name}_long" "$@" > "${name}_long.log" 2>&1 || fail "${name}_long: exit $?"
}
pair bore open_bore.prm -s "Dam break/Channel length=4.5" -s "Dam break/Channel end=wall"
/usr/bin/python3 - <<'PY' || fail "bore through the outlet"
import numpy as np
a = np.genfromtxt("bore_short/gauges.csv", delimiter=",", names=True)
b = np.genfromtxt("bore_long/gauges.csv", delimiter=",", names=True)
d0, h0 = 0.2, 0.05
smooth = lambda v: np.convolve(v, np.ones(10) / 10, mode="same")  # 0.1 s: the SPH noise
bad = []
for n in a.dtype.names[1:]:
    t = a["t"]
    arrival = t[np.argmax(b[n] > h0 + 0.01)]
    k = (t > arrival + 0.15) & (t < t[-1] - 0.05)   # behind the bore
    h2 = smooth(b[n])[k].mean()
    reflected = np.abs(smooth(a[n])[k] - smooth(b[n])[k]).max() / (h2 - h0)
    rms = np.sqrt(np.mean((a[n] - b[n]) ** 2)) / d0
    print("bore %s: plateau %.4f m, reflected height / bore height %.3f, RMS(short - long) / d0 %.4f"
          % (n, h2, reflected, rms))
    if reflected > 0.05:
        bad.append("%s: reflected %.3g of the bore" % (n, reflected))
    if rms > 0.03:
        bad.append("%s: RMS %.3g d0" % (n, rms))
for x in bad:
    print("FAIL", x)
raise SystemExit(1 if bad else 0)
PY

# waves leaving through an inlet: a short reservoir with an inlet at rest
# against a reservoir long enough that nothing comes back in the time
pair inlet open_inlet_wave.prm -s "Dam break/Reservoir length=3.0" -s "Dam break/Reservoir end=wall"
/usr/bin/python3 - <<'PY' || fail "waves through the inlet"
import numpy as np
a = np.genfromtxt("inlet_short/gauges.csv", delimiter=",", names=True)
b = np.genfromtxt("inlet_long/gauges.csv", delimiter=",", names=True)
d0 = 0.15
smooth = lambda v: np.convolve(v, np.ones(10) / 10, mode="same")
bad = []
for n in a.dtype.names[1:]:
    k = (a["t"] > 0.1) & (a["t"] < a["t"][-1] - 0.05)
    worst = np.abs(smooth(a[n])[k] - smooth(b[n])[k]).max() / d0
    rms = np.sqrt(np.mean((a[n] - b[n]) ** 2)) / d0
    print("inlet %s: RMS(short - long) / d0 %.4f, max |0.1 s mean difference| / d0 %.4f" % (n, rms, worst))
    if rms > 0.03 or worst > 0.05:
        bad.append("%s: RMS %.3g, max %.3g d0" % (n, rms, worst))
for x in bad:
    print("FAIL", x)
raise SystemExit(1 if bad else 0)
PY

/usr/bin/python3 - <<'PY' || fail "open-boundary checks"
import json
import numpy as np
dx, h0 = 0.01, 0.1
bad = []
def load(d):
    g = np.genfromtxt(d + "/gauges.csv", delimiter=",", names=True)
    q = np.genfromtxt(d + "/discharge.csv", delimiter=",", names=True)
    m = np.genfromtxt(d + "/mass.csv", delimiter=",", names=True)
    s = json.load(open(d + "/summary.json"))
    return g, q, m, s
def ledger(d, s):
    m = s["mass"]
    r = m["final"] - (m["initial"] + m["inflow"] - m["outflow"])
    # the ledger is exact (128-bit sums); the JSON doubles round each term
    if abs(r) > 1e-14 * max(m["initial"], m["inflow"], m["final"]):
        bad.append("%s: ledger off by %g kg" % (d, r))
# still water: drift of the surface (mean of the last second against the
# first second) < dx/2 at every gauge, no net creation
g, q, m, s = load("still")
ledger("still", s)
names = g.dtype.names[1:]
early, late = (g["t"] > 0.2) & (g["t"] < 1.2), g["t"] > 9.0
for n in names:
    drift = abs(g[n][late].mean() - g[n][early].mean())
    dev = abs(g[n][g["t"] > 0.2] - h0).max()
    print("still %s: drift %.2e m, max |h - h0| %.2e m" % (n, drift, dev))
    if drift > 0.5 * dx or dev > 0.5 * dx:
        bad.append("still %s: drift %.3g / deviation %.3g m > dx/2" % (n, drift, dev))
net = (m["fluid"][-1] - m["fluid"][0]) / m["fluid"][0]
print("still: net change of the fluid mass %.2e" % net)
if abs(net) > 0.01:
    bad.append("still: net creation %.3g" % net)
# uniform flows
for d, U, t0 in (("sub", 0.3, 4.0), ("super", 2.0, 1.5)):
    g, q, m, s = load(d)
    ledger(d, s)
    k = g["t"] > t0
    for n in g.dtype.names[1:]:
        dh = abs(g[n][k].mean() - h0)
        dq = abs(q[n][k].mean() / (h0 * U) - 1)
        print("%s %s: depth %.4f m (dev max %.4f), q / q0 - 1 = %+.4f" % (
            d, n, g[n][k].mean(), abs(g[n][k] - h0).max(), q[n][k].mean() / (h0 * U) - 1))
        if abs(g[n][k] - h0).max() > dx:
            bad.append("%s %s: depth off by more than dx" % (d, n))
        if dq > 0.02:
            bad.append("%s %s: discharge off by %.3g" % (d, n, dq))
    km = m["t"] > t0
    rin = np.polyfit(m["t"][km], m["inflow"][km], 1)[0] / 1000
    rout = np.polyfit(m["t"][km], m["outflow"][km], 1)[0] / 1000
    trend = np.polyfit(m["t"][km], m["fluid"][km], 1)[0] * (m["t"][km][-1] - m["t"][km][0]) / m["fluid"][km].mean()
    print("%s: inflow %.5f, outflow %.5f m^2/s (q0 %.4f), fluid mass trend %+.2e over the window" % (d, rin, rout, h0 * U, trend))
    if abs(rin / (h0 * U) - 1) > 0.02 or abs(rout / (h0 * U) - 1) > 0.02:
        bad.append("%s: inflow/outflow rate off" % d)
    if abs(trend) > 0.01:
        bad.append("%s: fluid mass trend %.3g" % (d, trend))
    if s["sizes"]["particles_created"] <= 0:
        bad.append("%s: no particles created" % d)
for b in bad:
    print("FAIL", b)
raise SystemExit(1 if bad else 0)
PY
echo "$fails failures"
[ $fails -eq 0 ]
