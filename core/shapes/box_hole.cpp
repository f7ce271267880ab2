// prismesh — box with a square hole: every face is a rectangle of the grid X x Y x Z, so
// vertices are shared by grid index and the surface is watertight by construction.
#include "core/shapes/box_hole.h"

#include <cmath>
#include <map>

#include "core/errors.h"

namespace prismesh {
namespace {

// Splits [a, b] into max(min_cells, ceil((b - a) / h)) equal cells, appending the points after a.
void subdivide(std::vector<double>& x, double a, double b, double h, int min_cells) {
  const int n = std::max(min_cells, static_cast<int>(std::ceil((b - a) / h - 1e-9)));
  for (int i = 1; i <= n; ++i) x.push_back(a + (b - a) * i / n);
}

struct Grid {
  std::vector<double> xy, z;
  std::map<std::array<int, 3>, int> id;
  Triangulation t;

  int vertex(int i, int j, int k) {
    auto [it, fresh] = id.try_emplace({i, j, k}, static_cast<int>(t.points.size()));
    if (fresh) t.points.emplace_back(xy[i], xy[j], z[k]);
    return it->second;
  }
  // Quad of grid corners a, b, c, d (a cycle), wound so its normal points along `out`.
  void quad(const std::array<std::array<int, 3>, 4>& q, const Vec3& out) {
    int v[4];
    for (int k = 0; k < 4; ++k) v[k] = vertex(q[k][0], q[k][1], q[k][2]);
    const Vec3 n = (t.points[v[1]] - t.points[v[0]]).cross(t.points[v[3]] - t.points[v[0]]);
    if (n.dot(out) < 0) std::swap(v[1], v[3]);
    t.tris.push_back({v[0], v[1], v[2]});
    t.tris.push_back({v[0], v[2], v[3]});
  }
};

}  // namespace

Triangulation box_with_hole(double size, double hole, double spacing) {
  if (!(hole < size)) throw InputError("hole", "must be smaller than size");
  const double a = (size - hole) / 2, b = (size + hole) / 2;
  Grid g;
  g.xy = {0};
  subdivide(g.xy, 0, a, spacing, 1);
  const int ia = static_cast<int>(g.xy.size()) - 1;
  subdivide(g.xy, a, b, spacing, 2);
  const int ib = static_cast<int>(g.xy.size()) - 1;
  subdivide(g.xy, b, size, spacing, 1);
  g.z = {0};
  subdivide(g.z, 0, size, spacing, 1);
  const int n = static_cast<int>(g.xy.size()) - 1, nz = static_cast<int>(g.z.size()) - 1;
  auto in_hole = [&](int i, int j) { return i >= ia && i < ib && j >= ia && j < ib; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (in_hole(i, j)) continue;
      g.quad({{{i, j, 0}, {i + 1, j, 0}, {i + 1, j + 1, 0}, {i, j + 1, 0}}}, -Vec3::UnitZ());
      g.quad({{{i, j, nz}, {i + 1, j, nz}, {i + 1, j + 1, nz}, {i, j + 1, nz}}}, Vec3::UnitZ());
    }
  // A wall x = xy[i] over j in [j0, j1) (and the same with x and y swapped), normal `sign` x.
  auto wall_x = [&](int i, int j0, int j1, double sign) {
    for (int j = j0; j < j1; ++j)
      for (int k = 0; k < nz; ++k)
        g.quad({{{i, j, k}, {i, j + 1, k}, {i, j + 1, k + 1}, {i, j, k + 1}}},
               sign * Vec3::UnitX());
  };
  auto wall_y = [&](int j, int i0, int i1, double sign) {
    for (int i = i0; i < i1; ++i)
      for (int k = 0; k < nz; ++k)
        g.quad({{{i, j, k}, {i + 1, j, k}, {i + 1, j, k + 1}, {i, j, k + 1}}},
               sign * Vec3::UnitY());
  };
  wall_x(0, 0, n, -1), wall_x(n, 0, n, 1), wall_y(0, 0, n, -1), wall_y(n, 0, n, 1);
  // The hole's walls face into the hole.
  wall_x(ia, ia, ib, 1), wall_x(ib, ia, ib, -1), wall_y(ia, ia, ib, 1), wall_y(ib, ia, ib, -1);
  return g.t;
}

}  // namespace prismesh
