// prismesh — slender envelopes and the inner part's seeds (slender_envelope.h).
#include "plugins/tetgen_fill/slender_envelope.h"

#include <algorithm>
#include <cmath>

#include "plugins/tetgen_fill/sizing_shells.h"

namespace prismesh {

double unrefinable_share(const std::vector<Vec3>& points,
                         const std::vector<std::array<int, 3>>& triangles, size_t n, double ratio) {
  double total = 0, beyond = 0;
  for (size_t f = 0; f < n; ++f) {
    const Vec3 &a = points[triangles[f][0]], &b = points[triangles[f][1]],
               &c = points[triangles[f][2]];
    const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
    const double area = 0.5 * (b - a).cross(c - a).norm();
    total += area;
    // R = abc / 4A; a face of no area has an infinite ratio.
    if (la * lb * lc > 4 * area * beyond_repair * ratio * std::min({la, lb, lc})) beyond += area;
  }
  return total > 0 ? beyond / total : 0;
}

void inner_seeds(const Box& wall, const Box& envelope, double reach, double spacing, double grading,
                 double L, const EnvelopeClearance& clearance, std::vector<Vec3>& points,
                 std::vector<double>& target) {
  auto size_at = [&](double d) { return std::min(spacing + grading * d, L); };
  // The envelope's reach beyond the wall's box (the layers' height, about).
  const double layers =
      std::max((wall.lo - envelope.lo).maxCoeff(), (envelope.hi - wall.hi).maxCoeff());
  // The first box clears the envelope's box by its own size: d - layers = size_at(d).
  const double clear = std::max(0.0, layers) + spacing;
  std::vector<ShellBox> boxes;
  for (double d = std::min(clear / (1 - grading), std::max(0.0, layers) + L);
       d + size_at(d) <= reach; d += size_at(d))
    boxes.push_back(shell_box(wall, d, size_at(d)));
  const ShellPoints S = shell_points(boxes);
  points.insert(points.end(), S.points.begin(), S.points.end());
  target.insert(target.end(), S.target.begin(), S.target.end());
  // Room the body leaves in its own box (a concave body's pockets), on a lattice of at most
  // about a million points.
  const Vec3 span = wall.hi - wall.lo;
  const double step = std::max(spacing, std::cbrt(span.prod() / 1e6));
  int n[3];
  for (int k = 0; k < 3; ++k) n[k] = static_cast<int>(std::floor(span[k] / step));
  for (int i = 1; i < n[0]; ++i)
    for (int j = 1; j < n[1]; ++j)
      for (int k = 1; k < n[2]; ++k) {
        const Vec3 x = wall.lo + step * Eigen::Vector3i(i, j, k).cast<double>();
        if (clearance.clear(x, step, lattice_coarser)) points.push_back(x), target.push_back(step);
      }
}

}  // namespace prismesh
