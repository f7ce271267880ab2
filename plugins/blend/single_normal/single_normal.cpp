// prismesh — template single_normal: one growth direction for the node (average of its unique
// face normals, most visible). Normal nodes, and the concave classes, whose single normal is
// then Laplacian-smoothed with its neighbourhood (paper Sec. II-B, II-C, II-D-1).
#include "plugins/blend/groups.h"

namespace prismesh {
namespace {

class SingleNormal : public BlendTemplate {
 public:
  NodeGroups groups(const SurfaceMesh& m, const NodeStar& s,
                    const NormalOptions& o) const override {
    return one_group(m, s, o);
  }
};

class SmoothedSingleNormal : public SingleNormal {
 public:
  bool smoothed() const override { return true; }
};

}  // namespace

PRISMESH_TEMPLATE(SingleNormal, NodeClass::normal, "single_normal",
                  "one averaged, most visible normal");
PRISMESH_TEMPLATE(SmoothedSingleNormal, NodeClass::concave_cusp, "single_normal",
                  "one normal, smoothed with the concave region (Sec. II-C)");
PRISMESH_TEMPLATE(SmoothedSingleNormal, NodeClass::concave_concave_ridge, "single_normal",
                  "one normal, smoothed with the concave region (Sec. II-B, Fig. 7)");
PRISMESH_TEMPLATE(SmoothedSingleNormal, NodeClass::pure_concave_corner, "single_normal",
                  "one averaged normal, smoothed with the concave region (Sec. II-D-1)");

}  // namespace prismesh
