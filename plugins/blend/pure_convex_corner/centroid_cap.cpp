// prismesh — template pure_convex_corner/centroid_cap: faces split at the 3+ convex ridges; the
// fans of the incident ridges bound a spherical polygon around the corner, covered by a fan of
// triangles from one curve at its centroid direction (the paper's fallback of Sec. II-D-1).
// Under each cap triangle: a tet in layer 1, prisms above.
#include "plugins/blend/pure_convex_corner/centroid_cap.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/layers/edge_stacks.h"
#include "plugins/blend/groups.h"

namespace prismesh {

std::vector<int> corner_polygon(SurfaceMesh& m, VH v) {
  auto fan = OpenMesh::getProperty<OpenMesh::EdgeHandle, EdgeFan>(m, prop::edge_fan);
  NodeStar s = node_star(m, v);
  std::vector<int> poly;
  for (size_t k = 0; k < s.size(); ++k) {
    const HH h = s.after[k];  // outgoing from v, in face k
    const EH e = m.edge_handle(h);
    const bool forward = h == m.halfedge_handle(e, 0);
    std::vector<int> seq = fan[e].seq[forward ? 0 : 1];
    if (seq.size() < 2) continue;
    if (!forward) std::reverse(seq.begin(), seq.end());  // from face k to face k + 1
    if (!poly.empty() && poly.back() == seq.front()) seq.erase(seq.begin());
    poly.insert(poly.end(), seq.begin(), seq.end());
  }
  if (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
  return poly;
}

Vec3 cap_centre(const GrowthCurves& C, const std::vector<int>& poly) {
  Vec3 c = Vec3::Zero();
  for (size_t k = 0; k < poly.size(); ++k) {
    const Vec3 &a = C.direction[poly[k]], &b = C.direction[poly[(k + 1) % poly.size()]];
    c += std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * (a + b);
  }
  return c.normalized();
}

void refuse_folded_cap(const GrowthCurves& C, const Cap& cap, VH v) {
  int folds = 0;
  for (const auto& t : cap.triangles) {
    const Vec3 &a = C.direction[t[0]], &b = C.direction[t[1]], &e = C.direction[t[2]];
    folds += (b - a).cross(e - a).dot(a + b + e) >= 0;
  }
  if (folds > 0)
    throw GeometryError("corner cap at node " + std::to_string(v.idx()) + " folds: " +
                        std::to_string(folds) + " of its " + std::to_string(cap.triangles.size()) +
                        " triangles face the wall (a polygon of fans not star-shaped from its "
                        "centre)");
}

void CentroidCap::cavity_curves(Context& ctx, VH v) const {
  std::vector<int> poly = corner_polygon(ctx.surface, v);
  if (poly.size() < 3)
    throw GeometryError("corner cap at node " + std::to_string(v.idx()) + " has " +
                        std::to_string(poly.size()) + " directions");
  const int centre = ctx.curves.add(v.idx(), cap_centre(ctx.curves, poly), 0);
  Cap cap;
  for (size_t k = 0; k < poly.size(); ++k)
    cap.triangles.push_back({centre, poly[k], poly[(k + 1) % poly.size()]});
  refuse_folded_cap(ctx.curves, cap, v);
  OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, Cap>(ctx.surface, prop::cap)[v] = cap;
}
void CentroidCap::node_elements(BlendBuilder& b, VH v) const {
  auto caps = OpenMesh::getProperty<OpenMesh::VertexHandle, Cap>(b.m, prop::cap);
  const auto cls8 = static_cast<std::int8_t>(b.node_class(v));
  // The polygon runs in star order, clockwise seen from the fluid, so the cap triangle
  // (centre, d_k, d_k+1) faces the node: tet (centre, d_k, d_k+1, node) and prisms with their
  // bottom reversed are the positive orders.
  for (const auto& t : caps[v].triangles) {
    int tet[4] = {b.vertex(t[0], 1), b.vertex(t[1], 1), b.vertex(t[2], 1), b.vertex(t[0], 0)};
    b.add(CellType::tet, tet, {1, CellKind::corner_blend, cls8});
    for (int i = 2; i <= b.layers(); ++i) {
      int pri[6] = {b.vertex(t[0], i - 1), b.vertex(t[2], i - 1), b.vertex(t[1], i - 1),
                    b.vertex(t[0], i),     b.vertex(t[2], i),     b.vertex(t[1], i)};
      b.add(CellType::prism, pri, {static_cast<std::int16_t>(i), CellKind::corner_blend, cls8});
    }
  }
}

PRISMESH_TEMPLATE(CentroidCap, NodeClass::pure_convex_corner, "centroid_cap",
                  "groups at the ridges; cap over the fans from one centroid curve; tet + prisms");

}  // namespace prismesh
