#!/usr/bin/python3
"""Per-x-bin state of the SPH particles in one field snapshot: depth (top fluid/inlet
particle + dx/2), depth-mean u, u near the bed and near the surface, bed pressure over
rho0 g h (hydrostatic = 1), density excess, kinds. usage: bins.py RUN_DIR INDEX DX [x0 x1]"""
import sys
import h5py
import numpy as np
sys.path.insert(0, __file__.rsplit('/', 1)[0])
from analyse import ritter  # noqa: E402

run, idx, dx = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
x0, x1 = (float(sys.argv[4]), float(sys.argv[5])) if len(sys.argv) > 5 else (-1.4, 0.2)
f = h5py.File('%s/fields/particles_%06d.h5' % (run, idx), 'r')
t = idx * 1.0  # Output/Field interval = 1 s (run.sh)
X = f['position'][:]; V = f['velocity'][:]; K = f['kind'][:]; P = f['pressure'][:]; Rho = f['density'][:]
print('t=%.3f kinds:' % t, {int(k): int((K == k).sum()) for k in np.unique(K)})
print('   x     kinds    h     h_rit   dh    Umean  U_rit  u_bed  u_top  p_bed/rho g h  rho-1000')
w = dx
for xc in np.arange(x0 + w / 2, x1, w * (2 if dx < 0.015 else 1)):
    m = (np.abs(X[:, 0] - xc) < w / 2) & ((K == 0) | (K == 3))   # fluid (0) and inlet (3)
    if not m.any():
        continue
    ks = ''.join(str(int(k)) for k in sorted(set(K[m])))
    z = X[m, 1]  # 2D: (x, z, 0)
    u = V[m, 0]
    h = z.max() + dx / 2
    hr, ur = ritter(xc, t)
    zb = z < 1.5 * dx
    zt = z > h - 1.5 * dx
    pb = P[m][zb].mean() / (1000 * 9.81 * h) if zb.any() else np.nan
    print('%6.3f %6s %.4f %.4f %+.4f %.3f %.3f %.3f %.3f %.3f %.2f' % (
        xc, ks, h, hr, h - hr, u.mean(), ur, u[zb].mean(), u[zt].mean(), pb, Rho[m].mean() - 1000))
