#!/usr/bin/env bash
# prismesh e2e — the .cgns writer against the CGNS tools (Debian's cgns-convert): cgnscheck
# finds no error and no warning in a default-pipeline mesh, and cgns_to_aflr3's conversion of it
# has every cell valid by prismesh check (the cells' node order read by an independent reader).
# cgns_to_aflr3 winds every boundary face out of the domain, against UGRID's convention, so the
# boundary winding is the one failure allowed in that check. A half model's plane must be a
# BCSymmetryPlane.
# usage: cgns_check.sh PRISMESH SOURCE_DIR SURFACE|shape:ARGS
set -euo pipefail
bin=$1 source=$2 surface=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/surface_input.sh"
"$bin" run "$source/pipelines/default.yaml" --input "$surface" --output "$work/m.cgns" \
  --report "$work/r.json" 2>"$work/run.log" || { tail -1 "$work/run.log"; exit 1; }
cgnscheck "$work/m.cgns" > "$work/check.log" 2>&1 || { tail -5 "$work/check.log"; exit 1; }
if grep -Eiq 'error|warning' "$work/check.log"; then grep -Ei 'error|warning' "$work/check.log"; exit 1; fi
# A half model's plane is typed BCSymmetryPlane (the type is stored as its name).
if grep -q '"symmetry"' "$work/r.json"; then
  grep -aq BCSymmetryPlane "$work/m.cgns" || { echo "no BCSymmetryPlane"; exit 1; }
fi
cgns_to_aflr3 -f "$work/m.cgns" "$work/m.ugrid" "$work/m.mapbc" > "$work/convert.log" 2>&1
"$bin" check "$work/m.ugrid" > "$work/ugrid.log" 2>&1 || true
others=$(grep FAIL "$work/ugrid.log" | grep -vc 'is not wound into the domain' || true)
[ "$others" = 0 ] || { grep FAIL "$work/ugrid.log" | grep -v 'not wound' | head -5; exit 1; }
cells=$(awk '/ cells \(tet/{print $4; exit}' "$work/ugrid.log")
grep -q "\"elements\": $cells," "$work/r.json" || { echo "the conversion has $cells cells"; exit 1; }
echo "cgnscheck clean; $cells cells valid through cgns_to_aflr3"
