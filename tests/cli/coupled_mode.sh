#!/usr/bin/env bash
# Coupled mode physics (docs/coupling.md §6), each check able to fail:
#  - lake at rest across the interface, 2D/1D and 3D/2D: surface drift < 0.5 dx,
#    ledgers closed (SPH exactly, SWE to round-off);
#  - steady flow through the interface (inflow at the SWE end, outflow at the SPH
#    end, free-slip): depth and discharge continuous within 2 %, no ledger trend;
#  - a wet-bed bore reflected at the SPH end runs back through the interface
#    into the SWE: height within 3 % of Rankine-Hugoniot (u = 0 behind);
#    celerity and the SPH plateau (re-reflection) within the bounds given below;
#  - coupled against SPH-only at the same spacing, dry and wet dam break with a
#    reservoir whose back-wall reflection returns within the run: gauge RMS
#    < 5 % of d0, sustained arrivals within 2 %;
#  - a Gmsh SWE mesh (SWE/Mesh file) is refused: exit 2.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
py=/usr/bin/python3
checks="$src/tests/tools/coupled_checks.py"
case="$src/cases/multiscale/test1_dry_d040.prm"

# a Gmsh SWE mesh is refused (the interface boundary and the ledger assume the
# generated mesh): exit 2 naming SWE/Mesh file and the mode, no output left
"$exe" run "$case" -o gmsh -s "SWE/Mesh file=$w/channel.msh" > gmsh.log 2>&1; rc=$?
if [ $rc -eq 2 ] && grep -q "SWE/Mesh file" gmsh.log && grep -q "Mode = coupled" gmsh.log && [ ! -e gmsh ]; then
  echo "ok   coupled mode refuses SWE/Mesh file (exit 2)"
else fail "SWE/Mesh file in coupled mode: exit $rc, $(tail -2 gmsh.log)"; fi

run() { local dir=$1; shift; "$exe" run "$case" -o "$dir" -s "Output/Field interval=0" "$@" > "$dir.log" 2>&1 ||
  fail "$dir: exit $? $(tail -2 "$dir.log")"; }

lake=( -s "Dam break/Still water depth=0.4" -s "Dam break/Channel end=wall" -s "SWE/Initial state=lake at rest"
       -s "Dam break/Reservoir length=3" -s "Dam break/Channel length=2" -s "End time=2"
       -s "Gauges/Names=G1,G2,G3,G4" -s "Gauges/Positions=-2,-0.5,1,1.8" )
run lake2 "${lake[@]}" &
run lake3 "${lake[@]}" -s "Dimension=3" -s "Dam break/Channel width=0.2" -s "SPH/Particle spacing=0.05" \
  -s "SWE/Cell size=0.05" -s "Coupling/Interface position=-0.5" -s "Coupling/Overlap width=0.5" \
  -s "Dam break/Impoundment depth=0.3" -s "Dam break/Still water depth=0.3" -s "Dam break/Channel length=1.2" \
  -s "End time=1" -s "Gauges/Positions=-2,-0.2,0.5,1.0"
wait
# counted-once imbalance bounds 2-3 x the measured (c7e057b): 2D/1D 2.6e-4
# (bound 2.9 x), 3D/2D 2.3e-3 with its coarser 5 cm particles (2.2 x)
$py "$checks" lake lake2 0.02 0.4 7.5e-4 || fails=$((fails+1))
$py "$checks" lake lake3 0.05 0.3 5e-3 || fails=$((fails+1))

flow=( -s "Dam break/Impoundment depth=0.2" -s "Dam break/Still water depth=0.2" -s "SWE/Initial state=lake at rest"
       -s "Dam break/Reservoir end=inflow" -s "Inflow/Type=discharge" -s "Inflow/Discharge=0.1" -s "Inflow/Depth=0.2"
       -s "SPH/Wall condition=free-slip" -s "SPH/Speed of sound=20" )
run steady "${flow[@]}" -s "Dam break/Channel end=outflow" -s "Outflow/Reference depth=0.26" \
  -s "Dam break/Reservoir length=4" -s "Dam break/Channel length=2" -s "End time=16" \
  -s "Gauges/Names=S1,S2,P1,P2" -s "Gauges/Positions=-3,-1.5,0.0,1.0" &
run bore "${flow[@]}" -s "Dam break/Channel end=wall" -s "SPH/Wall height ratio=4" \
  -s "Dam break/Reservoir length=9" -s "Dam break/Channel length=1.5" -s "End time=12.8" \
  -s "Gauges/Names=G1,G2,G3" -s "Gauges/Positions=-7.0,-4.0,0.5" -s "Coupling/Exchange filter time=0.25"
wait
$py "$checks" steady steady S2 P1 0.1 || fails=$((fails+1))
# The SPH's reflected bore is undular (Froude 1.25); unfiltered, its leading
# wave enters the SWE as a front ~6 % above the plateau that runs 5.4 % faster
# than Rankine-Hugoniot. The exchange filter (0.25 s) takes the undulations
# out of the SWE's exterior state: the issue's bounds, celerity 3 % and
# re-reflection 5 % (docs/coupling.md §6 has the filter-time scan).
$py "$src/tests/tools/bore_reflection.py" bore -7.0 -4.0 0.03 0.05 || fails=$((fails+1))

# coupled against SPH-only, dry and wet; the SPH-only reservoir is the SWE's;
# the interface 3 d0 upstream of the dam, out of the dam's non-hydrostatic
# zone (at 1.5 d0 the dry front at C came 5 % late)
vs=( -s "Dam break/Reservoir length=3" -s "Dam break/Channel length=4" -s "End time=3"
     -s "Gauges/Names=A,B,C" -s "Gauges/Positions=0.5,2.0,3.5" -s "Coupling/Interface position=-1.2" )
run dry_cpl "${vs[@]}" &
run dry_sph "${vs[@]}" -s "Mode=sph"
wait
run wet_cpl "${vs[@]}" -s "Dam break/Still water depth=0.1" &
run wet_sph "${vs[@]}" -s "Dam break/Still water depth=0.1" -s "Mode=sph"
wait
$py "$checks" versus dry_cpl dry_sph 0.4 0.01 || fails=$((fails+1))
$py "$checks" versus wet_cpl wet_sph 0.4 0.11 || fails=$((fails+1))
# the inlet follows the SWE's falling depth: test 1 dry, 2 cm, 7 s; with
# Inlet condition = discharge the whole-spacing buffer depth locks on its own
# station reading from t = 3 s and the SPH stands +0.023 m above the SWE
# across x_i at 5.5-7 s (docs/validation/interface_artefact.md)
run inlet -s "Coupling/Inlet condition=state" -s "Dam break/Channel length=4" -s "End time=7" \
  -s "Gauges/Names=SWE,SPH" -s "Gauges/Positions=-1.30,-1.16"
$py "$checks" inlet inlet SWE SPH -1.30 -1.16 0.4 5.5 7 0.012 || fails=$((fails+1))
echo "$fails failures"
[ $fails -eq 0 ]
