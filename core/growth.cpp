// prismesh — growth law and curves.
#include "core/growth.h"

#include <cmath>
#include <limits>

namespace prismesh {

double GrowthLaw::height(int i) const {
  if (i <= 0) return 0;
  if (std::abs(r - 1) < 1e-12) return h1 * i;
  return h1 * (std::pow(r, i) - 1) / (r - 1);
}

int GrowthCurves::add(int base_node, const Vec3& dir, int n_points) {
  base.push_back(base_node);
  direction.push_back(dir.normalized());
  scale.push_back(1.0);
  points.push_back(n_points);
  limit.push_back(std::numeric_limits<int>::max());
  return size() - 1;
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
