// prismesh — node normals.
#include "core/geometry/node_normal.h"

#include <cmath>
#include <limits>

namespace prismesh {

Vec3 unique_average(const std::vector<Vec3>& n, double same_deg) {
  const double c = std::cos(same_deg * M_PI / 180);
  Vec3 sum = Vec3::Zero();
  std::vector<Vec3> kept;
  for (const Vec3& x : n) {
    bool dup = false;
    for (const Vec3& k : kept) dup |= k.dot(x) > c;
    if (dup) continue;
    kept.push_back(x);
    sum += x;
  }
  return sum.norm() > 0 ? Vec3(sum.normalized()) : n.front();
}

double visibility(const Vec3& d, const std::vector<Vec3>& n) {
  double v = std::numeric_limits<double>::infinity();
  for (const Vec3& x : n) v = std::min(v, d.dot(x));
  return v;
}

Vec3 most_visible(const std::vector<Vec3>& n, const Vec3& start, double good) {
  Vec3 d = start.normalized();
  if (visibility(d, n) >= good) return d;
  // Subgradient ascent on min_i d.n_i over the unit sphere, with a shrinking step; keeps the best.
  Vec3 best = d;
  double best_v = visibility(d, n);
  double step = 0.5;
  for (int it = 0; it < 200; ++it) {
    const Vec3* worst = &n.front();
    for (const Vec3& x : n)
      if (d.dot(x) < d.dot(*worst)) worst = &x;
    d = (d + step * *worst).normalized();
    double v = visibility(d, n);
    if (v > best_v) {
      best_v = v;
      best = d;
    } else {
      step *= 0.7;
    }
    if (step < 1e-6) break;
  }
  return best;
}

}  // namespace prismesh
