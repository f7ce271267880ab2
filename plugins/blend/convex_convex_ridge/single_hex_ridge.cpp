// prismesh — template convex_convex_ridge/single_hex: the simpler alternative to the fan, no
// intermediate directions: one blend cell per layer across each ridge chain through these nodes
// (a prism in layer 1, hexes above). Coarser outer blend cells; a chain between two corners
// (no ridge node on it) keeps the fans its corners' templates ask for. Select it in YAML with
//   normals: {templates: {convex_convex_ridge: single_hex}}
#include "plugins/blend/groups.h"

namespace prismesh {
namespace {

class SingleHexRidge : public ConvexGroupsTemplate {
 public:
  int fan_segments(double, double, double) const override { return 1; }
  int max_fan_segments() const override { return 1; }
};

}  // namespace

PRISMESH_TEMPLATE(SingleHexRidge, NodeClass::convex_convex_ridge, "single_hex",
                  "two groups, no fan: one blend prism/hex per layer across the ridge");

}  // namespace prismesh
