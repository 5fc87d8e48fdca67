#!/usr/bin/python3
"""Depth excess over Ritter (m) at each gauge of a run.sh run, 0.5 s means. usage: series.py RUN_DIR"""
import sys
import numpy as np
sys.path.insert(0, __file__.rsplit('/', 1)[0])
from analyse import ritter, read, gauge_positions  # noqa: E402

run = sys.argv[1]
pos = gauge_positions(run)
gn, G = read(run + '/gauges.csv')
qn, Q = read(run + '/discharge.csv')
t = G[:, 0]
print('depth excess (m), 0.5 s means; columns: ' + ' '.join('%s@%.3f' % (n, pos[n]) for n in gn[1:]))
for a in np.arange(0.0, t[-1], 0.5):
    m = (t >= a) & (t < a + 0.5)
    row = [(G[m, k] - ritter(pos[n], t[m])[0]).mean() for k, n in enumerate(gn) if k > 0]
    print('%4.1f ' % a + ' '.join('%+.4f' % v for v in row))
print('discharge / Ritter - 1, 0.5 s means')
for a in np.arange(0.0, t[-1], 0.5):
    m = (Q[:, 0] >= a) & (Q[:, 0] < a + 0.5)
    row = []
    for k, n in enumerate(qn):
        if k == 0:
            continue
        h, u = ritter(pos[n], Q[m, 0])
        row.append(Q[m, k].mean() / max((h * u).mean(), 1e-9) - 1)
    print('%4.1f ' % a + ' '.join('%+.4f' % v for v in row))
