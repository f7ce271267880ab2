#!/usr/bin/env bash
# Bench (not in the test suite): the paper's hemisphere-cylinder convergence family (Sec. III,
# Tables 2-3). Mesh i scales every spacing (wall, first height, farfield edge) by 2^(-i/3) and
# the layer count by 2^(i/3), total height fixed; diameter 1, cylinder 10, farfield 50 chords.
# The wall and the layers are read off the paper's own counts: its prisms are exactly N = 45, 57,
# 71 per wall triangle plus 832, 1326, 2000 layer-1 blend prisms on the base ring, whose 5
# pyramids and 2 tets per split outer hex give the same 832, 1326, 2000 ring segments: about 64,
# 78, 100 ring edges of 13, 17, 20 fan segments. A near-uniform wall spacing of 0.05 (packed to
# 0.024 at the nose, reaching 0.05 about 1 unit back) gives its surface vertex counts and 63 ring
# edges; a fan of 13 segments there needs H = 0.42 (angle step ~ edge / H, paper Sec. II-B), and
# the paper caps no fan (layers.fan_aspect lifted) and splits every outer hex at its centroid
# (outer_split.cap=false). Prints our counts and seconds beside the
# paper's, peak memory, per-stage times, the fill's parts (each one's TetGen seconds and tets,
# the imbalance: the longest over the mean), and TetGen alone: the run
# saves TetGen's input (tetgen_fill.save_input) and Debian's tetgen program (the same TetGen 1.5)
# meshes it right after, in a process of its own, with the same switches; its own "Total running
# seconds" (no file reading or writing) is the time of TetGen alone. Within the run TetGen works
# in a worker process started before the collision stage, so part of the layer work hides behind
# it. TetGen's time in separate processes varies by up to half on this VM, so the ratio to
# TetGen's own seconds within the run is printed too (that TetGen shares the machine with the
# layer work, so it is not "alone"). FILL_SCALE=s passes tetgen_fill.size_scale=s (smaller: a
# finer inviscid fill). SCALE_FARFIELD=0 keeps the farfield edge length at 6.25 chords (D / 8)
# for every member, so much of the inviscid fill is the same down the family.
# The sizing shells' grading (tetgen_fill.grading, edge length per distance from the wall) is
# read off the paper's inviscid counts, as the wall was off its other counts. The paper's inviscid
# tets grow 2.4x and 2.2x from member to member: more than refining every length by s can give
# (s^-3 = 2x; scaling the grading as s, h(d) = s h_wall + (s g) d, gave us 1.78x and 1.85x,
# -16% and -30% by mesh 2), so its fill refines faster than its wall, by a law it does not state.
# Mesh i's grading is g s^k: g = 0.225 and k = 2 give the paper's inviscid counts within 6%
# (369k, 841k, 2.08M against 368k, 882k, 1.97M). GRADING=g sets g (0: no shells);
# SCALE_GRADING=k sets k (1: as every length; 0: g for every member).
# The fill runs as TetGen calls at once, tetgen_fill.parts of them (PARTS=K sets it; SPLIT=0: one
# call on the whole, as TetGen alone runs). MPI=R runs it under mpirun on R ranks, the parts on
# the ranks (README, MPI).
# usage: bench/family.sh [members="0 1 2"]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=$top/build/bin/prismesh
members=${1:-"0 1 2"}
fill=()
[ -n "${FILL_SCALE:-}" ] && fill=(--set tetgen_fill.size_scale="$FILL_SCALE")
[ "${SPLIT:-1}" = 0 ] && fill+=(--set tetgen_fill.split=false)
[ -n "${PARTS:-}" ] && fill+=(--set tetgen_fill.parts="$PARTS")
launch=()
[ -n "${MPI:-}" ] && launch=(mpirun --oversubscribe -np "$MPI")
grading=${GRADING:-0.225}
k=${SCALE_GRADING:-2}
if ! command -v tetgen >/dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq  # a fresh machine has no package lists
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends tetgen >/dev/null
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The memory the run and TetGen's worker hold at once: their resident sets summed every 50 ms
# (the processes under the run's /usr/bin/time), the largest sum in MiB.
cat > "$work/sampler.py" <<'PY'
import os, sys, time
root, out = int(sys.argv[1]), sys.argv[2]
def tree(p):
    kids = []
    try:
        for t in os.listdir(f"/proc/{p}/task"):
            kids += open(f"/proc/{p}/task/{t}/children").read().split()
    except OSError:
        pass
    return [p] + [q for k in kids for q in tree(int(k))]
