// prismesh — distance of a curve's point from the wall's tangent cone at its node.
#include "core/geometry/wall_distance.h"

#include <algorithm>

namespace prismesh {

double wedge_distance(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& n, const Vec3& d) {
  const double h = d.dot(n);
  if (h <= 0) return h;
  const Vec3 e1 = (a - x).normalized(), e2 = (b - x).normalized();
  const Vec3 q = d - h * n;
  if (e1.cross(q).dot(n) >= 0 && q.cross(e2).dot(n) >= 0) return h;
  return 1;
}

double offset_stretch(const Vec3& x, const std::vector<Triangle>& star, const Vec3& d, double cap) {
  double w = 1;
  for (const Triangle& t : star) w = std::min(w, wedge_distance(x, t.a, t.b, t.n, d));
  return w * cap <= 1 ? cap : 1 / w;
}

double star_reach(const Vec3& x, const std::vector<Triangle>& star) {
  double r = 1e308;
  for (const Triangle& t : star) {
    const Vec3 e = t.b - t.a;
    const double u = std::clamp((x - t.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    r = std::min(r, (x - (t.a + u * e)).norm());
  }
  return star.empty() ? 0 : r;
}

}  // namespace prismesh
