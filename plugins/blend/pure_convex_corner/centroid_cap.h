// prismesh — the corner cap of nodes with 3+ face groups (paper Sec. II-D-1, Fig. 9): the fans
// of the node's dividing edges bound a spherical polygon of directions, covered here by
// triangles from one curve at its centroid direction (the paper's fallback); under each cap
// triangle a tet in layer 1 and prisms above.
#pragma once
#include "plugins/blend/single_curve.h"

namespace prismesh {

class CentroidCap : public ConvexGroupsTemplate {
 public:
  void cavity_curves(Context& ctx, VH v) const override;
  void node_elements(BlendBuilder& b, VH v) const override;
};

// The polygon of curves around a corner: the fans of its dividing edges in star order (clockwise
// seen from the fluid).
std::vector<int> corner_polygon(SurfaceMesh& m, VH v);

}  // namespace prismesh