def rss_kb(p):
    try:
        for line in open(f"/proc/{p}/status"):
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        pass
    return 0
peak = 0
while os.path.exists(f"/proc/{root}/status"):
    peak = max(peak, sum(rss_kb(p) for p in tree(root)))
    time.sleep(0.05)
open(out, "w").write(str(peak / 1024))
PY
for i in $members; do
  s=$(python3 -c "print(2 ** (-$i / 3))")
  n=$(python3 -c "print(round(45 * 2 ** ($i / 3)))")
  far=()
  [ "${SCALE_FARFIELD:-1}" = 1 ] && far=(--set farfield.L="$(python3 -c "print(6.25 * $s)")")
  g=$(python3 -c "print($grading * $s ** $k)")
  echo "$g" > "$work/hc$i.grading"
  "$bin" shape hemisphere_cylinder radius=0.5 length=10 \
    spacing="$(python3 -c "print(0.05 * $s)")" nose="$(python3 -c "print(0.024 * $s)")" \
    growth="$(python3 -c "print(0.026 * $s)")" --output "$work/hc$i.stl" 2>/dev/null
  /usr/bin/time -v "${launch[@]}" "$bin" run "$top/pipelines/default.yaml" --input "$work/hc$i.stl" \
    --output "$work/hc$i.lb8.ugrid" --report "$work/hc$i.json" \
    --set read_surface.chord=1 --set farfield.D=50 --set layers.N="$n" --set layers.H=0.42 \
    --set layers.fan_aspect=1e9 --set outer_split.cap=false \
    --set layers.h1="$(python3 -c "print(2e-5 * $s)")" --set tetgen_fill.save_input="$work/in$i" \
    --set tetgen_fill.grading="$g" "${fill[@]}" "${far[@]}" >/dev/null 2>"$work/hc$i.log" &
  run=$!
  python3 "$work/sampler.py" "$run" "$work/hc$i.together" &
  sampler=$!
  wait "$run"
  wait "$sampler"
  sw=$(python3 -c "import json; print(json.load(open('$work/hc$i.json'))['fill']['switches'])")
  tetgen "-${sw}zVNEF" "$work/in$i.poly" | awk '/Total running seconds/ {print $4}' > "$work/hc$i.alone"
  # The same with malloc on huge pages, as prismesh runs its worker (apps/huge_pages.cpp).
  GLIBC_TUNABLES=glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432 \
    tetgen "-${sw}zVNEF" "$work/in$i.poly" |
    awk '/Total running seconds/ {print $4}' > "$work/hc$i.alone_thp"
  grep "Elapsed (wall clock)" "$work/hc$i.log" | awk '{print $NF}' > "$work/hc$i.wall"
  # The independent validator's verdict (built with the tests), after the timing.
  if [ -x "$top/build/bin/meshcheck" ]; then
    "$top/build/bin/meshcheck" --surface "$work/hc$i.stl" "$work/hc$i.lb8.ugrid" |
      grep "^RESULT" > "$work/hc$i.meshcheck" || true
  else
    echo "meshcheck not built (cmake with the tests)" > "$work/hc$i.meshcheck"
  fi
done
python3 - "$work" "$members" <<'PY'
import json, sys
work, members = sys.argv[1], sys.argv[2].split()
paper = {0: (15236, 789889, 1781579, 1371892, 35776, 4160, 1664, 368087, 15.42),
         1: (23300, 1556819, 3621231, 2657298, 72930, 6630, 2652, 881721, 22.86),
         2: (37665, 3150819, 7472505, 5350146, 138000, 10000, 4000, 1970359, 41.77)}
