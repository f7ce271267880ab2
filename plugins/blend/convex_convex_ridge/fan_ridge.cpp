// prismesh — template convex_convex_ridge/fan (default): the faces split into two groups at the
// node's convex ridges; across the ridge a fan of directions sized so the outer-layer blend
// hexes are about as wide as the neighbouring outer prisms (angle step ~ edge length / H, paper
// Sec. II-B); per fan segment a layer-1 prism and hexes above.
#include <cmath>

#include "plugins/blend/single_curve.h"

namespace prismesh {
namespace {

class FanRidge : public ConvexGroupsTemplate {
 public:
  int fan_segments(double turn, double H, double edge_length) const override {
    return std::clamp(static_cast<int>(std::ceil(turn * H / edge_length - 1e-9)), 1, 64);
  }
  void edge_elements(BlendBuilder& b, EH e) const override { edge_stack(b, e); }
};

}  // namespace

PRISMESH_TEMPLATE(FanRidge, NodeClass::convex_convex_ridge, "fan",
                  "two groups, a fan across the ridge sized to the outer layer; prism + hexes",
                  true);

}  // namespace prismesh
