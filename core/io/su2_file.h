// prismesh — the SU2 native mesh file (.su2, ASCII): NDIME, NELEM (VTK type ids and VTK node
// order), NPOIN, then NMARK markers, one per boundary patch (MARKER_TAG, MARKER_ELEMS: VTK
// triangles 5 and quads 9). VTK's wedge lists its first triangle against the direction of its
// second (ours along it: the wall triangle, then the one above), so wedges are written
// (0 2 1 3 5 4); tets, pyramids and hexes are in VTK's order already, so every cell has a
// positive volume by SU2's (VTK's) convention. Boundary faces are wound as the mesh has them,
// normals into the fluid. SU2 reads marker names up to whitespace: spaces in a patch name
// become '_'.
#pragma once
#include <string>

#include "core/io/atomic_file.h"
#include "core/volume_mesh.h"

namespace prismesh {

void write_su2(const VolumeMesh& m, const std::string& path, StagedFiles& files);

}  // namespace prismesh