rate = {}
cols = "surface_vertices vertices elements prisms hexes pyramids layer_tets inviscid_tets seconds".split()
print(f"{'mesh':6s}" + "".join(f"{c:>15s}" for c in cols) + f"{'peak_MB':>10s}{'B/elem':>8s}")
for m in members:
    r = json.load(open(f"{work}/hc{m}.json"))
    c = r["counts"]
    # TetGen runs in a worker process beside the run: the peak is the run's own high-water mark
    # plus the worker's (an upper bound of what both held at once).
    rss = max(r["peak_rss_mb"].values()) + r["fill"]["worker_peak_mb"]
    together = float(open(f"{work}/hc{m}.together").read())  # sampled, both at once
    clock = [float(x) for x in open(f"{work}/hc{m}.wall").read().strip().split(":")]
    alone = float(open(f"{work}/hc{m}.alone").read())  # TetGen alone on the same input
    alone_thp = float(open(f"{work}/hc{m}.alone_thp").read())
    wall = clock[-1] + 60 * clock[-2] + (3600 * clock[-3] if len(clock) > 2 else 0)
    ours = (r["surface"]["vertices"], c["vertices"], c["elements"], c["prisms"], c["hexes"],
            c["pyramids"], c["layer_tets"], c["inviscid_tets"], wall)
    print(f"{m + ' ours':6s}" + "".join(f"{v:15.2f}" if isinstance(v, float) else f"{v:15d}" for v in ours)
          + f"{rss:10.0f}{rss * 1048576 / c['elements']:8.0f}")
    if int(m) in paper:  # the paper has no mesh 3
        print(f"{m + ' pap':6s}" + "".join(f"{v:15.2f}" if isinstance(v, float) else f"{v:15d}"
                                          for v in paper[int(m)]))
        print(f"{m + ' /':6s}" + "".join(f"{o / p:15.3f}" for o, p in zip(ours, paper[int(m)])))
    print(f"       valid: prismesh check {r['check']['valid']}, meshcheck "
          + open(f"{work}/hc{m}.meshcheck").read().strip()
          + f"; sizing shells' grading {float(open(f'{work}/hc{m}.grading').read()):.4g}, "
          f"fill min dihedral {r['fill']['min_dihedral_deg']:.2f} deg, "
          f"{r['fill']['tets_below_dihedral_bound']} tets below its bound")
    t = r["timings_s"]
    f = r["fill"]
    tetgen = f["tetgen_s"]  # TetGen's own seconds in its worker within the run
    layer = wall - tetgen  # the time not hidden behind TetGen
    busy = wall - f["waited_s"]  # the run's own work: everything but waiting for TetGen
    peak = r["peak_rss_mb"]
    first = next(k for k, v in peak.items() if v == max(peak.values()))
    print(f"       per stage: " + " ".join(f"{k} {v:.2f}" for k, v in t.items() if k != "total")
          + f"; check after TetGen {r['check']['seconds']:.2f}")
    print(f"       TetGen alone {alone:.2f} s (malloc on huge pages {alone_thp:.2f} s), in the "
          f"run {tetgen:.2f} s; whole run (wall) / TetGen alone {wall / alone:.2f} "
          f"({wall / alone_thp:.2f}; / TetGen in the run {wall / tetgen:.2f}); everything but TetGen {layer:.2f} s = "
          f"{(c['elements'] - c['inviscid_tets']) / layer / 1e6:.2f} M layer elements/s; "
          f"the run's own work {busy:.2f} s (waited for TetGen {f['waited_s']:.2f} s, "
          f"started ahead: {f['started_ahead']}); "
          f"{wall / c['elements'] * 1e6:.2f} us per element; peak reached in {first}, "
          f"TetGen's worker {f['worker_peak_mb']:.0f} MB; both at once (sampled) {together:.0f} MB = "
          f"{together * 1048576 / c['elements']:.0f} B/elem")
    # The fill's TetGen calls (inner then outer part when cut at the first shell, one when not):
    # each one's seconds and tets, and the imbalance, the longest over the mean.
    ps, pt = f["tetgen_parts_s"], f["tetgen_parts_tets"]
    print("       fill parts: " + ", ".join(f"{s_:.2f} s {t_} tets" for s_, t_ in zip(ps, pt))
          + f"; imbalance (max / mean seconds) {max(ps) / (sum(ps) / len(ps)):.2f}")
    # Growth by part: the whole run's time per element mixes TetGen's (per inviscid tet) with
    # the layer work's (per layer element), and the family's inviscid share changes.
    rate[m] = (wall / c["elements"], tetgen / c["inviscid_tets"],
               busy / (c["elements"] - c["inviscid_tets"]), c["inviscid_tets"] / c["elements"])
    print(f"       per part: TetGen {rate[m][1] * 1e6:.2f} us per inviscid tet, the run's own work "
          f"{rate[m][2] * 1e6:.3f} us per layer element; inviscid tets {100 * rate[m][3]:.1f}% of the elements")
a, b = members[0], members[-1]
print(f"growth mesh {a} -> {b} (time per unit, last / first): whole run per element "
      f"{rate[b][0] / rate[a][0]:.2f}, TetGen per inviscid tet {rate[b][1] / rate[a][1]:.2f}, "
      f"the run's own work per layer element {rate[b][2] / rate[a][2]:.2f}")
PY
