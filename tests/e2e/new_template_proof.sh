#!/usr/bin/env bash
# prismesh e2e — CONTRIBUTING.md's recipe for a new blend template, done for real: copy the
# checkout, add one source file (the fan ridge template under a new name) and nothing else,
# build, and mesh the unit box with the new template chosen in YAML. The build must pick the
# file up, `prismesh list` must show it, and the mesh must be valid with it in force.
# usage: new_template_proof.sh SOURCE_DIR SURFACE
set -euo pipefail
source=$1 surface=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/src"
tar -C "$source" --exclude='./build*' --exclude=./.git -cf - . | tar -C "$work/src" -xf -
dir=$work/src/plugins/blend/convex_convex_ridge
sed -e 's/FanRidge/ProofFan/g' -e 's/"fan",/"proof_fan",/' "$dir/fan_ridge.cpp" > "$dir/proof_fan.cpp"
grep -q '"proof_fan"' "$dir/proof_fan.cpp"
# -O0 without debug info: the quickest build that meshes the unit box in seconds.
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O0 -g0" \
  -DPRISMESH_TESTS=OFF > "$work/cmake.log"
cmake --build "$work/build" -j2 --target prismesh > "$work/build.log" 2>&1 \
  || { tail -20 "$work/build.log"; exit 1; }
bin=$work/build/bin/prismesh
# The list into a file first: grep -q ends at its match, and a pipe would then stop the list.
"$bin" list > "$work/list.txt"
grep -q '^  convex_convex_ridge/proof_fan .*proof_fan.cpp:' "$work/list.txt" \
  || { echo "prismesh list does not show the new template"; exit 1; }
"$bin" run "$work/src/pipelines/default.yaml" --input "$surface" --output "$work/box.ugrid" \
  --report "$work/report.json" --set layers.H=0.15 \
  --set 'normals.templates={convex_convex_ridge: {template: proof_fan, width: 0.5}}' \
  2> "$work/run.log" || { tail -3 "$work/run.log"; exit 1; }
grep -q '"convex_convex_ridge": "convex_convex_ridge/proof_fan"' "$work/report.json" \
  || { echo "the report does not name the new template in force"; exit 1; }
"$bin" check "$work/box.ugrid" --surface "$surface" | tail -1 | grep -qx valid
echo "new template built, listed, chosen and meshed valid"
