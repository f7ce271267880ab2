// prismesh — ParaView's VTK XML unstructured grids (raw appended binary). NAME.vtu holds the
// cells, with cell data element_type (0 tet, 1 pyramid, 2 prism, 3 hex), layer (1..N, 0 in the
// fill), kind (0 layer prism, 1 ridge blend, 2 cusp blend, 3 corner blend, 4 outer split,
// 5 fill; core/volume_mesh.h) and node_class (Table 1's class of a blend's node, -1 otherwise);
// VTK's wedge is permuted from ours (its first triangle faces away from its second). Beside it,
// NAME_boundary.vtu holds the boundary faces (triangles and quads, wound into the fluid) on the
// points they use, with cell data patch (the patch's tag, as in the .mapbc and the Gmsh physical
// names) and patch_kind (0 wall, 1 farfield), so ParaView colours the boundary by patch.
#pragma once
#include <string>

#include "core/io/atomic_file.h"
#include "core/volume_mesh.h"

namespace prismesh {

std::string vtu_boundary_path(const std::string& path);
// Writes NAME.vtu and NAME_boundary.vtu.
void write_vtu(const VolumeMesh& m, const std::string& path, StagedFiles& files);
void write_vtu_boundary(const VolumeMesh& m, const std::string& path, StagedFiles& files);

}  // namespace prismesh
