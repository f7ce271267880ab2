// prismesh — template convex_convex_ridge/single_hex: the simpler alternative to the fan, no
// intermediate directions: one blend cell per layer across each ridge (a prism in layer 1,
// hexes above). Coarser outer blend cells; select it in YAML with
//   normals: {templates: {convex_convex_ridge: single_hex}}
#include "plugins/blend/single_curve.h"

namespace prismesh {
namespace {

class SingleHexRidge : public ConvexGroupsTemplate {
 public:
  int fan_segments(double, double, double) const override { return 1; }
  void edge_elements(BlendBuilder& b, EH e) const override { edge_stack(b, e); }
};

}  // namespace

PRISMESH_TEMPLATE(SingleHexRidge, NodeClass::convex_convex_ridge, "single_hex",
                  "two groups, no fan: one blend prism/hex per layer across the ridge", false);

}  // namespace prismesh
