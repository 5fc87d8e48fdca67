#!/usr/bin/env bash
# The layers of the libraries, lowest first (CMakeLists.txt):
#   common <- sph, swe <- geometry <- coupling <- app
# A library includes its own headers and those of the layers below it, never
# one above it or beside it (sph and swe know nothing of each other). Every
# include is spelled from the repository root ("sph/x.h"), so the folder
# names the layer. Exit 1 listing each violation; usage: check_layers.sh [SRC]
set -u
cd "${1:-$(dirname "$0")/../..}" || exit 1
declare -A may=(
  [common]="common"
  [sph]="common sph"
  [swe]="common swe"
  [geometry]="common sph swe geometry"
  [coupling]="common sph swe geometry coupling"
  [app]="common sph swe geometry coupling app"
)
layers="common sph swe geometry coupling app"
bad=0
for layer in $layers; do
  [ -d "$layer" ] || continue
  for other in $layers; do
    case " ${may[$layer]} " in *" $other "*) continue ;; esac
    hits=$(grep -rnE --include='*.h' --include='*.cc' \
             "^[[:space:]]*#[[:space:]]*include[[:space:]]*[\"<]$other/" "$layer")
    if [ -n "$hits" ]; then
      echo "FAIL $layer/ includes $other/ (a layer above or beside it):"
      echo "$hits"
      bad=1
    fi
  done
done
[ $bad -eq 0 ] && echo "ok   every library includes only its own and lower layers"
exit $bad
