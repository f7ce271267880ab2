#!/usr/bin/env bash
# Bench (not part of the test suite): mesh the capsule at ~1M elements with the default
# pipeline, several runs, and print per-stage seconds (median over runs).
# usage: bench/capsule_1m.sh [runs=3] [spacing=0.0235]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=$top/build/bin/prismesh
runs=${1:-3} spacing=${2:-0.0235}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" shape capsule radius=0.5 length=2 spacing="$spacing" --output "$work/capsule.stl"
for i in $(seq "$runs"); do
  "$bin" run "$top/pipelines/default.yaml" --input "$work/capsule.stl" \
    --output "$work/capsule.lb8.ugrid" --report "$work/r$i.json" 2>"$work/log$i" >/dev/null
done
python3 - "$work" "$runs" <<'PY'
import json, statistics, sys
work, runs = sys.argv[1], int(sys.argv[2])
reps = [json.load(open(f"{work}/r{i}.json")) for i in range(1, runs + 1)]
c = reps[0]["counts"]
print(f"capsule: {reps[0]['surface']['triangles']} wall triangles, {c['vertices']} vertices, "
      f"{c['elements']} elements ({c['prisms']} prisms, {c['inviscid_tets']} inviscid tets)")
print(f"{'stage':14s} {'median s':>9s}   runs")
for k in reps[0]["timings_s"]:
    v = [r["timings_s"][k] for r in reps]
    print(f"{k:14s} {statistics.median(v):9.3f}   " + " ".join(f"{x:.3f}" for x in v))
tot = statistics.median(r["timings_s"]["total"] for r in reps)
print(f"elements per second (whole run): {c['elements'] / tot:,.0f}")
PY
