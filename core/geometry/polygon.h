// prismesh — triangles of one polygon face of a surface file (OBJ, OFF, PLY faces of 4 or more
// corners). A fan from the first corner folds a concave polygon onto itself, which read_surface
// would accept and the normals stage meet as a fold; so a polygon that is not convex in its own
// plane is cut into ears instead, and one that crosses itself is refused.
#pragma once
#include <array>
#include <vector>

#include "core/vec.h"

namespace prismesh {

enum class PolygonCut { ok, self_intersecting };

// Appends the triangles of polygon `loop` (indices into `points`, in order, at least 3) to
// `out`, wound as the polygon. A polygon of no area (all corners on one line) is fanned:
// read_surface names its zero-area triangles.
PolygonCut triangulate_polygon(const std::vector<Vec3>& points, const std::vector<int>& loop,
                               std::vector<std::array<int, 3>>& out);

}  // namespace prismesh
