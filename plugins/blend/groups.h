// prismesh — how the templates group a node's faces (paper Sec. II-A): the shared helpers and
// the base of the templates that split at convex ridges.
#pragma once
#include "core/blend_template.h"
#include "core/layers/edge_stacks.h"

namespace prismesh {

// Templates whose node's faces split into groups at its convex ridges (ridges, dual convex and
// saddle nodes, pure convex corners).
class ConvexGroupsTemplate : public BlendTemplate {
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
