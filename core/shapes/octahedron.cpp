// prismesh — the octahedron test body.
#include "core/shapes/octahedron.h"

#include <cmath>
#include <map>

namespace prismesh {

Triangulation octahedron(double size, double spacing, bool half) {
  const int n = std::max(1, static_cast<int>(std::ceil(size * std::sqrt(2.0) / spacing)));
  Triangulation T;
  // A lattice point is size / n times an integer vector, so faces sharing an edge share its
  // points exactly: points are keyed by that vector.
  std::map<std::array<int, 3>, int> id;
  auto point = [&](const std::array<int, 3>& k) {
    auto [it, fresh] = id.emplace(k, static_cast<int>(T.points.size()));
    if (fresh) T.points.emplace_back(size * k[0] / n, size * k[1] / n, size * k[2] / n);
    return it->second;
  };
  for (int sx : {1, -1})
    for (int sy : {1, -1})
      for (int sz : {1, -1}) {
        if (half && sy < 0) continue;
        // Barycentric (i, j, n - i - j) on the corners (sx, 0, 0), (0, sy, 0), (0, 0, sz);
        // the corners in that order wind outward when sx sy sz > 0.
        auto at = [&](int i, int j) { return point({sx * i, sy * j, sz * (n - i - j)}); };
        auto add = [&](int a, int b, int c) {
          if (sx * sy * sz > 0)
            T.tris.push_back({a, b, c});
          else
            T.tris.push_back({a, c, b});
        };
        for (int i = 0; i < n; ++i)
          for (int j = 0; i + j < n; ++j) {
            add(at(i, j), at(i + 1, j), at(i, j + 1));
            if (i + j + 2 <= n) add(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
          }
      }
  return T;
}

}  // namespace prismesh
