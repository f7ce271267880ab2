// prismesh — template convex_convex_ridge/fan (default): the faces split into two groups at the
// node's convex ridges; across the ridge a fan of directions sized so the outer-layer blend
// cells are about `width` times as wide as the neighbouring outer prisms (angle step ~ width x
// edge length / H, paper Sec. II-B); per fan segment a layer-1 prism and hexes above.
#include "plugins/blend/groups.h"

namespace prismesh {
namespace {

class FanRidge : public ConvexGroupsTemplate {
 public:
  explicit FanRidge(Params& p)
      : width_(p.number("width", 1,
                        "outer-layer blend cells' width, in widths of the outer prisms beside "
                        "them (smaller: finer fans)",
                        Range::between(0.01, 100))),
        most_(p.integer("max_segments", 64, "most segments of a fan", Range{1, 1000})) {}
  int fan_segments(double turn, double H, double edge_length) const override {
    return outer_matched_segments(turn, H, edge_length, width_, most_);
  }

 private:
  double width_;
  int most_;
};

}  // namespace

PRISMESH_TEMPLATE(FanRidge, NodeClass::convex_convex_ridge, "fan",
                  "two groups, a fan across the ridge sized to the outer layer; prism + hexes");

}  // namespace prismesh
