// prismesh — growth law and curves.
#include "core/growth.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace prismesh {

double GrowthLaw::height(int i) const {
  if (i <= 0) return 0;
  if (std::abs(r - 1) < 1e-12) return h1 * i;
  return h1 * (std::pow(r, i) - 1) / (r - 1);
}

GrowthLaw GrowthLaw::reduced(double scale) const {
  if (scale >= 1 || n == 0) return *this;
  GrowthLaw g = *this;
  if (!keep_h1) {  // the paper's reduction: every layer scaled alike
    g.h1 = h1 * scale;
    return g;
  }
  const double T = scale * total();
  g.r = std::min(1.0, r);
  if (g.total() >= T) {  // h1 no longer fits: every layer of the lowest ratio scaled alike
    g.h1 = T / GrowthLaw{1, g.r, n}.total();
    return g;
  }
  // total() is increasing in r: bisection between min(1, r) and r.
  double lo = g.r, hi = r;
  for (int k = 0; k < 60; ++k) {
    g.r = 0.5 * (lo + hi);
    (g.total() < T ? lo : hi) = g.r;
  }
  g.r = 0.5 * (lo + hi);
  return g;
}

int GrowthCurves::add(int base_node, const Vec3& dir, int n_points) {
  base.push_back(base_node);
  direction.push_back(dir.normalized());
  scale.push_back(1.0);
  points.push_back(n_points);
  limit.push_back(std::numeric_limits<int>::max());
  unstretched.push_back(0);
  return size() - 1;
}

double GrowthCurves::turn(int a, int b) const {
  return std::acos(std::clamp(direction[a].dot(direction[b]), -1.0, 1.0));
}

long GrowthCurves::assign_vertex_ids(long n_surface) {
  first_vertex.resize(base.size());
  long next = n_surface;
  for (size_t j = 0; j < base.size(); ++j) {
    first_vertex[j] = next;
    next += points[j];
  }
  return next;
}

}  // namespace prismesh
