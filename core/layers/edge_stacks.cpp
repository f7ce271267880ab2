// prismesh — edge blend stacks.
#include "core/layers/edge_stacks.h"

#include <sstream>

#include "core/errors.h"

namespace prismesh {
namespace {

std::string where(const BlendBuilder& b, EH e, const char* what) {
  std::ostringstream s;
  auto h = b.m.halfedge_handle(e, 0);
  s << what << " of edge " << b.m.from_vertex_handle(h).idx() << "-"
    << b.m.to_vertex_handle(h).idx();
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
                    b.vertex(B[j], i - 1), b.vertex(A[j], i),         b.vertex(A[j + 1], i),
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
    throw GeometryError(where(b, e, "cusp blend") +
                        ": needs one curve at one end and a fan at the other");
  auto h = b.m.halfedge_handle(e, 0);
  VH cnode = single == 0 ? b.m.from_vertex_handle(h) : b.m.to_vertex_handle(h);
  const auto cls8 = static_cast<std::int8_t>(b.node_class(cnode));
  const int C = f.seq[single][0];
  const int N = b.layers();
  b.split_wall_prism(b.m.face_handle(h), b.vertex(C, 0), b.vertex(F[0], 0));
  b.split_wall_prism(b.m.face_handle(b.m.halfedge_handle(e, 1)), b.vertex(C, 0), b.vertex(F[0], 0));
  for (size_t j = 0; j + 1 < F.size(); ++j) {
    // Layer 1 is the ridge stack's prism with one end collapsed to the single curve: the
    // five-vertex wedge (c, c1, b, bj, bk) of Fig. 8. The paper splits it at a Steiner point
    // into 2 tets + 2 pyramids, but its two quads (c, b, bj, c1) and (c, b, bk, c1) meet at c
    // along both edges, so the wedge has no solid angle at c and one of those pyramids is always
    // inverted at c by the corner test. Here the quads are split through c instead, into the
    // tets (c, b, bj, bk) and (c, bj, bk, c1); the wall prisms on either side of the edge then
    // split their side quad the same way (BlendBuilder::finish).
    const int c = b.vertex(C, 0), c1 = b.vertex(C, 1), bb = b.vertex(F[j], 0);
    const int bj = b.vertex(F[j], 1), bk = b.vertex(F[j + 1], 1);
    const std::array<int, 4> t1 =
        single == 0 ? std::array<int, 4>{bb, bk, bj, c} : std::array<int, 4>{bb, bj, bk, c};
    const std::array<int, 4> t2 =
        single == 0 ? std::array<int, 4>{c1, bj, bk, c} : std::array<int, 4>{bj, c1, bk, c};
    b.add(CellType::tet, t1.data(), {1, CellKind::cusp_blend, cls8});
    b.add(CellType::tet, t2.data(), {1, CellKind::cusp_blend, cls8});
    for (int i = 2; i <= N; ++i) {
      // The ridge stack's hex with the single end collapsed: a prism.
      const int u = b.vertex(C, i - 1), w = b.vertex(C, i);
      const int pj = b.vertex(F[j], i - 1), pk = b.vertex(F[j + 1], i - 1);
      const int qj = b.vertex(F[j], i), qk = b.vertex(F[j + 1], i);
      const std::array<int, 6> pri = single == 0 ? std::array<int, 6>{u, pk, pj, w, qk, qj}
                                                 : std::array<int, 6>{pj, pk, u, qj, qk, w};
      b.add(CellType::prism, pri.data(),
            {static_cast<std::int16_t>(i), CellKind::cusp_blend, cls8});
    }
  }
}

void edge_stack(BlendBuilder& b, EH e) {
  const EdgeFan& f = b.fan(e);
  if (f.seq[0].size() == 1 || f.seq[1].size() == 1)
    cusp_stack(b, e);
  else
    ridge_stack(b, e);
}

}  // namespace prismesh
