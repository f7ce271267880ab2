#!/usr/bin/env bash
# The catalog wing with and without a wake region (tetgen_fill.regions): the fill's counts and
# TetGen's time from the reports, and the tets behind the trailing edge in slabs along x (their
# number and median mean edge against the wake's target there). Needs ../shared beside the
# checkout and Debian's python3-meshio (.ci/setup --tests installs it).
# Usage: bench/wake_region.sh [WAKE]   (default: {wake: {length: 4, size: 0.02, growth: 0.05}})
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=$top/build/bin/prismesh
wing=$top/../shared/geometry/catalog/11_naca0012_wing.stl
wake=${1:-"{wake: {length: 4, size: 0.02, growth: 0.05}}"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" run "$top/pipelines/default.yaml" --input "$wing" --output "$work/plain.msh" \
  --report "$work/plain.json" 2>/dev/null
"$bin" run "$top/pipelines/default.yaml" --input "$wing" --output "$work/wake.msh" \
  --report "$work/wake.json" --set "tetgen_fill.regions=[$wake]" 2>/dev/null
/usr/bin/python3 - "$work" <<'PY'
import contextlib, io, json, sys
import meshio
import numpy as np
work = sys.argv[1]
print("| run | inviscid tets | estimated | region points | TetGen s | min dihedral | below 15 |")
print("|---|---|---|---|---|---|---|")
for name in ("plain", "wake"):
    f = json.load(open(f"{work}/{name}.json"))["fill"]
    print(f"| {name} | {f['inviscid_tets']} | {f['estimated_tets']:.0f} | {f.get('region_points', 0)} "
          f"| {f['tetgen_s']:.2f} | {f['min_dihedral_deg']:.2f} | {f['tets_below_dihedral_bound']} |")
print()
print("| slab x | tets plain | tets wake | median edge plain | median edge wake |")
print("|---|---|---|---|---|")
rows = {}
for name in ("plain", "wake"):
    with contextlib.redirect_stdout(io.StringIO()):  # meshio's own chatter
        m = meshio.read(f"{work}/{name}.msh")
    tets = np.concatenate([c.data for c in m.cells if c.type == "tetra"])
    T = m.points[tets]
    C = T.mean(axis=1)
    E = np.mean([np.linalg.norm(T[:, i] - T[:, j], axis=1) for i in range(4) for j in range(i + 1, 4)], axis=0)
    behind = (C[:, 1] > 0.2) & (C[:, 1] < 2.8) & (abs(C[:, 2]) < 0.08)
    for a, b in [(1.1, 1.5), (1.5, 2), (2, 3), (3, 4)]:
        s = behind & (C[:, 0] > a) & (C[:, 0] < b)
        rows.setdefault((a, b), []).append((int(s.sum()), float(np.median(E[s])) if s.any() else 0))
for (a, b), ((n0, e0), (n1, e1)) in rows.items():
    print(f"| {a}-{b} | {n0} | {n1} | {e0:.3f} | {e1:.3f} |")
PY
