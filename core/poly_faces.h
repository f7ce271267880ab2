// prismesh — a volume mesh as OpenFOAM sees it: every face once, with an owner and (inside) a
// neighbour, internal faces first in upper triangular order (owner the lower cell, by owner then
// neighbour), each wound out of its owner; then the boundary faces grouped by patch in the
// mesh's patch order. Cells are numbered as the mesh lists them (tets, pyramids, prisms,
// hexes). Shared by the polyMesh writer and the quality figures (mesh_quality.h).
#pragma once
#include <array>
#include <vector>

#include "core/volume_mesh.h"

namespace prismesh {

struct PolyFace {
  std::array<int, 4> cycle;  // wound out of the owner; cycle[3] = -1 for a triangle
  int owner, neighbour;      // neighbour -1 on the boundary
  int patch;                 // index into m.tags on the boundary, else -1
  int size() const { return cycle[3] < 0 ? 3 : 4; }
};

// Throws GeometryError if a face is shared by more than two cells or a boundary face has no
// patch (a mesh that passed the check has neither). Unordered (`ordered` false), the faces come
// in the face index's order, still the same on any thread count, and boundary faces have no
// patch (-1): for passes that need neither, at less cost.
std::vector<PolyFace> poly_faces(const VolumeMesh& m, bool ordered = true);
// The number of internal faces (first, when ordered).
size_t internal_faces(const std::vector<PolyFace>& faces);

}  // namespace prismesh
