// prismesh — the symmetry plane's facet of a half model's fill (issue 19). TetGen triangulates a
// facet itself from its polygons, and -Y keeps that triangulation, adding no point on it: so the
// facet is given as segments (the farfield's outline on the plane and the envelope's trace, the
// layers' top edges there) with points of our own between them, graded from the trace's spacing
// out to L as the fill is, and a hole point inside each loop of the trace (the layers' footprint,
// whose faces are the layer cells' own). Every point of it lies exactly on the plane.
#pragma once
#include <array>
#include <vector>

#include "core/symmetry_plane.h"
#include "plugins/tetgen_fill/tetgen_call.h"

namespace prismesh {

struct PlaneFacet {
  std::vector<std::array<int, 2>> segments;  // input points of `in`: the outline, then the trace
  size_t outline = 0;
  std::vector<Vec3> points;  // new points, for the caller to append
  std::vector<double> target;
};

// `in` holds the envelope's triangles [0, envelope_triangles) then the farfield's, whose open
// edges are the outline; the targets of the envelope's points set the spacing at the trace, L
// caps it, and it grows by `grading` per unit distance from the trace.
PlaneFacet plane_facet(const SymmetryPlane& P, const TetgenInput& in, size_t envelope_triangles,
                       double L, double grading);

}  // namespace prismesh
