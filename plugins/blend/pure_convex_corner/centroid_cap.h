// prismesh — the corner cap of nodes with 3+ face groups (paper Sec. II-D-1, Fig. 9): the fans
// of the node's dividing edges bound a spherical polygon of directions, covered here by
// triangles from one curve at its centroid direction (the paper's fallback); under each cap
// triangle a tet in layer 1 and prisms above.
#pragma once
#include "plugins/blend/groups.h"

namespace prismesh {

class CentroidCap : public ConvexGroupsTemplate {
 public:
  void cavity_curves(Context& ctx, VH v) const override;
  void node_elements(BlendBuilder& b, VH v) const override;
};

// The polygon of curves around a corner: the fans of its dividing edges in star order (clockwise
// seen from the fluid).
std::vector<int> corner_polygon(SurfaceMesh& m, VH v);

// The polygon's perimeter centroid: the mean of its edges' midpoints weighted by their arcs. The
// mean of its points is not used: a fan in many segments beside fans in few (a 164 deg
// trailing edge beside 90 deg ridges) pulls it onto the fine fan's arc.
Vec3 cap_centre(const GrowthCurves& C, const std::vector<int>& poly);

// Refuses a cap with a triangle not clockwise seen from the fluid: one folded over its
// neighbours, whose tets would overlap theirs. A triangle's sense is judged from its own
// direction, not from the centre: near the rim of a wide cap the two disagree.
void refuse_folded_cap(const GrowthCurves& C, const Cap& cap, VH v);

}  // namespace prismesh
