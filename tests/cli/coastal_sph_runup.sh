#!/usr/bin/env bash
# The SPH over a beach (cases/coastal/sph_solitary_beach.prm, Geometry =
# bathymetry in Mode = sph): a solitary wave of H/d = 0.05 on a 1:5 beach,
# 20 particles over the depth, run to 3.2 s (the run-up peaks near 2.8 s).
# Its maximum run-up must lie within 20 % below the law R/d = 2.831
# sqrt(cot beta) (H/d)^(5/4) (Synolakis 1987) and below the 1D SWE twin's
# (sph_solitary_beach_swe.prm, 5 mm cells), the crest at the beach's toe
# within 10 % of the SWE's, the initial surface at x = -4 m within 5 % of
# the wave's; runup.csv must start at the
# still shoreline within half a spacing in z and reach summary.json's maximum; no
# particle is lost. A short run on 1 rank against 2 ranks, and one
# stopped on 1 rank and resumed on 3: runup.csv and gauges.csv bitwise. And
# the 3D SPH over the same beach as a raster (a short run).
set -u
source "$2/tests/tools/cli_common.sh"
sph=$src/cases/coastal/sph_solitary_beach.prm
swe=$src/cases/coastal/sph_solitary_beach_swe.prm
"$exe" run "$sph" -s "End time=3.2" -s "Output/Field interval=0" -o sph > sph.log 2>&1 ||
  { echo "FAIL sph run"; tail sph.log; exit 1; }
"$exe" run "$swe" -s "End time=3.2" -s "Output/Field interval=0" -o swe > swe.log 2>&1 ||
  { echo "FAIL swe run"; tail swe.log; exit 1; }
python3 - <<'PY' || fails=$((fails+1))
import csv, json, math
d, H, cot, dx = 0.2, 0.01, 5.0, 0.01
law = d * 2.831 * math.sqrt(cot) * (H / d) ** 1.25
a = json.load(open("sph/summary.json")); b = json.load(open("swe/summary.json"))
R, Rs = a["runup"]["max"], b["runup"]["max"]
# the SPH's run-up converges with the spacing from below (10, 20, 40
# particles over the depth: bench/results/sph_runup_beach.md); at 20 it is
# about 15 % short of the law: the swash tongue is one particle thick
ok = -0.20 < R / law - 1 < 0.0 and R < Rs
print(("ok  " if ok else "FAIL"), "SPH run-up %.5f m at t = %.2f s: %+.1f %% of the law's %.5f m (want -20 %% to 0), %+.1f %% of the SWE's %.5f m (t = %.2f s)"
      % (R, a["runup"]["t_max"], 100 * (R / law - 1), law, 100 * (R / Rs - 1), Rs, b["runup"]["t_max"]))
# the wave that reaches the beach: the crest height at the toe (x = -1 m) against the SWE's
gs, gw = list(csv.DictReader(open("sph/gauges.csv"))), list(csv.DictReader(open("swe/gauges.csv")))
ps, pw = max(float(r["toe"]) for r in gs) - d, max(float(r["toe"]) for r in gw) - d
ok5 = abs(ps / pw - 1) < 0.10
print(("ok  " if ok5 else "FAIL"), "crest at the toe: SPH %.2f mm, SWE %.2f mm (%+.1f %%)" % (1e3 * ps, 1e3 * pw, 100 * (ps / pw - 1)))
ok = ok and ok5
rows = list(csv.reader(open("sph/runup.csv")))
x0, z0 = float(rows[1][1]), float(rows[1][2]); zmax = max(float(r[2]) for r in rows[1:])
ok2 = rows[0] == ["t", "x", "z"] and abs(z0) <= 0.5 * dx * (1 + 1e-6) and abs(zmax - R) < 1e-9 * abs(R)
print(("ok  " if ok2 else "FAIL"), "runup.csv: %d rows, from (%.4f, %.4f) m (the still shoreline is 0, the last column of water holds one particle, dx/2 deep), highest z = summary's" % (len(rows) - 1, x0, z0))
m = a["mass"]
ok3 = m["relative_imbalance"] == 0 and a["sizes"]["particles_final"] == a["sizes"]["particles"]
print(("ok  " if ok3 else "FAIL"), "mass: imbalance %g, %d of %d particles left" % (m["relative_imbalance"], a["sizes"]["particles_final"], a["sizes"]["particles"]))
import math as m_
g = list(csv.DictReader(open("sph/gauges.csv")))
eta0 = float(g[0]["flat"]) - d
k = m_.sqrt(3 * H / (4 * d ** 3))
exact = H / m_.cosh(k * (-4 + 3.25)) ** 2
ok4 = abs(eta0 / exact - 1) < 0.05
print(("ok  " if ok4 else "FAIL"), "gauge at x = -4 m at t = 0: %.2f mm above the level, the wave's %.2f mm" % (1e3 * eta0, 1e3 * exact))
raise SystemExit(0 if ok and ok2 and ok3 and ok4 else 1)
PY
short=( -s "End time=0.3" -s "Output/Field interval=0" )
ranks_and_resume "$sph" 400 "runup.csv gauges.csv" "${short[@]}"
# 3D: the same beach as an ESRI ASCII grid 0.1 m wide (0.05 m pixels), 10
# particles over the depth, 0.2 s: the raster read, the side walls, the
# gauges on the centre line over the bed
python3 - <<'PY'
xs = [-6.4 + 0.05 * (i + 0.5) for i in range(138)]
bed = lambda x: -0.2 if x < -1.0 else -0.2 + (x + 1.0) / 5.0
with open("beach3d.asc", "w") as f:
    f.write("ncols 138\nnrows 2\nxllcorner -6.4\nyllcorner 0\ncellsize 0.05\nNODATA_value -9999\n")
    for _ in range(2):
        f.write(" ".join("%.6f" % bed(x) for x in xs) + "\n")
PY
"$exe" run "$sph" -s "Dimension=3" -s "Bathymetry/File=$w/beach3d.asc" -s "SPH/Particle spacing=0.02" \
  -s "End time=0.2" -s "Output/Field interval=0" -o three > three.log 2>&1 ||
  { echo "FAIL 3D run"; tail three.log; exit 1; }
python3 - <<'PY' || fails=$((fails+1))
import csv, json
s = json.load(open("three/summary.json"))
g = list(csv.DictReader(open("three/gauges.csv")))
flat = [float(r["flat"]) for r in g]
mid = [float(r["mid_slope"]) for r in g]
x0 = float(list(csv.reader(open("three/runup.csv")))[1][1])
ok = (s["mass"]["relative_imbalance"] == 0 and s["sizes"]["particles_final"] == s["sizes"]["particles"]
      and all(abs(h - 0.2) < 0.02 for h in flat) and all(abs(h - 0.1) < 0.02 for h in mid) and abs(x0) < 0.1)
print(("ok  " if ok else "FAIL"), "3D over a raster: %d particles kept; the flat gauge %.4f-%.4f m (0.2), "
      "mid-slope %.4f-%.4f m (0.1); shoreline at x = %.3f m" % (s["sizes"]["particles"], min(flat), max(flat),
                                                                min(mid), max(mid), x0))
raise SystemExit(0 if ok else 1)
PY
echo "$fails failures"
[ $fails -eq 0 ]
