#!/usr/bin/env bash
# Bench (not in the suite): the report's quality figures (core/mesh_quality.h, OpenFOAM's
# definitions) beside checkMesh's on the same mesh, written straight as a polyMesh, for every
# catalog body (or the surfaces given). One row each: max aspect ratio, max and mean
# non-orthogonality, max skewness, ours / checkMesh's, and the seconds of our quality pass.
# usage: bench/quality_vs_checkmesh.sh [SURFACE...]   (needs ../shared and OpenFOAM)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
shared=${SHARED:-$top/../shared}
bin=$top/build/bin/prismesh
surfaces=("$@")
[ ${#surfaces[@]} -gt 0 ] || surfaces=("$shared"/geometry/catalog/*.stl)
. "$shared/tools/openfoam/env.sh"
printf "%-26s %21s %21s %21s %21s %8s\n" body "aspect ours/cM" "non-orth max" "non-orth mean" \
  "skewness max" "quality_s"
for s in "${surfaces[@]}"; do
  work=$(mktemp -d)
  cp -r "$shared/tools/openfoam/case-skeleton" "$work/case" && chmod -R u+w "$work/case"
  mkdir -p "$work/case/constant/polyMesh"
  if ! "$bin" run "$top/pipelines/default.yaml" --input "$s" --output "$work/case/constant/polyMesh" \
      --report "$work/r.json" 2> "$work/run.log"; then
    printf "%-26s run failed: %s\n" "$(basename "$s" .stl)" "$(tail -1 "$work/run.log")"
    rm -rf "$work"; continue
  fi
  checkMesh -case "$work/case" > "$work/cm.log" 2>&1 || true
  /usr/bin/python3 - "$(basename "$s" .stl)" "$work/r.json" "$work/cm.log" <<'PY'
import json, re, sys
name, report, log = sys.argv[1], json.load(open(sys.argv[2])), open(sys.argv[3]).read()
q = report["quality"]
def cm(pattern):
    m = re.search(pattern, log)
    return float(m.group(1)) if m else float("nan")
pairs = [(q["max_aspect_ratio"], cm(r"Max aspect ratio = ([-+\deE.]+)")),
         (q["max_non_orthogonality_deg"], cm(r"non-orthogonality Max: ([-+\deE.]+)")),
         (q["mean_non_orthogonality_deg"], cm(r"average: ([-+\deE.]+)")),
         (q["max_skewness"], cm(r"Max skewness = ([-+\deE.]+)"))]
cells = " ".join(f"{a:10.5g}/{b:<10.5g}" for a, b in pairs)
print(f"{name:26s} {cells} {q['seconds']:8.3f}")
PY
  rm -rf "$work"
done
