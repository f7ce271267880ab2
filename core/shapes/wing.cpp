// prismesh — a NACA wing.
#include "core/shapes/wing.h"

#include <algorithm>
#include <cmath>

namespace prismesh {
namespace {

// NACA 00xx half thickness at x/c, with the closed-trailing-edge last coefficient.
double half_thickness(double x, double t) {
  return 5 * t *
         (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
          0.1036 * x * x * x * x);
}

}  // namespace

Triangulation naca_wing(double chord, double span, double thickness, int n, double spacing,
                        bool half) {
  n = std::max(n, 4);
  // The section loop: leading edge, upper side, trailing edge, lower side back.
  std::vector<Eigen::Vector2d> loop;  // (x, z)
  for (int i = 0; i <= n; ++i) {
    const double x = 0.5 * (1 - std::cos(M_PI * i / n));
    loop.emplace_back(chord * x, i == n ? 0.0 : chord * half_thickness(x, thickness));
  }
  for (int i = n - 1; i >= 1; --i) loop.emplace_back(loop[i].x(), -loop[i].y());
  const int m = static_cast<int>(loop.size());  // 2n
  const int stations = std::max(1, static_cast<int>(std::ceil(span / spacing - 1e-9)));
  Triangulation T;
  for (int j = 0; j <= stations; ++j)
    for (const auto& p : loop) T.points.emplace_back(p.x(), span * j / stations, p.y());
  auto id = [&](int j, int k) { return j * m + (k % m); };
  for (int j = 0; j < stations; ++j)
    for (int k = 0; k < m; ++k) {
      T.tris.push_back({id(j, k), id(j, k + 1), id(j + 1, k + 1)});
      T.tris.push_back({id(j, k), id(j + 1, k + 1), id(j + 1, k)});
    }
  // A cap: the strip between the upper and lower sides, chord station by station.
  auto cap = [&](int j, bool flip) {
    auto up = [&](int i) { return id(j, i); };
    auto low = [&](int i) { return i == 0 ? id(j, 0) : i == n ? id(j, n) : id(j, m - i); };
    auto add = [&](int a, int b, int c) {
      T.tris.push_back(flip ? std::array<int, 3>{a, c, b} : std::array<int, 3>{a, b, c});
    };
    for (int i = 0; i < n; ++i) {
      if (i > 0) add(up(i), up(i + 1), low(i));
      if (i + 1 < n) add(low(i), up(i + 1), low(i + 1));
    }
  };
  cap(stations, false);
  if (!half) cap(0, true);
  // Wound outward: the volume about a point on the root plane is positive.
  const Vec3 ref(0.5 * chord, 0, 0);
  double vol = 0;
  for (const auto& t : T.tris)
    vol += (T.points[t[0]] - ref).dot((T.points[t[1]] - ref).cross(T.points[t[2]] - ref));
  if (vol < 0)
    for (auto& t : T.tris) std::swap(t[1], t[2]);
  return T;
}

}  // namespace prismesh
