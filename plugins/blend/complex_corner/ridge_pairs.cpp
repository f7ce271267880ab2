// prismesh — template complex_corner/ridge_pairs: 3+ convex and 1+ concave ridges. Treated as a
// pure convex corner the cavity is degenerate (paper Sec. II-D-4, Fig. 14c); the paper glues
// the blends of two adjacent convex ridges so the node becomes a convex-convex ridge node plus
// convex cusps. Here: the two convex ridges that divide the faces into two visible groups whose
// blends open widest share the node's fan (a ridge passing through), and every other convex
// ridge ends at the node as a cusp (its faces share the group's curve there). If no pair gives
// two visible groups, the node falls back to the corner cap over all its groups.
#include "core/errors.h"
#include "core/layers/edge_stacks.h"
#include "plugins/blend/groups.h"
#include "plugins/blend/pure_convex_corner/centroid_cap.h"

namespace prismesh {
namespace {

class RidgePairs : public CentroidCap {
 public:
  NodeGroups groups(const SurfaceMesh& m, const NodeStar& s,
                    const NormalOptions& o) const override {
    const std::vector<bool> convex = convex_ridges(m, s);
    std::vector<size_t> ridges;
    for (size_t k = 0; k < s.size(); ++k)
      if (convex[k]) ridges.push_back(k);
    NodeGroups best;
    double best_open = 0;
    for (size_t a = 0; a < ridges.size(); ++a)
      for (size_t b = a + 1; b < ridges.size(); ++b) {
        std::vector<bool> d(s.size(), false);
        d[ridges[a]] = d[ridges[b]] = true;
        NodeGroups g;
        try {
          g = split_groups(m, s, d, o);
        } catch (const GeometryError&) {
          continue;  // a group is not visible
        }
        const double open = opening(m, s, g, d);
        if (open > best_open) best_open = open, best = g;
      }
    if (!best.direction.empty()) return best;
    return CentroidCap::groups(m, s, o);
  }
};

}  // namespace

PRISMESH_TEMPLATE(RidgePairs, NodeClass::complex_corner, "ridge_pairs",
                  "two convex ridges share the fan, the others end as cusps (Sec. II-D-4)");

}  // namespace prismesh
