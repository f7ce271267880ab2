// prismesh — template wedge (convex cusp, convex-concave ridge, mostly concave corner): a node
// with one convex ridge keeps one normal when it is visible from all its faces (the mostly
// concave corner always splits); otherwise its faces split into two groups at the ridge and at
// the non-concave edge with the largest convex turn whose groups open a gap for the blend
// (ALGORITHM.md Sec. 3, paper Sec. II-D-2). Where its one curve meets the fan of the ridge
// neighbour, the cusp stack fills the five-vertex wedge of layer 1 (Sec. II-C, Fig. 8; see
// edge_stacks.h) with prisms above.
#include "core/errors.h"
#include "plugins/blend/groups.h"

namespace prismesh {
namespace {

class WedgeCusp : public BlendTemplate {
 public:
  explicit WedgeCusp(bool smoothed = false, bool always_split = false)
      : smoothed_(smoothed), always_split_(always_split) {}
  bool smoothed() const override { return smoothed_; }
  NodeGroups groups(const SurfaceMesh& m, const NodeStar& s,
                    const NormalOptions& o) const override {
    if (!always_split_) {
      try {
        return one_group(m, s, o);
      } catch (const GeometryError&) {
        // Not visible: split at a second dividing edge.
      }
    }
    auto kind = OpenMesh::getProperty<OpenMesh::EdgeHandle, EdgeKind>(const_cast<SurfaceMesh&>(m),
                                                                      prop::edge_kind);
    auto turn = OpenMesh::getProperty<OpenMesh::EdgeHandle, double>(const_cast<SurfaceMesh&>(m),
                                                                    prop::edge_turn);
    std::vector<bool> d = convex_ridges(m, s);
    // Of the non-concave edges, the paper takes the most convex. Among near-equal ones (a flat
    // region has many), the one whose two groups open a gap at both dividing edges is needed.
    int best = -1;
    double best_open = -1e300, best_turn = -1e300;
    for (size_t k = 0; k < s.size(); ++k) {
      EH e = m.edge_handle(s.after[k]);
      if (d[k] || kind[e] == EdgeKind::concave_ridge) continue;
      std::vector<bool> dk = d;
      dk[k] = true;
      NodeGroups g;
      try {
        g = split_groups(m, s, dk, o);
      } catch (const GeometryError&) {
        continue;
      }
      const double open = opening(m, s, g, dk);
      // Openings within 0.05 count as equal; then the larger convex turn wins.
      const bool better =
          open > best_open + 0.05 || (open > best_open - 0.05 && turn[e] > best_turn);
      if (best < 0 || better) best = static_cast<int>(k), best_open = open, best_turn = turn[e];
    }
    if (best < 0)
      throw GeometryError("no second dividing edge at node " + std::to_string(s.v.idx()));
    d[best] = true;
    return split_groups(m, s, d, o);
  }

 private:
  bool smoothed_, always_split_;
};

class SmoothedWedgeCusp : public WedgeCusp {
 public:
  SmoothedWedgeCusp() : WedgeCusp(true) {}
};

// The mostly concave corner always takes two normals (Sec. II-D-2): one averaged over faces on
// both sides of its concave ridges shears the layers of the walls meeting there.
class SplitWedgeCusp : public WedgeCusp {
 public:
  SplitWedgeCusp() : WedgeCusp(false, true) {}
};

}  // namespace

PRISMESH_TEMPLATE(
    WedgeCusp, NodeClass::convex_cusp, "wedge",
    "one normal if visible (else two groups); the cusp wedge as 2 tets per fan segment");
PRISMESH_TEMPLATE(
    SmoothedWedgeCusp, NodeClass::convex_concave_ridge, "wedge",
    "one smoothed normal if visible (else two groups); cusp wedge on the convex ridge");
PRISMESH_TEMPLATE(
    SplitWedgeCusp, NodeClass::mostly_concave_corner, "wedge",
    "two groups at the convex ridge and the most convex edge; cusp wedge (Sec. II-D-2)");

}  // namespace prismesh
