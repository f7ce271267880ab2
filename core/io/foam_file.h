// prismesh — an OpenFOAM polyMesh written directly (output named .../polyMesh, an existing
// directory): points, faces, owner, neighbour and boundary, ASCII. Cells are numbered as the
// mesh lists them (tets, pyramids, prisms, hexes). Internal faces come first in upper triangular
// order (by owner, then neighbour; owner the lower cell), each wound so its normal points out of
// its owner; then the boundary faces grouped by patch in the mesh's patch order, normals out of
// the domain. Patch types: wall for walls, patch for the farfield (OpenFOAM's generic type,
// which takes any boundary condition).
#pragma once
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/volume_mesh.h"

namespace prismesh {

// Whether `path` names a polyMesh directory (its last component is "polyMesh").
bool is_polymesh(const std::string& path);
// The five files of a polyMesh directory.
std::vector<std::string> polymesh_files(const std::string& path);
// Writes them into temporaries added to `files`. Throws GeometryError if a face is shared by
// more than two cells or a boundary face has no patch (a mesh that passed the check has none).
void write_polymesh(const VolumeMesh& m, const std::string& path, StagedFiles& files);

}  // namespace prismesh
