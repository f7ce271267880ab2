// prismesh — edge blend stacks.
#include "plugins/blend/edge_stacks.h"

#include <sstream>

#include "core/errors.h"

namespace prismesh {
namespace {

std::string where(const BlendBuilder& b, EH e, const char* what) {
  std::ostringstream s;
  auto h = b.m.halfedge_handle(e, 0);
  s << what << " of edge " << b.m.from_vertex_handle(h).idx() << "-" << b.m.to_vertex_handle(h).idx();
  return s.str();
}

}  // namespace

void ridge_stack(BlendBuilder& b, EH e) {
  const EdgeFan& f = b.fan(e);
  const auto& A = f.seq[0];
  const auto& B = f.seq[1];
  if (A.size() != B.size() || A.size() < 2)
    throw GeometryError(where(b, e, "ridge blend") + ": fan sizes differ at its ends (" +
                        std::to_string(A.size()) + " vs " + std::to_string(B.size()) + ")");
  auto h = b.m.halfedge_handle(e, 0);
  const NodeClass cls = b.node_class(b.m.from_vertex_handle(h));
  const int N = b.layers();
  for (size_t j = 0; j + 1 < A.size(); ++j) {
    const auto cls8 = static_cast<std::int8_t>(cls);
    int pri[6] = {b.vertex(A[j], 0), b.vertex(A[j], 1), b.vertex(A[j + 1], 1),
                  b.vertex(B[j], 0), b.vertex(B[j], 1), b.vertex(B[j + 1], 1)};
    b.add(CellType::prism, pri, {1, CellKind::ridge_blend, cls8});
    for (int i = 2; i <= N; ++i) {
      int hex[8] = {b.vertex(A[j], i - 1), b.vertex(A[j + 1], i - 1), b.vertex(B[j + 1], i - 1),
                    b.vertex(B[j], i - 1), b.vertex(A[j], i),     b.vertex(A[j + 1], i),
                    b.vertex(B[j + 1], i), b.vertex(B[j], i)};
      b.add(CellType::hex, hex, {static_cast<std::int16_t>(i), CellKind::ridge_blend, cls8});
    }
  }
}

void cusp_stack(BlendBuilder& b, EH e) {
  const EdgeFan& f = b.fan(e);
  const int single = f.seq[0].size() == 1 ? 0 : 1;
  const auto& F = f.seq[1 - single];
  if (f.seq[single].size() != 1 || F.size() < 2)
    throw GeometryError(where(b, e, "cusp blend") + ": needs one curve at one end and a fan at the other");
  auto h = b.m.halfedge_handle(e, 0);
  VH cnode = single == 0 ? b.m.from_vertex_handle(h) : b.m.to_vertex_handle(h);
  const auto cls8 = static_cast<std::int8_t>(b.node_class(cnode));
  const int C = f.seq[single][0];
  const int N = b.layers();
  for (size_t j = 0; j + 1 < F.size(); ++j) {
    // Layer 1 is the ridge stack's prism with one end collapsed to the single curve: the
    // five-vertex wedge (c, c1, b, bj, bk) with triangles (b, bj, bk), (c1, bj, bk) and quads
    // (c, b, bj, c1), (c, b, bk, c1), Fig. 8.
    const int c = b.vertex(C, 0), c1 = b.vertex(C, 1), bb = b.vertex(F[j], 0);
    const int bj = b.vertex(F[j], 1), bk = b.vertex(F[j + 1], 1);
    const std::array<int, 6> wedge = single == 0 ? std::array<int, 6>{c, c1, c1, bb, bj, bk}
                                                 : std::array<int, 6>{bb, bj, bk, c, c1, c1};
    const Vec3 mid = 0.5 * (b.p(bj) + b.p(bk));
    const Vec3 centroid = (b.p(c) + b.p(c1) + b.p(bb) + b.p(bj) + b.p(bk)) / 5;
    // The Steiner point goes just inside, near the midpoint of the triangles' shared edge, along
    // their mean inward normal (Sec. II-C): not at the centroid, so the two pyramids, whose bases
    // share three vertices, keep volume. Of a few such points the one whose worst piece is best
    // is taken.
    Vec3 n1 = triangle_normal(b.p(bb), b.p(bj), b.p(bk)).normalized();
    Vec3 n2 = triangle_normal(b.p(c1), b.p(bj), b.p(bk)).normalized();
    if (n1.dot(centroid - mid) < 0) n1 = -n1;
    if (n2.dot(centroid - mid) < 0) n2 = -n2;
    Vec3 inward = (n1 + n2).normalized();
    if (!finite(inward)) inward = (centroid - mid).normalized();
    const double reach = (centroid - mid).norm();
    const int sp = b.add_point(mid);
    auto pieces = [&] { return pieces_around(CellType::prism, wedge.data(), sp, nullptr, b.ctx.mesh.points); };
    double best = -1;
    Vec3 best_pos = mid + 0.25 * reach * inward;
    for (double t : {0.25, 0.4, 0.15, 0.6, 0.08, 0.8}) {
      for (const Vec3& x : {Vec3(mid + t * reach * inward), Vec3(mid + t * (centroid - mid))}) {
        b.ctx.mesh.points[sp] = x;
        double q = 1;
        for (const Piece& p : pieces()) q = std::min(q, b.quality(p.type, p.nodes.data()));
        if (q > best) best = q, best_pos = x;
      }
    }
    // With no valid candidate the wedge stays invalid for the heights stage to resolve.
    b.ctx.mesh.points[sp] = best_pos;
    for (const Piece& p : pieces()) b.add(p.type, p.nodes.data(), {1, CellKind::cusp_blend, cls8});
    for (int i = 2; i <= N; ++i) {
      // The ridge stack's hex with the single end collapsed: a prism.
      const int u = b.vertex(C, i - 1), w = b.vertex(C, i);
      const int pj = b.vertex(F[j], i - 1), pk = b.vertex(F[j + 1], i - 1);
      const int qj = b.vertex(F[j], i), qk = b.vertex(F[j + 1], i);
      const std::array<int, 6> pri = single == 0 ? std::array<int, 6>{u, pk, pj, w, qk, qj}
                                                 : std::array<int, 6>{pj, pk, u, qj, qk, w};
      b.add(CellType::prism, pri.data(), {static_cast<std::int16_t>(i), CellKind::cusp_blend, cls8});
    }
  }
}

}  // namespace prismesh
