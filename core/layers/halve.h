// prismesh — a half model's layer mesh cut back to the half (issue 19). The layer stages built the
// whole body's layers on the mirrored wall; the fill, the writers and the report take the half:
// the cells on the wall's side of the plane, their faces on the plane a symmetry patch.
#pragma once
#include <array>
#include <vector>

#include "core/context.h"

namespace prismesh {

// Keeps the cells and boundary faces on the half model's side, lists the kept cells' faces on the
// plane as the symmetry patch (tag after the wall's), and renumbers the points, the envelope, the
// hole points, ctx.face_prisms and the curves' points (a mirror node's curves keep none). Points
// within round-off of the plane are put on it. A cell with corners on both sides (a blend built
// across the plane: a corner's cap or a ridge lying in it) is refused with a GeometryError naming
// it. Once only (ctx.halved); nothing without a plane.
void halve_layers(Context& ctx);

// Whether wall face f is a mirror image (on the far side of the plane) rather than the input's.
bool mirror_face(const Context& ctx, SurfaceMesh::FaceHandle f);

// The wall the mesh is compared with: the input's triangles (a half model's half).
std::vector<std::array<Vec3, 3>> wall_triangles(const Context& ctx);

// Appends, as the symmetry patch `tag`, the faces on the plane of tets [first, end) of the mesh
// (TetGen's, against the plane's facet), wound into the domain.
void add_plane_faces(VolumeMesh& M, size_t first, const SymmetryPlane& P, int tag);

// One point inside each connected piece of symmetry patch `tag` (the centroid of its first
// face): the layers' footprint on the plane, the holes of the fill's facet there.
std::vector<Vec3> footprint_points(const VolumeMesh& M, int tag);

// The tag of the symmetry patch that halve_layers added (0 if none).
int symmetry_tag(const VolumeMesh& M);

}  // namespace prismesh
