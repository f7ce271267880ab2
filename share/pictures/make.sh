#!/usr/bin/env bash
# Rebuilds the README's corner pictures: catalog bodies meshed with the default pipeline, cut
# by a plane just inside a corner (`prismesh slice`). Needs ../shared beside the checkout.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
bin=$top/build/bin/prismesh
catalog=$top/../shared/geometry/catalog
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
picture() {  # name plane window
  "$bin" run "$top/pipelines/default.yaml" --input "$catalog/$1.stl" --output "$work/$1.lb8.ugrid" 2>/dev/null
  "$bin" slice "$work/$1.lb8.ugrid" --plane "$2" --window "$3" --output "$top/share/pictures/$1.svg"
}
picture 01_unit_box z=0.998 0.985,1.015,0.985,1.015
picture 03_cube_missing_octant z=0.75 0.485,0.53,0.485,0.53
picture 04_two_box y=0.69 0.785,0.825,0.49,0.53
# The catalog wing at mid-span without and with a wake region (README, sizing regions).
wake_picture() {  # name [--set ...]
  local name=$1
  shift
  "$bin" run "$top/pipelines/default.yaml" --input "$catalog/11_naca0012_wing.stl" \
    --output "$work/$name.lb8.ugrid" "$@" 2>/dev/null
  "$bin" slice "$work/$name.lb8.ugrid" --plane y=1.5 --window -0.3,4.2,-0.9,0.9 \
    --output "$top/share/pictures/$name.svg"
}
wake_picture 11_wing_plain
wake_picture 11_wing_wake --set 'tetgen_fill.regions=[{wake: {length: 4, size: 0.02, growth: 0.05}}]'
