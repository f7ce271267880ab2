#!/usr/bin/env python3
# Bench helper (not in the test suite): what lies on both sides of the faces checkMesh flags.
# Reads an OpenFOAM case's constant/polyMesh (ASCII, as gmshToFoam writes it) and one of the
# face sets checkMesh writes (skewFaces, nonOrthoFaces, ...), and prints, per pair of cell
# shapes and face size, how many faces, their largest skewness (OpenFOAM's measure, with vertex
# means for the cell centres) and the angle between the two cell centres seen from the face
# centre (near 180 deg across a flat wall's layer; small where two thin cells meet in a crease).
# Given the same mesh as prismesh's VTU (its point numbering is the case's), it also prints what
# made the cells on both sides: cell kind, layer and the node class of a blend's source node.
#   python3 bench/foam_faces.py CASE [SET=skewFaces] [MESH.vtu]
import collections
import math
import re
import struct
import sys

KINDS = ["layer", "ridge_blend", "cusp_blend", "corner_blend", "outer_split", "inviscid"]
CLASSES = ["normal", "convex_cusp", "concave_cusp", "convex_convex_ridge", "convex_concave_ridge",
           "concave_concave_ridge", "pure_concave_corner", "mostly_concave_corner",
           "dual_convex_corner", "pure_convex_corner", "complex_corner", "non_lipschitz"]


def vtu_arrays(path):
    """The appended raw arrays of prismesh's VTU (UInt64 headers), by name."""
    raw = open(path, "rb").read()
    start = raw.index(b"<AppendedData encoding=\"raw\">")
    data = raw.index(b"_", start) + 1
    types = {"Float64": "d", "Int64": "q", "Int32": "i", "UInt8": "B"}
    out = {}
    for m in re.finditer(rb'<DataArray type="(\w+)" Name="(\w+)"[^>]*offset="(\d+)"', raw[:start]):
        at = data + int(m.group(3))
        size = struct.unpack_from("<Q", raw, at)[0]
        code = types[m.group(1).decode()]
        n = size // struct.calcsize(code)
        out[m.group(2).decode()] = struct.unpack_from(f"<{n}{code}", raw, at + 8)
    return out


def cell_origins(path, wanted):
    """kind/layer/class of the VTU's cells whose point sets are in `wanted`."""
    a = vtu_arrays(path)
    conn, offsets = a["connectivity"], a["offsets"]
    firsts = {min(s) for s in wanted}
    found, begin = {}, 0
    for c, end in enumerate(offsets):
        if min(conn[begin:end]) in firsts:
            key = frozenset(conn[begin:end])
            if key in wanted:
                cls = a["node_class"][c]
                found[key] = (KINDS[a["kind"][c]] + (f" {CLASSES[cls]}" if cls >= 0 else ""),
                              a["layer"][c])
        begin = end
    return found


def body(path):
    s = open(path, "rb").read().decode("latin1")
    return s[s.index("}", s.index("FoamFile")) + 1:]


def count_and_rest(s):
    m = re.search(r"\n(\d+)\s*\n?\(", s)
    return int(m.group(1)), s[m.end():]


def labels(path):
    n, rest = count_and_rest(body(path))
    return list(map(int, rest[:rest.index(")")].split()))[:n]


def main():
    case = sys.argv[1]
    which = sys.argv[2] if len(sys.argv) > 2 else "skewFaces"
    d = case + "/constant/polyMesh/"
    n, rest = count_and_rest(body(d + "points"))
    P = [tuple(map(float, x.split())) for x in re.findall(r"\(([^()]*)\)", rest)][:n]
    n, rest = count_and_rest(body(d + "faces"))
    F = [list(map(int, x.split())) for x in re.findall(r"\d+\(([^)]*)\)", rest)][:n]
    own, nei = labels(d + "owner"), labels(d + "neighbour")
    bad = labels(d + "sets/" + which)
    faces_of = collections.defaultdict(list)
    for f, c in enumerate(own):
        faces_of[c].append(f)
    for f, c in enumerate(nei):
        faces_of[c].append(f)

    def shape(c):
        q = sum(len(F[f]) == 4 for f in faces_of[c])
        t = sum(len(F[f]) == 3 for f in faces_of[c])
        return {(0, 4): "tet", (3, 2): "prism", (1, 4): "pyramid", (6, 0): "hex"}.get((q, t), f"q{q}t{t}")

    def mean(points):
        return [sum(p[i] for p in points) / len(points) for i in range(3)]

    def centre(c):
        return mean([P[v] for v in {v for f in faces_of[c] for v in F[f]}])

    sub = lambda a, b: [a[i] - b[i] for i in range(3)]
    dot = lambda a, b: sum(a[i] * b[i] for i in range(3))
    cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    norm = lambda a: math.sqrt(dot(a, a))

    def measure(f):
        q = [P[v] for v in F[f]]
        fc = mean(q)
        area = [0.0, 0.0, 0.0]
        for i in range(len(q)):
            area = [area[k] + x for k, x in enumerate(cross(sub(q[i], fc), sub(q[(i + 1) % len(q)], fc)))]
        a, b = centre(own[f]), centre(nei[f])
        dv, cpf = sub(b, a), sub(fc, a)
        sv = sub(cpf, [x * dot(area, cpf) / dot(area, dv) for x in dv])
        unit = [x / (norm(sv) + 1e-300) for x in sv]
        reach = max([0.2 * norm(dv)] + [abs(dot(unit, sub(p, fc))) for p in q])
        u, w = sub(a, fc), sub(b, fc)
        cosine = max(-1.0, min(1.0, dot(u, w) / (norm(u) * norm(w))))
        return norm(sv) / reach, math.degrees(math.acos(cosine))

    rows = collections.defaultdict(list)
    for f in bad:
        if f >= len(nei):
            rows[(shape(own[f]), "boundary", len(F[f]))].append((0.0, 0.0))
            continue
        pair = tuple(sorted((shape(own[f]), shape(nei[f]))))
        rows[pair + (len(F[f]),)].append(measure(f))
    print(f"{len(bad)} faces in {which}")
    for key, v in sorted(rows.items(), key=lambda kv: -len(kv[1])):
        angles = sorted(x[1] for x in v)
        print(f"{len(v):7d}  {key[0]}-{key[1]} ({key[2]} corners)  skewness max {max(x[0] for x in v):.2f}"
              f"  centre angle min {angles[0]:.0f} median {angles[len(angles) // 2]:.0f} max {angles[-1]:.0f} deg")
    if len(sys.argv) > 3:
        points_of = lambda c: frozenset(v for f in faces_of[c] for v in F[f])
        sides = [(own[f], nei[f] if f < len(nei) else -1) for f in bad]
        origin = cell_origins(sys.argv[3], {points_of(c) for pair in sides for c in pair if c >= 0})
        made = lambda c: origin.get(points_of(c), ("?", 0)) if c >= 0 else ("boundary", 0)
        pairs = collections.defaultdict(list)
        for a, b in sides:
            x, y = sorted((made(a), made(b)))
            pairs[(x[0], y[0])] += [x[1], y[1]]
        print("made by (prismesh's cell kind and a blend's node class; layers, 0 the fill's):")
        for (a, b), layers in sorted(pairs.items(), key=lambda kv: -len(kv[1])):
            print(f"{len(layers) // 2:7d}  {a} | {b}  layers {min(layers)}-{max(layers)}")


if __name__ == "__main__":
    main()
