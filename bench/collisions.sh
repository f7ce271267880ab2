#!/usr/bin/env bash
# Bench (not in the test suite): collision stage time against layer element count, two spheres
# 0.5% of a diameter apart, at several surface spacings; median of runs per size.
# usage: bench/collisions.sh [runs=3] [spacings="0.04 0.02 0.01 0.005"]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=$top/build/bin/prismesh
runs=${1:-3}
spacings=${2:-"0.04 0.02 0.01 0.005"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Stop after the layer stages: the fill is not what is measured here.
cat > "$work/layers.yaml" <<'YAML'
stages:
  - read_surface
  - classify
  - normals
  - smooth_normals
  - layers
  - blends
  - outer_split
  - collisions
  - report
YAML
printf '%10s %12s %14s %12s %12s\n' spacing layer_cells collisions_s s_per_Mcell rounds
for h in $spacings; do
  "$bin" shape two_spheres radius=0.5 gap=0.005 spacing="$h" --output "$work/s.stl" 2>/dev/null
  for i in $(seq "$runs"); do
    "$bin" run "$work/layers.yaml" --input "$work/s.stl" --report "$work/r$i.json" >/dev/null 2>&1
  done
  python3 - "$work" "$runs" "$h" <<'PY'
import json, statistics, sys
work, runs, h = sys.argv[1], int(sys.argv[2]), sys.argv[3]
reps = [json.load(open(f"{work}/r{i}.json")) for i in range(1, runs + 1)]
cells = reps[0]["counts"]["elements"]
t = statistics.median(r["timings_s"]["collisions"] for r in reps)
print(f"{h:>10} {cells:12d} {t:14.3f} {t / cells * 1e6:12.3f} {reps[0]['collisions']['rounds']:12d}")
PY
done
