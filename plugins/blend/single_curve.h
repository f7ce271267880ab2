// prismesh — base of templates whose node may keep one growth curve across an edge: a blended
// edge reaching it from a fan is a cusp stack, emitted by this node (paper Sec. II-C).
#pragma once
#include "core/blend_template.h"
#include "plugins/blend/edge_stacks.h"

namespace prismesh {

class SingleCurveTemplate : public BlendTemplate {
 public:
  void edge_elements(BlendBuilder& b, EH e) const override { cusp_stack(b, e); }
};

// Templates whose node's faces split into groups at its convex ridges (ridges, dual convex and
// saddle nodes, pure convex corners).
class ConvexGroupsTemplate : public SingleCurveTemplate {
 public:
  NodeGroups groups(const SurfaceMesh& m, const NodeStar& s, const NormalOptions& o) const override;
};

// How wide the blends at a node's dividing edges open: the smallest (n_k x n_k+1) . e_k over the
// dividing star edges k, e_k the unit edge direction from the node. A blend across edge k from
// face k to face k+1 has volume only if this is positive (ALGORITHM.md Sec. 4).
double opening(const SurfaceMesh& m, const NodeStar& s, const NodeGroups& g,
               const std::vector<bool>& dividing);

// All faces in one group with one direction.
NodeGroups one_group(const SurfaceMesh& m, const NodeStar& s, const NormalOptions& o);
// Groups split at the given star edges, one direction each.
NodeGroups split_groups(const SurfaceMesh& m, const NodeStar& s, const std::vector<bool>& dividing,
                        const NormalOptions& o);

}  // namespace prismesh
