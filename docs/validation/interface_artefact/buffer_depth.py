#!/usr/bin/python3
"""The inlet buffer's depth h_d (top active inlet particle + dx/2) and velocity in each
field snapshot of a run.sh run (1 s apart), against Ritter at x_i; and the fluid depth
(top particle + dx/2) in bins of 2 dx at x_i + 0..0.3 m. usage: buffer_depth.py RUN DX [XI]"""
import sys
import h5py
import numpy as np
sys.path.insert(0, __file__.rsplit('/', 1)[0])
from analyse import ritter  # noqa: E402

run, dx = sys.argv[1], float(sys.argv[2])
xi = float(sys.argv[3]) if len(sys.argv) > 3 else -1.2
offs = [0.02, 0.06, 0.124, 0.2, 0.3]
print('  t   h_d(buffer) U_b   q_b    ritter_h ritter_q  h_d-ritter | fluid depth - ritter at x_i + ' +
      ' '.join('%.3f' % o for o in offs))
for i in range(0, 100):
    try:
        f = h5py.File('%s/fields/particles_%06d.h5' % (run, i), 'r')
    except OSError:
        break
    X = f['position'][:]; V = f['velocity'][:]; K = f['kind'][:]
    b = K == 3
    if not b.any():
        continue
    hd = X[b, 1].max() + dx / 2
    ub = V[b, 0].mean()
    hr, ur = ritter(xi, float(i))
    row = []
    for o in offs:
        m = (K == 0) & (np.abs(X[:, 0] - (xi + o)) < dx)
        row.append(X[m, 1].max() + dx / 2 - float(ritter(xi + o, float(i))[0]) if m.any() else np.nan)
    print('%4.1f  %.4f  %.4f %.4f  %.4f  %.4f   %+.4f  | ' % (i, hd, ub, hd * ub, hr, hr * ur, hd - hr) +
          ' '.join('%+.4f' % v for v in row))
