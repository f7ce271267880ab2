#!/usr/bin/env bash
# prismesh e2e — OpenFOAM accepts a default-pipeline mesh: gmshToFoam -keepOrientation (without
# it gmshToFoam silently re-orients cells), then checkMesh must say "Mesh OK." (checkMesh exits 0
# even on failure; the verdict script reads its log).
# usage: openfoam_check.sh PRISMESH SOURCE_DIR SHARED_DIR SURFACE[.gz]|shape:ARGS
set -euo pipefail
bin=$1 source=$2 shared=$3 surface=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/surface_input.sh"
"$bin" run "$source/pipelines/default.yaml" --input "$surface" --output "$work/mesh.msh" 2>"$work/run.log" \
  || { tail -1 "$work/run.log"; exit 1; }
cp -r "$shared/tools/openfoam/case-skeleton" "$work/case"
chmod -R u+w "$work/case"
. "$shared/tools/openfoam/env.sh"
gmshToFoam -case "$work/case" -keepOrientation "$work/mesh.msh" > "$work/gmshToFoam.log" 2>&1 \
  || { tail -5 "$work/gmshToFoam.log"; exit 1; }
bash "$shared/tools/openfoam/check_mesh_verdict.sh" "$work/case"
grep -q '^Mesh OK\.$' "$work/case/log.checkMesh"
