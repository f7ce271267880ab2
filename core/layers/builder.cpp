// prismesh — blend builder.
#include "core/layers/builder.h"

#include <algorithm>
#include <vector>

#include "core/errors.h"

namespace prismesh {

BlendBuilder::BlendBuilder(Context& c)
    : ctx(c), m(c.surface), fan_(m, prop::edge_fan), cls_(m, prop::node_class) {}

int BlendBuilder::add_point(const Vec3& x) {
  ctx.mesh.points.push_back(x);
  return static_cast<int>(ctx.mesh.points.size()) - 1;
}

bool BlendBuilder::valid(CellType t, const int* v) const {
  return min_corner_det(ctx.mesh.points, t, v) > 0;
}

std::vector<Piece> pieces_around(CellType t, const int* nodes, int s, const QuadSplit& split) {
  std::vector<Piece> out;
  for (const auto& f : faces(t)) {
    // The face's outward cycle without repeated vertices.
    std::array<int, 4> c{};
    int n = 0;
    for (int k = 0; k < 4 && f[k] >= 0; ++k) {
      const int v = nodes[f[k]];
      if (n == 0 || (c[n - 1] != v && c[0] != v)) c[n++] = v;
    }
    // A piece's base is its parent's outward face reversed, so it faces the Steiner point.
    if (n == 3) {
      out.push_back({CellType::tet, {c[0], c[2], c[1], s, -1}});
    } else if (const int through = n == 4 && split ? split(c) : -1; through >= 0) {
      const int r = (through == c[0] || through == c[2]) ? 0 : 1;
      const int a = c[r], b = c[r + 1], d = c[(r + 2) % 4], e = c[(r + 3) % 4];
      out.push_back({CellType::tet, {a, d, b, s, -1}});
      out.push_back({CellType::tet, {a, e, d, s, -1}});
    } else if (n == 4) {
      out.push_back({CellType::pyramid, {c[0], c[3], c[2], c[1], s}});
    }
  }
  return out;
}

void BlendBuilder::finish() {
  if (wall_splits_.empty()) return;
  VolumeMesh& M = ctx.mesh;
  std::sort(wall_splits_.begin(), wall_splits_.end());
  std::vector<char> drop(M.prisms.size(), 0);
  std::vector<std::pair<Piece, CellInfo>> add_later;
  for (size_t i = 0; i < wall_splits_.size();) {
    const int f = wall_splits_[i].first;
    std::vector<std::array<int, 2>> edges;
    for (; i < wall_splits_.size() && wall_splits_[i].first == f; ++i)
      edges.push_back(wall_splits_[i].second);
    const size_t cell = ctx.face_prisms[f];        // layer 1 of face f (face_prisms)
    if (ctx.face_prisms[f + 1] == cell) continue;  // no layers there: nothing to split
    const auto nodes = M.prisms[cell];
    Vec3 centre = Vec3::Zero();
    for (int v : nodes) centre += M.points[v];
    const int s = add_point(centre / 6);
    // The side quad on a marked wall edge splits through the edge's cusp corner.
    auto split = [&](const std::array<int, 4>& q) {
      for (const auto& e : edges)
        if (std::count(q.begin(), q.end(), e[0]) && std::count(q.begin(), q.end(), e[1]))
          return e[0];
      return -1;
    };
    const CellInfo info{1, CellKind::cusp_blend, M.info[2][cell].node_class};
    for (const Piece& p : pieces_around(CellType::prism, nodes.data(), s, split))
      add_later.push_back({p, info});
    drop[cell] = 1;
  }
  size_t w = 0;
  for (size_t c = 0; c < M.prisms.size(); ++c)
    if (!drop[c]) M.prisms[w] = M.prisms[c], M.info[2][w] = M.info[2][c], ++w;
  M.prisms.resize(w);
  M.info[2].resize(w);
  for (const auto& [p, info] : add_later) add(p.type, p.nodes.data(), info);
  wall_splits_.clear();
}

double BlendBuilder::quality(CellType t, const int* v) const {
  return min_scaled_jacobian(ctx.mesh.points, t, v);
}

}  // namespace prismesh
