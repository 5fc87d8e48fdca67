#!/usr/bin/env bash
# Coastal bad input (Geometry = bathymetry, subsections Bathymetry and Waves):
# exit code 2, a message naming the parameter and what is wrong, and no
# output directory left behind.
set -u
source "$2/tests/tools/cli_common.sh"
cp "$src"/cases/coastal/bp4_solitary_runup{,_2d}.prm "$src"/cases/coastal/bp4_beach{.csv,_2d.asc} .
case=bp4_solitary_runup.prm
printf 'x,z\n-10,-1\n0,-0.5\n-5,0\n'  > nonmonotone.csv
printf 'x,z\n-10,-1\n0,nan\n'         > nan.csv
printf 'x,z\n-10,-1\n0,deep\n'        > word.csv
printf 'x,depth\n-10,-1\n0,0\n'       > header.csv
printf 'x,z\n-10,-1\n'                > onerow.csv
printf 'x,z\n-10,0.5\n10,1\n'         > land.csv
printf 't,eta\n0,0\n1,nan\n'          > eta_nan.csv
{ printf 'P5\n4 3\n255\n'; printf '\x10%.0s' $(seq 12); } > plain.pgm   # a raster without georeferencing
f=Bathymetry/File
expect2 "missing file"        "Bathymetry/File = .*cannot open"      run $case -o o1 -s "$f=nothere.csv"
expect2 "empty file name"     "Bathymetry/File.*is empty"            run $case -o o2 -s "$f="
expect2 "x not increasing"    "line 4: x = -5 does not increase"     run $case -o o3 -s "$f=nonmonotone.csv"
expect2 "NaN"                 "line 3: nan is not finite"            run $case -o o4 -s "$f=nan.csv"
expect2 "not a number"        "line 3: 'deep' is not a number"       run $case -o o5 -s "$f=word.csv"
expect2 "wrong header"        "header must be 'x,z'"                 run $case -o o6 -s "$f=header.csv"
expect2 "one row"             "at least two rows"                    run $case -o o7 -s "$f=onerow.csv"
expect2 "domain too small"    "Waves/Crest position.*too small"      run $case -o o8 -s "Waves/Crest position=-50"
expect2 "crest outside"       "Waves/Crest position.*inside"         run $case -o o9 -s "Waves/Crest position=-80"
expect2 "crest on land"       "Waves/Crest position.*not below"      run $case -o o10 -s "Waves/Crest position=5"
expect2 "breaking height"     "Waves/Height.*0.78"                   run $case -o o11 -s "Waves/Height=0.9"
expect2 "dry seaward end"     "Bathymetry/File.*must be wet"         run $case -o o12 -s "$f=land.csv" -s "Waves/Crest position=0"
expect2 "eta file missing"    "Waves/File.*is empty"                 run $case -o o13 -s "Waves/Type=surface elevation"
expect2 "eta NaN"             "Waves/File.*not finite"               run $case -o o14 -s "Waves/Type=surface elevation" -s "Waves/File=eta_nan.csv"
expect2 "waves without bed"   "Waves/Type.*Geometry = bathymetry"    run $case -o o15 -s "Geometry=dam break"
expect2 "2D with a CSV"        "Bathymetry/File.*not a raster"        run $case -o o16 -s "Dimension=2"
expect2 "coupled 3D not yet"  "Geometry.*3D/2D coupled coastal runs are not yet" run $case -o o17 -s "Mode=coupled" -s "Dimension=3"
expect2 "unknown wave type"   "Type"                                 run $case -o o18 -s "Waves/Type=tsunami"
expect2 "raster, no georef"   "Bathymetry/File.*no georeferencing"   run bp4_solitary_runup_2d.prm -o o19 -s "$f=plain.pgm"
expect2 "not a raster"        "Bathymetry/File.*not a raster"        run bp4_solitary_runup_2d.prm -o o20 -s "$f=bp4_beach.csv"
# the SPH over the bed (cases/coastal/sph_solitary_beach.prm)
cp "$src"/cases/coastal/sph_solitary_beach.prm "$src"/cases/coastal/beach_1to5.csv .
sc=sph_solitary_beach.prm
expect2 "SPH 3D with a CSV"   "Bathymetry/File.*not a raster"        run $sc -o o21 -s "Dimension=3"
expect2 "SPH wave series"     "Waves/Type.*surface elevation.*Mode = swe" run $sc -o o22 -s "Waves/Type=surface elevation" -s "Waves/File=eta_nan.csv"
expect2 "SPH bed slope"       "SPH/Bed slope.*must be 0"             run $sc -o o23 -s "SPH/Bed slope=0.01"
expect2 "SPH spacing"         "SPH/Particle spacing.*two columns"    run $sc -o o24 -s "SPH/Particle spacing=4"
expect2 "SPH inlet"           "Dam break/Reservoir end.*walls at both ends" run $sc -o o25 -s "Dam break/Reservoir end=inflow"
expect2 "SPH structures"      "Structures/Files.*not implemented yet" run $sc -o o26 -s "Structures/Files=$src/meshes/square_0.1.xz" -s "Structures/Offsets=0.2 0.05"
# coupled (cases/coastal/bp4_coupled.prm): the overlap must lie in the bed's extent, x_i in the sea
cp "$src"/cases/coastal/bp4_coupled.prm .
cc=bp4_coupled.prm
expect2 "overlap off the bed" "overlap.*outside the extent of Bathymetry/File" run $cc -o o27 -s "Coupling/Interface position=-75"
expect2 "inlet on land"       "SPH inlet x_i = 1 m lies on land"    run $cc -o o28 -s "Coupling/Interface position=1"
for k in $(seq 1 28); do
  if [ -e o$k ]; then echo "FAIL o$k: an output directory was left behind"; fails=$((fails+1)); fi
done
# a gauge off the bed's extent is no error, but the log says it reads 0
"$exe" run $case -o warn -s "End time=0.02" -s "Output/Field interval=0" \
  -s "Gauges/Positions=-30, -19.85, -10, -2, 20" > warn.txt 2>&1 &&
  grep -q "warning: gauge shoreline at x = 20 m lies outside the extent of Bathymetry/File \[-70, 8\] m" warn/log.txt &&
  ! grep -q "warning: gauge flat" warn/log.txt &&
  echo "ok   a gauge outside the extent: warned in log.txt, the run goes on" ||
  { echo "FAIL no warning for a gauge outside the extent"; cat warn.txt; fails=$((fails+1)); }
echo "$fails failures"
[ $fails -eq 0 ]
