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
  const std::string w = where(b, e, "ridge blend");
  const int N = b.layers();
  for (size_t j = 0; j + 1 < A.size(); ++j) {
    const auto cls8 = static_cast<std::int8_t>(cls);
    int pri[6] = {b.vertex(A[j], 0), b.vertex(A[j], 1), b.vertex(A[j + 1], 1),
                  b.vertex(B[j], 0), b.vertex(B[j], 1), b.vertex(B[j + 1], 1)};
    b.add(CellType::prism, pri, {1, CellKind::ridge_blend, cls8}, w);
    for (int i = 2; i <= N; ++i) {
      int hex[8] = {b.vertex(A[j], i - 1), b.vertex(A[j + 1], i - 1), b.vertex(B[j + 1], i - 1),
                    b.vertex(B[j], i - 1), b.vertex(A[j], i),     b.vertex(A[j + 1], i),
                    b.vertex(B[j + 1], i), b.vertex(B[j], i)};
      b.add(CellType::hex, hex, {static_cast<std::int16_t>(i), CellKind::ridge_blend, cls8}, w);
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
  const std::string w = where(b, e, "cusp blend");
  const int N = b.layers();
  for (size_t j = 0; j + 1 < F.size(); ++j) {
    // The five-vertex wedge (c, c1, b, bj, bk): triangles (b, bj, bk) and (c1, bj, bk), quads
    // (c, b, bj, c1) and (c, b, bk, c1).
    const int c = b.vertex(C, 0), c1 = b.vertex(C, 1), bb = b.vertex(F[j], 0);
    const int bj = b.vertex(F[j], 1), bk = b.vertex(F[j + 1], 1);
    const Vec3 mid = 0.5 * (b.p(bj) + b.p(bk));
    const Vec3 centroid = (b.p(c) + b.p(c1) + b.p(bb) + b.p(bj) + b.p(bk)) / 5;
    // Mean inward normal of the two triangles at their shared edge (Sec. II-C).
    Vec3 n1 = triangle_normal(b.p(bb), b.p(bj), b.p(bk)).normalized();
    Vec3 n2 = triangle_normal(b.p(c1), b.p(bj), b.p(bk)).normalized();
    if (n1.dot(centroid - mid) < 0) n1 = -n1;
    if (n2.dot(centroid - mid) < 0) n2 = -n2;
    Vec3 inward = (n1 + n2).normalized();
    if (!finite(inward)) inward = (centroid - mid).normalized();
    const double reach = (centroid - mid).norm();
    // The Steiner point sits close to the fan edge, not at the centroid, so the two pyramids
    // (whose bases share three vertices) keep volume; the candidate giving the best worst
    // element is taken.
    const int sp = b.add_point(mid);  // moved to the best candidate below
    auto pieces = [&](int (&t1)[4], int (&t2)[4], int (&p1)[5], int (&p2)[5]) {
      const int a1[4] = {bb, bj, bk, sp}, a2[4] = {c1, bj, bk, sp};
      const int q1[5] = {c, bb, bj, c1, sp}, q2[5] = {c, bb, bk, c1, sp};
      std::copy(a1, a1 + 4, t1), std::copy(a2, a2 + 4, t2);
      std::copy(q1, q1 + 5, p1), std::copy(q2, q2 + 5, p2);
      return b.orient(CellType::tet, t1) && b.orient(CellType::tet, t2) &&
             b.orient(CellType::pyramid, p1) && b.orient(CellType::pyramid, p2);
    };
    int t1[4], t2[4], p1[5], p2[5];
    double best = -1;
    Vec3 best_pos = mid;
    for (double t : {0.25, 0.4, 0.15, 0.6, 0.08, 0.8}) {
      for (const Vec3& s : {Vec3(mid + t * reach * inward), Vec3(mid + t * (centroid - mid))}) {
        b.ctx.mesh.points[sp] = s;
        if (!pieces(t1, t2, p1, p2)) continue;
        const double q = std::min({b.quality(CellType::tet, t1), b.quality(CellType::tet, t2),
                                   b.quality(CellType::pyramid, p1),
                                   b.quality(CellType::pyramid, p2)});
        if (q > best) best = q, best_pos = s;
      }
    }
    if (best < 0)
      throw GeometryError(w + ": no Steiner point splits the five-vertex wedge into valid cells");
    b.ctx.mesh.points[sp] = best_pos;
    pieces(t1, t2, p1, p2);
    const CellInfo info{1, CellKind::cusp_blend, cls8};
    b.add(CellType::tet, t1, info, w);
    b.add(CellType::tet, t2, info, w);
    b.add(CellType::pyramid, p1, info, w);
    b.add(CellType::pyramid, p2, info, w);
    for (int i = 2; i <= N; ++i) {
      int pri[6] = {b.vertex(C, i - 1), b.vertex(F[j], i - 1), b.vertex(F[j + 1], i - 1),
                    b.vertex(C, i),     b.vertex(F[j], i),     b.vertex(F[j + 1], i)};
      b.add(CellType::prism, pri, {static_cast<std::int16_t>(i), CellKind::cusp_blend, cls8}, w);
    }
  }
}

}  // namespace prismesh
