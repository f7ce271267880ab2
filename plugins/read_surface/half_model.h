// prismesh — a half model (issue 19): an open surface whose boundary lies on a symmetry plane,
// and the same surface mirrored whole about it, which the layer stages then work on (every node's
// star complete, so its normals, ridges and blends are those of the whole body).
#pragma once
#include <optional>

#include "core/symmetry_plane.h"
#include "plugins/read_surface/surface_checks.h"

namespace prismesh {

// The plane of an open surface's boundary: `given`, or the one axis plane holding every boundary
// edge. `tol` (model units) is how far a point may be from it and count as on it. Refuses, naming
// the triangle, a boundary not on the plane, a triangle across it or in it, and a vertex touching
// it away from the boundary.
SymmetryPlane boundary_plane(const RawSurface& raw, const CheckedSurface& open,
                             const std::optional<SymmetryPlane>& given, double tol);

// The half's triangles, their boundary points moved exactly onto the plane, then their mirror
// images wound the other way (each from the same place in the file).
RawSurface mirrored_whole(const RawSurface& raw, const CheckedSurface& open,
                          const SymmetryPlane& plane, double tol);

}  // namespace prismesh
