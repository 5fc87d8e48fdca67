import os, sys, numpy as np, matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from validation import reference as ref
d = sys.argv[2]; out = sys.argv[1]
g = np.genfromtxt(d + "/gauges.csv", delimiter=",", names=True)
h2, u2, U = ref.stoker_states(0.4, 0.05)
fig, ax = plt.subplots(figsize=(11, 7))
names = ["G10", "G15", "G20", "G25", "G30", "G35", "G40"]
for i, n in enumerate(names):
    x = 1 + 0.5 * i
    ax.plot(g["t"], g[n] / h2 + i * 0.8, "k", lw=1)
    ax.axhline(1 + i * 0.8, color="r", lw=0.5)
    ax.axvline(x / U, ymin=0, ymax=1, color="0.8", lw=0.5)
    ax.text(0.02, 1 + i * 0.8, n)
ax.set_xlabel("t (s)"); ax.set_ylabel("h/h2 (offset 0.8 per gauge)")
plt.savefig(out, dpi=90)
