#!/usr/bin/env bash
# ParaView (Debian's python3-paraview, offscreen under xvfb) opens every kind
# of XDMF file tsunamix writes and renders it with its default settings:
# SPH 2D on 1 and 2 ranks, SPH 3D, SPH with open boundaries, SWE 1D, SWE 2D
# on 2 ranks. tests/tools/paraview_check.py checks the time steps, the point
# and cell counts against the run, the vectors, and that the default view is
# not empty. The XDMF structure check (check_xdmf.py) runs too.
set -u
source "$(dirname "$(readlink -f "$0")")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1
command -v pvpython > /dev/null && command -v xvfb-run > /dev/null ||
  { echo "FAIL pvpython or xvfb-run missing (scripts/packages.txt: python3-paraview, xvfb)"; exit 1; }
mpi() { local np=$1; shift; mpirun --oversubscribe --allow-run-as-root -np "$np" "$exe" "$@"; }
# check NAME FILE STEPS POINTS VECTORS: queued, then all run under one X
# server (one xvfb-run per check raced for the display number)
: > checks.sh
check() {
  /usr/bin/python3 "$src/tests/tools/check_xdmf.py" "$2" > /dev/null || fail "$1: check_xdmf"
  echo "pvpython '$src/tests/tools/paraview_check.py' '$2' '$3' '$4' '$5' '$1.png' > '$1.pv.log' 2>&1 || echo 'FAIL $1: ParaView'" >> checks.sh
}
# the particles of the last snapshot: every live particle (fluid, wall, buffer)
live() { /usr/bin/python3 -c "
import json, sys; s = json.load(open(sys.argv[1] + '/summary.json'))['sizes']
print(s['particles_final'] + s['wall_particles'] + s.get('buffer_particles', 0))" "$1"; }
cp "$src/tests/cli/tiny_sph.prm" tiny.prm
cp "$src/tests/cli/open_channel.prm" oc.prm
mpi 1 run tiny.prm -o sph2d > sph2d.log 2>&1 || fail "sph2d exit $?"
check sph2d sph2d/fields/particles.xmf 4 "$(live sph2d)" velocity
mpi 2 run tiny.prm -o sph2d_np2 > sph2d_np2.log 2>&1 || fail "sph2d_np2 exit $?"
check sph2d_np2 sph2d_np2/fields/particles.xmf 4 "$(live sph2d_np2)" velocity
mpi 2 run tiny.prm -o sph3d -s Dimension=3 -s "End time=0.1" -s "Dam break/Channel width=0.1" \
  -s "SPH/Particle spacing=0.02" -s "Output/Field interval=0.05" > sph3d.log 2>&1 || fail "sph3d exit $?"
check sph3d sph3d/fields/particles.xmf 3 "$(live sph3d)" velocity
mpi 1 run oc.prm -o open -s "End time=0.2" -s "Inflow/Velocity=0.3" -s "Outflow/Reference velocity=0.3" \
  -s "Output/Field interval=0.1" > open.log 2>&1 || fail "open exit $?"
check open open/fields/particles.xmf 3 "$(live open)" velocity
mpi 1 run "$src/cases/swe/stoker_1d.prm" -o swe1d -s "End time=1" -s "Output/Field interval=0.5" \
  > swe1d.log 2>&1 || fail "swe1d exit $?"
check swe1d swe1d/fields/swe.xdmf 3 -1 velocity
mpi 2 run "$src/cases/swe/channel_2d.prm" -o swe2d -s "End time=0.5" -s "Output/Field interval=0.25" \
  -s "SWE/Cell size=0.1" > swe2d.log 2>&1 || fail "swe2d exit $?"
check swe2d swe2d/fields/swe.xdmf 3 -1 velocity
xvfb-run -a -s "-screen 0 1024x768x24 +extension GLX -noreset" bash checks.sh > checks.out 2>&1
for f in *.pv.log; do grep -v "^$" "$f" | grep -v "^\[" | tail -3; done
if grep -q FAIL checks.out; then
  grep FAIL checks.out; fails=$((fails + $(grep -c FAIL checks.out)))
  for f in *.pv.log; do grep -q "^FAIL" "$f" && cat "$f"; done
fi
[ $(ls *.pv.log | wc -l) -eq 6 ] || fail "not every file was checked"
echo "$fails failures"
[ $fails -eq 0 ]
