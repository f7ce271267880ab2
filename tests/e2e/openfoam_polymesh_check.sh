#!/usr/bin/env bash
# prismesh e2e — the polyMesh writer: a default-pipeline mesh written straight into an OpenFOAM
# case's constant/polyMesh (no gmshToFoam), then checkMesh must say "Mesh OK." (its verdict read
# from the log: checkMesh exits 0 even on failure), and the boundary file must give the wall
# patch type wall, the farfield type patch and a half model's symmetry plane symmetryPlane.
# usage: openfoam_polymesh_check.sh PRISMESH SOURCE_DIR SHARED_DIR SURFACE[.gz]|shape:ARGS
set -euo pipefail
bin=$1 source=$2 shared=$3 surface=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/surface_input.sh"
cp -r "$shared/tools/openfoam/case-skeleton" "$work/case"
chmod -R u+w "$work/case"
mkdir -p "$work/case/constant/polyMesh"
"$bin" run "$source/pipelines/default.yaml" --input "$surface" \
  --output "$work/case/constant/polyMesh" --report "$work/r.json" 2>"$work/run.log" \
  || { tail -1 "$work/run.log"; exit 1; }
boundary=$work/case/constant/polyMesh/boundary
grep -q 'type            wall;' "$boundary" || { echo "no wall patch"; cat "$boundary"; exit 1; }
grep -A2 '^    farfield$' "$boundary" | grep -q 'type            patch;' \
  || { echo "the farfield is not a patch"; cat "$boundary"; exit 1; }
if grep -q '"symmetry"' "$work/r.json"; then
  grep -A2 '^    symmetry_[xyz]$' "$boundary" | grep -q 'type            symmetryPlane;' \
    || { echo "the symmetry plane is not a symmetryPlane"; cat "$boundary"; exit 1; }
fi
bash "$shared/tools/openfoam/check_mesh_verdict.sh" "$work/case"
grep -q '^Mesh OK\.$' "$work/case/log.checkMesh"
# The cells checkMesh counts are the run's.
cells=$(awk '/^ +cells:/{print $2; exit}' "$work/case/log.checkMesh")
grep -q "\"elements\": $cells," "$work/r.json" || { echo "checkMesh counts $cells cells"; exit 1; }
# The report's quality figures (core/mesh_quality.h: OpenFOAM's definitions) are checkMesh's.
/usr/bin/python3 - "$work/r.json" "$work/case/log.checkMesh" <<'PY'
import json, re, sys
q = json.load(open(sys.argv[1]))["quality"]
log = open(sys.argv[2]).read()
foam = {
    "max_aspect_ratio": float(re.search(r"Max aspect ratio = ([-+\deE.]+)", log).group(1)),
    "max_non_orthogonality_deg": float(re.search(r"non-orthogonality Max: ([-+\deE.]+)", log).group(1)),
    "mean_non_orthogonality_deg": float(re.search(r"average: ([-+\deE.]+)", log).group(1)),
    "max_skewness": float(re.search(r"Max skewness = ([-+\deE.]+)", log).group(1)),
}
bad = [f"{k}: ours {q[k]:.6g}, checkMesh {v:.6g}" for k, v in foam.items()
       if abs(q[k] - v) > 0.01 * abs(v) + 1e-9]
if bad:
    sys.exit("quality differs from checkMesh: " + "; ".join(bad))
print("quality as checkMesh's: " + ", ".join(f"{k} {v:.5g}" for k, v in foam.items()))
PY
