#!/usr/bin/env bash
# Bad structure geometry: exit code 2, the message names the file and the
# fault, and no output directory is created.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
cp "$src/tests/cli/tiny_sph.prm" case.prm   # -0.5 <= x <= 1.0, bed z = 0, open end
expect2() { # name, pattern, args...
  local name=$1 pattern=$2; shift 2
  "$exe" run case.prm -o "out_$name" "$@" > "$name.txt" 2>&1; local rc=$?
  if [ $rc -ne 2 ]; then fail "$name: exit $rc (want 2)"; cat "$name.txt"; return; fi
  if ! grep -q -- "$pattern" "$name.txt"; then fail "$name: message lacks '$pattern'"; cat "$name.txt"; return; fi
  [ -e "out_$name" ] && fail "$name: the output directory was created"
  echo "ok   $name: $(head -c 400 "$name.txt" | tr '\n' ' ')"
}
S() { echo "Structures/$*"; }
printf '0 0\n0.1 0\n0.1 0.1\n0 0.1\n0 0\n' > box.xz
expect2 missing       "nothere.xz.*file not found"         -s "$(S Files)=nothere.xz"
mkdir -p adir
expect2 directory     "adir.*not a regular file"           -s "$(S Files)=$w/adir"
printf '0 0\n0.1 zero\n0.1 0.1\n0 0\n' > malformed.xz
expect2 malformed     "malformed.xz.*line 2 is not 'x z'"  -s "$(S Files)=$w/malformed.xz"
printf '0 0\n0.1 0\n0.1 0.1\n0 0.1\n' > open.xz
expect2 open          "open.xz.*the polygon is open"       -s "$(S Files)=$w/open.xz"
printf '# nothing\n' > empty.xz
expect2 empty         "empty.xz.*no vertices"              -s "$(S Files)=$w/empty.xz"
printf '0 0\n0.1 0.1\n0.1 0\n0 0.1\n0 0\n' > bowtie.xz
expect2 self_intersecting "bowtie.xz.*intersects itself"   -s "$(S Files)=$w/bowtie.xz"
printf '0 0\n0.1 0\n0.2 0\n0 0\n' > flat.xz
expect2 zero_area     "flat.xz.*zero area"                 -s "$(S Files)=$w/flat.xz"
printf '0 0\n0.004 0\n0.004 0.004\n0 0\n' > tiny.xz
expect2 no_site       "tiny.xz.*no lattice site"           -s "$(S Files)=$w/tiny.xz" -s "$(S Offsets)=0.3006 0.0006"
expect2 outside       "box.xz.*outside the domain"         -s "$(S Files)=$w/box.xz" -s "$(S Offsets)=2 0"
expect2 above_nothing "box.xz.*outside the domain"         -s "$(S Files)=$w/box.xz" -s "$(S Offsets)=0.5 -0.2"
expect2 below_bed     "box.xz.*below the bed"              -s "$(S Files)=$w/box.xz" -s "$(S Offsets)=0.5 -0.05"
expect2 back_wall     "box.xz.*reservoir's back wall"      -s "$(S Files)=$w/box.xz" -s "$(S Offsets)=-0.55 0"
expect2 open_end      "box.xz.*open end"                   -s "$(S Files)=$w/box.xz" -s "$(S Offsets)=0.95 0"
expect2 end_wall      "box.xz.*end wall"                   -s "$(S Files)=$w/box.xz" -s "$(S Offsets)=0.95 0" -s "Dam break/Channel end=wall"
expect2 overlap       "'b'.*overlaps.*'a'"                 -s "$(S Files)=$w/box.xz,$w/box.xz" -s "$(S Names)=a,b" -s "$(S Offsets)=0.5 0; 0.55 0.05"
expect2 inside_other  "'b'.*overlaps.*'a'"                 -s "$(S Files)=$w/box.xz,$w/tiny.xz" -s "$(S Names)=a,b" -s "$(S Offsets)=0.5 0; 0.52 0.02"
expect2 touching      "'b'.*touches"                       -s "$(S Files)=$w/box.xz,$w/box.xz" -s "$(S Names)=a,b" -s "$(S Offsets)=0.5 0; 0.6 0"
expect2 names_count   "Structures/Names"                   -s "$(S Files)=$w/box.xz" -s "$(S Names)=a,b"
expect2 same_name     "given twice"                        -s "$(S Files)=$w/box.xz,$w/box.xz" -s "$(S Names)=a,a" -s "$(S Offsets)=0.3 0; 0.6 0"
expect2 offsets_count "Structures/Offsets"                 -s "$(S Files)=$w/box.xz" -s "$(S Offsets)=0 0; 1 0"
expect2 offsets_form  "Structures/Offsets"                 -s "$(S Files)=$w/box.xz" -s "$(S Offsets)=0.5"
expect2 offsets_text  "Structures/Offsets"                 -s "$(S Files)=$w/box.xz" -s "$(S Offsets)=0.5 x"
expect2 probe_form    "Structures/Pressure probes"         -s "$(S Pressure probes)=p1 0.5 0.1"
expect2 probe_coords  "Structures/Pressure probes"         -s "$(S Pressure probes)=p1: 0.5"
expect2 three_d       "not implemented"                    -s "$(S Files)=$w/box.xz" -s Dimension=3 -s "Dam break/Channel width=0.1" -s "SPH/Particle spacing=0.02"
expect2 swe_mode      "Mode = sph only"                    -s "$(S Files)=$w/box.xz" -s Mode=swe -s Dimension=1
echo "$fails failures"
[ $fails -eq 0 ]
