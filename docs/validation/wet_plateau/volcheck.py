"""Probe bias: gauge depth vs the particle-volume depth sum(V_j)/w over |x - x_g| < w/2."""
import sys, glob, re, numpy as np, h5py
d = sys.argv[1]; dx = float(sys.argv[2]) if len(sys.argv) > 2 else 0.0125
g = np.genfromtxt(d + "/gauges.csv", delimiter=",", names=True)
xml = open(d + "/fields/particles.xmf").read()
times = [float(t) for t in re.findall(r'Time Value="([^"]+)"', xml)]
files = sorted(glob.glob(d + "/fields/particles_*.h5"))
pos = {"G10": 1.0, "G15": 1.5, "G20": 2.0, "G25": 2.5, "G30": 3.0, "G35": 3.5, "G40": 4.0}
w = 0.2
for t, f in zip(times, files):
    if t < 1.99:
        continue
    with h5py.File(f, "r") as h:
        x = h["position"][:, 0]; z = h["position"][:, 1]; rho = h["density"][:].ravel(); k = h["kind"][:].ravel()
    fl = k == 0
    k_t = int(np.argmin(np.abs(g["t"] - t)))
    out = []
    for n, xg in pos.items():
        m = fl & (np.abs(x - xg) < w / 2)
        hv = np.sum(dx * dx * 1000.0 / rho[m]) / w
        # gauge depth: mean of the probe over the bin is not available; use the gauge itself
        out.append("%s probe %.4f vol %.4f (%+.1f%%)" % (n, g[n][k_t], hv, 100 * (g[n][k_t] / hv - 1)))
    print("t=%.2f " % t + " | ".join(out))
