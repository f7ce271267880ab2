#!/usr/bin/env bash
# prismesh e2e — OpenFOAM accepts the default mesh of a sphere: gmshToFoam -keepOrientation
# (without it gmshToFoam silently re-orients cells), then checkMesh must say "Mesh OK."
# (checkMesh exits 0 even on failure; the verdict script reads its log).
set -euo pipefail
bin=$1 source=$2 shared=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" shape sphere radius=0.5 spacing=0.05 --output "$work/sphere.stl"
"$bin" run "$source/pipelines/default.yaml" --input "$work/sphere.stl" --output "$work/sphere.msh"
cp -r "$shared/tools/openfoam/case-skeleton" "$work/case"
chmod -R u+w "$work/case"
. "$shared/tools/openfoam/env.sh"
gmshToFoam -case "$work/case" -keepOrientation "$work/sphere.msh" > "$work/gmshToFoam.log" 2>&1 \
  || { tail -5 "$work/gmshToFoam.log"; exit 1; }
bash "$shared/tools/openfoam/check_mesh_verdict.sh" "$work/case"
grep -q '^Mesh OK\.$' "$work/case/log.checkMesh"
