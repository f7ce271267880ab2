// prismesh — template shared_fan (dual convex corner, and its non-Lipschitz saddle case): two
// convex ridges and concave ones. The faces split into two groups at the two convex ridges
// only, so the node is treated as a convex-convex ridge node: the two ridges are neighbours and
// share the node's fan; the concave ridges need nothing (paper Sec. II-D-3, Fig. 12, 13). At a
// saddle the blend directions along both ridges are smoothed too, so their fans turn alike.
#include "plugins/blend/groups.h"

namespace prismesh {
namespace {

class SharedFan : public ConvexGroupsTemplate {};

class SaddleFan : public SharedFan {
 public:
  bool smooths_ridges() const override { return true; }
};

}  // namespace

PRISMESH_TEMPLATE(SharedFan, NodeClass::dual_convex_corner, "shared_fan",
                  "two groups at the two convex ridges, which share the node's fan (Fig. 12)");
PRISMESH_TEMPLATE(SaddleFan, NodeClass::non_lipschitz, "shared_fan",
                  "saddle: two groups at the convex ridges sharing one fan, the ridges' blend "
                  "directions smoothed (Fig. 13)");

}  // namespace prismesh
