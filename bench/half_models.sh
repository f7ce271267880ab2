#!/usr/bin/env bash
# Half models against the whole body (issue 19): each body meshed whole and as the half on y = 0
# with the default pipeline, at the same settings; one row each: cells, prisms, tets, the half's
# share, run seconds (median of RUNS) and OpenFOAM's checkMesh figures as prismesh's report gives
# them (core/mesh_quality.h follows checkMesh's definitions; tests check they agree).
# Usage: bench/half_models.sh [RUNS]   (default 3)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=$top/build/bin/prismesh
runs=${1:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# name|whole body|its half on y = 0 (the wing's root is at y = 0: its whole is twice the span)
bodies=("sphere|sphere radius=0.5 spacing=0.05|sphere radius=0.5 spacing=0.05 half=1"
        "capsule|capsule radius=0.5 length=2 spacing=0.05|capsule radius=0.5 length=2 spacing=0.05 half=1"
        "wing|wing chord=1 span=3 spacing=0.05|wing chord=1 span=1.5 spacing=0.05 half=1"
        "box|box spacing=0.1|box spacing=0.1 half=1"
        "wing_body|wing_body spacing=0.05|wing_body spacing=0.05 half=1")
echo "| body | model | cells | prisms | tets | share | seconds | non-orth max / mean | skewness | aspect |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for body in "${bodies[@]}"; do
  IFS='|' read -r name whole half <<< "$body"
  whole_cells=0
  for model in whole half; do
    args=$whole
    [[ $model == half ]] && args=$half
    # shellcheck disable=SC2086
    "$bin" shape $args --output "$work/$name-$model.stl" > /dev/null 2>&1
    times=()
    for ((k = 0; k < runs; ++k)); do
      s=$(date +%s.%N)
      "$bin" run "$top/pipelines/default.yaml" --input "$work/$name-$model.stl" \
        --output "$work/m.lb8.ugrid" --report "$work/r.json" 2> /dev/null
      times+=("$(echo "$(date +%s.%N) - $s" | bc)")
    done
    median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
    /usr/bin/python3 - "$work/r.json" "$name" "$model" "$median" "$whole_cells" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
c, q = r["counts"], r["quality"]
cells = c["elements"]
whole = float(sys.argv[5])
share = f"{cells / whole:.3f}" if whole > 0 else "1"
print(f"| {sys.argv[2]} | {sys.argv[3]} | {cells} | {c['prisms']} | {c['inviscid_tets']} | {share} "
      f"| {float(sys.argv[4]):.2f} | {q['max_non_orthogonality_deg']:.1f} / "
      f"{q['mean_non_orthogonality_deg']:.1f} | {q['max_skewness']:.2f} | {q['max_aspect_ratio']:.0f} |")
PY
    [[ $model == whole ]] && whole_cells=$(/usr/bin/python3 -c \
      "import json; print(json.load(open('$work/r.json'))['counts']['elements'])")
  done
done
