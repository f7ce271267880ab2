// prismesh — edge and node classification.
#include "plugins/classify/classify_surface.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace prismesh {

double edge_turn(const SurfaceMesh& m, SurfaceMesh::EdgeHandle e) {
  auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
  Vec3 n1 = face_normal(m, m.face_handle(h0)).normalized();
  Vec3 n2 = face_normal(m, m.face_handle(h1)).normalized();
  double turn = std::acos(std::clamp(n1.dot(n2), -1.0, 1.0));
  // Convex when the far vertex of the second face lies below the plane of the first (the fluid
  // is on the outside of the bend), ALGORITHM.md Sec. 1.
  Vec3 far = point(m, m.to_vertex_handle(m.next_halfedge_handle(h1)));
  double below = n1.dot(far - point(m, m.from_vertex_handle(h0)));
  return below < 0 ? turn : -turn;
}

ClassifySummary classify_surface(SurfaceMesh& m, const ClassifyOptions& opt) {
  auto kind = OpenMesh::getOrMakeProperty<OpenMesh::EdgeHandle, EdgeKind>(m, prop::edge_kind);
  auto turn = OpenMesh::getOrMakeProperty<OpenMesh::EdgeHandle, double>(m, prop::edge_turn);
  auto cls = OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
  const double convex_min = opt.ridge_angle_deg * M_PI / 180;
  const double concave_min = opt.concave_angle_deg * M_PI / 180;
  ClassifySummary s;
  for (auto e : m.edges()) {
    double t = edge_turn(m, e);
    turn[e] = t;
    if (t > convex_min) {
      kind[e] = EdgeKind::convex_ridge;
      ++s.convex_ridges;
    } else if (t < 0 && -t >= concave_min) {
      kind[e] = EdgeKind::concave_ridge;
      ++s.concave_ridges;
    } else {
      kind[e] = EdgeKind::normal;
    }
  }
  for (auto v : m.vertices()) {
    int cx = 0, cc = 0;
    std::vector<EdgeKind> cycle;  // ridges in cyclic order around v
    for (auto h : m.voh_range(v)) {
      EdgeKind k = kind[m.edge_handle(h)];
      if (k == EdgeKind::normal) continue;
      (k == EdgeKind::convex_ridge ? cx : cc)++;
      cycle.push_back(k);
    }
    NodeClass c = classify_counts(cx, cc);
    // Non-Lipschitz (saddle): 2 convex + 2 concave alternating around the node (Sec. II-D-3).
    if (c == NodeClass::dual_convex_corner && cc == 2 && cycle[0] != cycle[1] &&
        cycle[1] != cycle[2] && cycle[2] != cycle[3])
      c = NodeClass::non_lipschitz;
    cls[v] = c;
    ++s.nodes[static_cast<int>(c)];
  }
  return s;
}

}  // namespace prismesh
