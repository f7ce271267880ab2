#!/usr/bin/python3
"""prismesh e2e: a .su2 mesh read by an independent reader (Debian's python3-meshio) has the
run's cell and point counts, and every cell a positive volume by VTK's own outward faces (the
convention SU2 reads: VTK type ids and node order).
usage: su2_meshio_check.py PRISMESH PIPELINE SURFACE"""
import json
import subprocess
import sys
import tempfile

import meshio
import numpy as np

# VTK's faces of each cell (vtkTetra, vtkPyramid, vtkWedge, vtkHexahedron), normals outward.
FACES = {
    "tetra": [[0, 2, 1], [0, 1, 3], [1, 2, 3], [2, 0, 3]],
    "pyramid": [[0, 3, 2, 1], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
    "wedge": [[0, 1, 2], [3, 5, 4], [0, 3, 4, 1], [1, 4, 5, 2], [2, 5, 3, 0]],
    "hexahedron": [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6],
                   [3, 0, 4, 7]],
}


def volumes(points, kind, cells):
    """Divergence sum over the outward faces, each fanned from its centroid."""
    vol = np.zeros(len(cells))
    for face in FACES[kind]:
        corners = points[cells[:, face]]  # cells x corners x 3
        centre = corners.mean(axis=1)
        for k in range(len(face)):
            a, b = corners[:, k], corners[:, (k + 1) % len(face)]
            vol += np.einsum("ij,ij->i", centre, np.cross(a, b)) / 6
    return vol


def main():
    prismesh, pipeline, surface = sys.argv[1:4]
    with tempfile.TemporaryDirectory() as work:
        run = subprocess.run([prismesh, "run", pipeline, "--input", surface, "--output",
                              work + "/m.su2", "--report", work + "/r.json"],
                             capture_output=True, text=True)
        if run.returncode:
            sys.exit("prismesh failed: " + run.stderr.strip().splitlines()[-1])
        counts = json.load(open(work + "/r.json"))["counts"]
        mesh = meshio.read(work + "/m.su2")
    if len(mesh.points) != counts["vertices"]:
        sys.exit(f"{len(mesh.points)} points read, the run has {counts['vertices']}")
    cells, worst = 0, np.inf
    for block in mesh.cells:
        if block.type not in FACES:
            continue
        v = volumes(np.asarray(mesh.points, dtype=float), block.type, np.asarray(block.data))
        cells += len(v)
        worst = min(worst, v.min())
        if (v <= 0).any():
            sys.exit(f"{int((v <= 0).sum())} {block.type} cells with volume <= 0 by VTK's faces")
    if cells != counts["elements"]:
        sys.exit(f"{cells} cells read, the run has {counts['elements']}")
    print(f"{cells} cells, every volume positive by VTK's faces (least {worst:.3g})")


main()
