// prismesh — blend builder.
#include "plugins/blend/builder.h"

#include <algorithm>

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

std::vector<Piece> pieces_around(CellType t, const int* nodes, int s,
                                 const std::function<bool(const std::array<int, 4>&)>& split_quad,
                                 const std::vector<Vec3>& points) {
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
    } else if (n == 4 && split_quad && split_quad(c)) {
      const int r = (points[c[0]] - points[c[2]]).norm() <= (points[c[1]] - points[c[3]]).norm() ? 0 : 1;
      const int a = c[r], b = c[r + 1], d = c[(r + 2) % 4], e = c[(r + 3) % 4];
      out.push_back({CellType::tet, {a, d, b, s, -1}});
      out.push_back({CellType::tet, {a, e, d, s, -1}});
    } else if (n == 4) {
      out.push_back({CellType::pyramid, {c[0], c[3], c[2], c[1], s}});
    }
  }
  return out;
}

double BlendBuilder::quality(CellType t, const int* v) const {
  return min_scaled_jacobian(ctx.mesh.points, t, v);
}

}  // namespace prismesh
