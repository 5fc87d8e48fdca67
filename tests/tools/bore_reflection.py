#!/usr/bin/env python3
"""A wet-bed bore reflected at the SPH end runs back through the interface
into the SWE (tests/cli/coupled_mode.sh). Arguments: run dir, x of the far
SWE gauge G1, x of the near SWE gauge G2 (G3 is in the SPH). Compares the
reflected height and celerity with Rankine-Hugoniot (u = 0 behind), and
the SPH plateau before and after the bore went through the interface (a
re-reflection would change it). Bounds: height 3 %, celerity and plateau
change as given by --celerity and --plateau (fractions)."""
import csv, sys, math
d = sys.argv[1]; X1, X2 = float(sys.argv[2]), float(sys.argv[3])
G = list(csv.DictReader(open(d + '/gauges.csv'))); Q = list(csv.DictReader(open(d + '/discharge.csv')))
t = [float(r['t']) for r in G]
def series(rows, g): return [float(r[g]) for r in rows]
h1g, h2g, h3g = series(G, 'G1'), series(G, 'G2'), series(G, 'G3')
q2 = series(Q, 'G2')
g = 9.81
def mean(v, t0, t1): s = [x for x, tt in zip(v, t) if t0 <= tt <= t1]; return sum(s) / len(s)
def crossing(v, level, after):
    for i in range(1, len(v)):
        if t[i] > after and v[i-1] < level <= v[i]:
            return t[i-1] + (level - v[i-1]) / (v[i] - v[i-1]) * (t[i] - t[i-1])
    return None
# incoming surge state (h1, u1) at G2 before the reflected bore
tr = crossing(h2g, 0.29, 6.0)
h1 = mean(h2g, tr - 2.0, tr - 0.5); u1 = mean(q2, tr - 2.0, tr - 0.5) / h1
# Rankine-Hugoniot, u = 0 behind: u1 = (h2 - h1) sqrt(g (h1 + h2) / (2 h1 h2))
lo, hi = h1, 3 * h1
for _ in range(200):
    m = 0.5 * (lo + hi)
    if (m - h1) * math.sqrt(g * (h1 + m) / (2 * h1 * m)) < u1: lo = m
    else: hi = m
h2 = 0.5 * (lo + hi); c = h1 * u1 / (h2 - h1)
mid = 0.5 * (h1 + h2)
t2 = crossing(h2g, mid, 6.0); t1 = crossing(h1g, mid, t2)
c_meas = (X2 - X1) / (t1 - t2)
h2_meas = mean(h2g, t2 + 0.5, t2 + 1.5)
tol_c = float(sys.argv[4]) if len(sys.argv) > 4 else 0.03
tol_p = float(sys.argv[5]) if len(sys.argv) > 5 else 0.05
fails = 0
ok = abs(h2_meas / h2 - 1) < 0.03
fails += not ok
print(("ok   " if ok else "FAIL ") + "reflected bore: h1 %.4f u1 %.4f, Rankine-Hugoniot h2 %.4f, measured %.4f (%.1f%%, < 3%%)" % (h1, u1, h2, h2_meas, 100*(h2_meas/h2-1)))
ok = abs(c_meas / c - 1) < tol_c
fails += not ok
print(("ok   " if ok else "FAIL ") + "reflected bore celerity: Rankine-Hugoniot %.3f m/s, measured %.3f (%.1f%%, < %g%%)" % (c, c_meas, 100*(c_meas/c-1), 100*tol_c))
# re-reflection at the interface: the SPH gauge G3 after the bore passed it
t3 = crossing(h3g, mid, 3.5)
plateau = mean(h3g, t3 + 0.5, t3 + 1.5); later = mean(h3g, t3 + 1.5, t[-1])
change = abs(later - plateau) / (h2 - h1)
ok = change < tol_p
fails += not ok
print(("ok   " if ok else "FAIL ") + "SPH plateau behind the bore %.4f, after it went through the interface %.4f: change %.1f%% of the bore height (< %g%%)" % (plateau, later, 100 * change, 100 * tol_p))
sys.exit(1 if fails else 0)
