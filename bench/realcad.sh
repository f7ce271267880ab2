#!/usr/bin/env bash
# Bench (not in the test suite): the default pipeline on real CAD surfaces nobody here made
# (../shared/geometry/realcad, Debian's openfoam-examples surfaces), one row each: triangles,
# valid (prismesh check and meshcheck --surface), OpenFOAM checkMesh's verdict (and what failed),
# seconds, the layers' coverage by area, the mean and least height ratio, the area whose layers
# stop short of N, the area in true gaps (the wall facing itself within two fronts, which no
# layers fill: plugins/report/true_gaps.h), the nodes stopped short, the nodes whose template
# fell back to one normal, and the error of a run that wrote no mesh.
# usage: bench/realcad.sh [NAME_FILTER] [TIMEOUT_S=300]
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
shared=$top/../shared
bin=$top/build/bin/prismesh
meshcheck=$top/build/bin/meshcheck
filter=${1:-}
limit=${2:-300}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[ -x "$meshcheck" ] || { echo "needs $meshcheck (a build with ../shared beside it)"; exit 1; }
. "$shared/tools/openfoam/env.sh"

foam=/usr/share/doc/openfoam-examples/examples
surfaces=("$shared"/geometry/realcad/*.stl
  "$foam/resources/geometry/flange.stl.gz" "$foam/resources/geometry/bullet.stl.gz"
  "$foam/resources/geometry/blob.stl.gz" "$foam/resources/geometry/DTC-scaled.stl.gz"
  "$foam/resources/geometry/wigley-scaled-oriented.stl.gz"
  "$foam/resources/geometry/propellerTip.obj.gz"
  "$foam/heatTransfer/buoyantSimpleFoam/simpleCarSolarPanel/constant/triSurface/simpleCar.stl.gz"
  "$foam/compressible/rhoSimpleFoam/aerofoilNACA0012/constant/geometry/NACA0012.obj.gz")

printf '%-28s %8s %6s %-12s %7s %7s %7s %7s %7s %7s %6s %6s  %s\n' surface tris valid checkMesh \
  seconds area mean min stopped gap nodes fallbk error
for src in "${surfaces[@]}"; do
  name=$(basename "$src"); name=${name%.gz}
  [[ -n $filter && $name != *$filter* ]] && continue
  [ -f "$src" ] || { printf '%-28s missing\n' "$name"; continue; }
  d=$work/${name%.*}
  mkdir -p "$d"
  if [[ $src == *.gz ]]; then zcat "$src" > "$d/$name"; else cp "$src" "$d/$name"; fi
  start=$(date +%s.%N)
  timeout "$limit" "$bin" run "$top/pipelines/default.yaml" --input "$d/$name" --output "$d/m.msh" \
    --report "$d/r.json" > "$d/run.log" 2>&1
  rc=$?
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  if [ $rc -ne 0 ]; then
    why=$(grep -v '^[[:space:]]*$' "$d/run.log" | tail -1 | cut -c1-110)
    [ $rc -eq 124 ] && why="no mesh within ${limit} s"
    printf '%-28s %8s %6s %-12s %7.1f %7s %7s %7s %7s %7s %6s %6s  %s\n' "$name" - no - \
      "$seconds" - - - - - - - "$why"
    rm -rf "$d"
    continue
  fi
  valid=no
  "$bin" check "$d/m.msh" --surface "$d/$name" > /dev/null 2>&1 &&
    "$meshcheck" --surface "$d/$name" "$d/m.msh" > /dev/null 2>&1 && valid=yes
  cp -r "$shared/tools/openfoam/case-skeleton" "$d/case" && chmod -R u+w "$d/case"
  verdict=-
  if gmshToFoam -case "$d/case" -keepOrientation "$d/m.msh" > "$d/foam.log" 2>&1; then
    # The verdict, and for a SOFT-FAIL the checks that failed: A aspect ratio, S skewness,
    # D small determinant, W interpolation weight, V volume ratio, C concave cells; and n where
    # faces are severely non-orthogonal (> 70 deg), which checkMesh warns of but does not fail.
    full=$(bash "$shared/tools/openfoam/check_mesh_verdict.sh" "$d/case" 2>/dev/null)
    verdict=${full%% *}
    if [ "$verdict" = SOFT-FAIL ]; then
      codes=
      for k in "A:High aspect" "n:severely non-orth" "S:skewness" "D:small determinant" \
        "W:interpolation weight" "V:volume ratio" "C:Concave"; do
        [[ $full == *"${k#*:}"* ]] && codes+=${k%%:*}
      done
      verdict="SOFT:$codes"
    fi
  fi
  python3 - "$d/r.json" "$name" "$valid" "$verdict" "$seconds" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
L = r["layers"]
stopped = r.get("collisions", {}).get("nodes_stopped", 0) + r.get("heights", {}).get("nodes_stopped", 0)
fallbacks = sum(n for c in r["normals"]["fallbacks"].values() for n in c.values())
print(f"{sys.argv[2]:<28} {r['counts']['wall_triangles']:8d} {sys.argv[3]:>6} {sys.argv[4]:<12} "
      f"{float(sys.argv[5]):7.1f} {L['area_coverage']:7.4f} {L['mean_height_ratio']:7.4f} "
      f"{L['min_height_ratio']:7.4f} {L['area_stopped']:7.4f} {L['area_true_gap']:7.4f} "
      f"{stopped:6d} {fallbacks:6d}")
PY
  rm -rf "$d"
done
