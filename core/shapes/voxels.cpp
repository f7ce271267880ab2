// prismesh — bodies of grid boxes.
#include "core/shapes/voxels.h"

#include <cmath>
#include <map>

#include "core/errors.h"

namespace prismesh {

Triangulation voxel_body(const std::vector<GridBox>& boxes, double h, bool half) {
  // The grid's cells, each filled or not, with an empty layer round them all.
  std::array<long, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    lo[a] = 1L << 40, hi[a] = -(1L << 40);
    for (const GridBox& b : boxes) {
      lo[a] = std::min(lo[a], std::lround(b.lo[a] / h));
      hi[a] = std::max(hi[a], std::lround(b.hi[a] / h));
    }
    if (half && a == 1) lo[a] = std::max(lo[a], 0L);
    --lo[a], ++hi[a];
  }
  const long nx = hi[0] - lo[0], ny = hi[1] - lo[1], nz = hi[2] - lo[2];
  if (nx * ny * nz > 2e7) throw InputError("spacing", "too fine for the body's size");
  std::vector<char> full(static_cast<size_t>(nx * ny * nz), 0);
  auto cell = [&](long i, long j, long k) -> char& {
    return full[static_cast<size_t>((k * ny + j) * nx + i)];
  };
  for (const GridBox& b : boxes)
    for (long k = std::lround(b.lo.z() / h); k < std::lround(b.hi.z() / h); ++k)
      for (long j = std::lround(b.lo.y() / h); j < std::lround(b.hi.y() / h); ++j)
        for (long i = std::lround(b.lo.x() / h); i < std::lround(b.hi.x() / h); ++i)
          if (!half || j >= 0) cell(i - lo[0], j - lo[1], k - lo[2]) = 1;
  Triangulation T;
  std::map<std::array<long, 3>, int> ids;
  auto point = [&](long i, long j, long k) {
    const auto [it, fresh] = ids.try_emplace({i, j, k}, static_cast<int>(T.points.size()));
    if (fresh) T.points.emplace_back((i + lo[0]) * h, (j + lo[1]) * h, (k + lo[2]) * h);
    return it->second;
  };
  // Each face between a filled cell and an empty one (not the plane y = 0 of a half body), its
  // corners in the order that points out of the filled cell.
  for (long k = 0; k + 1 < nz; ++k)
    for (long j = 0; j + 1 < ny; ++j)
      for (long i = 0; i + 1 < nx; ++i)
        for (int a = 0; a < 3; ++a) {
          std::array<long, 3> c = {i, j, k}, n = c;
          ++n[a];
          const char here = cell(c[0], c[1], c[2]), next = cell(n[0], n[1], n[2]);
          if (here == next) continue;
          if (half && a == 1 && n[1] + lo[1] == 0) continue;  // the open side
          const int u = (a + 1) % 3, w = (a + 2) % 3;
          std::array<std::array<long, 3>, 4> q;
          for (int m = 0; m < 4; ++m) {
            q[m] = n;
            q[m][u] += m == 1 || m == 2;
            q[m][w] += m >= 2;
          }
          std::array<int, 4> v;
          for (int m = 0; m < 4; ++m) v[m] = point(q[m][0], q[m][1], q[m][2]);
          // (u, w) counter-clockwise faces +a: out of `here` when it is the filled one.
          if (here) {
            T.tris.push_back({v[0], v[1], v[2]});
            T.tris.push_back({v[0], v[2], v[3]});
          } else {
            T.tris.push_back({v[0], v[2], v[1]});
            T.tris.push_back({v[0], v[3], v[2]});
          }
        }
  return T;
}

}  // namespace prismesh
