// prismesh — polygon faces into triangles: a fan when convex, ear clipping otherwise.
#include "core/geometry/polygon.h"

#include <algorithm>
#include <cmath>

namespace prismesh {
namespace {

using Vec2 = Eigen::Vector2d;

double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// p strictly inside or on the boundary of the counter-clockwise triangle abc.
bool in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

// Two sides that are not neighbours cross or touch (quadratic: faces have at most a thousand
// corners).
bool crosses_itself(const std::vector<Vec2>& p) {
  const size_t n = p.size();
  auto side = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    const double v = cross(a, b, c);
    return v > 0 ? 1 : (v < 0 ? -1 : 0);
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours round the end
      const Vec2 &a = p[i], &b = p[(i + 1) % n], &c = p[j], &d = p[(j + 1) % n];
      const int s1 = side(a, b, c), s2 = side(a, b, d), s3 = side(c, d, a), s4 = side(c, d, b);
      if (s1 == 0 && s2 == 0) {  // on one line: they meet only if their spans overlap
        const Vec2 u = b - a;
        const double t0 = (c - a).dot(u), t1 = (d - a).dot(u), len = u.squaredNorm();
        if (std::max(t0, t1) >= 0 && std::min(t0, t1) <= len) return true;
      } else if (s1 * s2 <= 0 && s3 * s4 <= 0) {
        return true;
      }
    }
  return false;
}

}  // namespace

PolygonCut triangulate_polygon(const std::vector<Vec3>& points, const std::vector<int>& loop,
                               std::vector<std::array<int, 3>>& out) {
  const size_t n = loop.size();
  auto fan = [&] {
    for (size_t k = 1; k + 1 < n; ++k) out.push_back({loop[0], loop[k], loop[k + 1]});
    return PolygonCut::ok;
  };
  if (n == 3) return fan();
  // Newell's normal: the polygon's plane and winding, robust to a few non-planar corners.
  Vec3 normal = Vec3::Zero();
  for (size_t k = 0; k < n; ++k) {
    const Vec3& a = points[loop[k]];
    const Vec3& b = points[loop[(k + 1) % n]];
    normal += Vec3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                   (a.x() - b.x()) * (a.y() + b.y()));
  }
  if (!(normal.norm() > 0) || !finite(normal)) return fan();
  normal.normalize();
  const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u);
  std::vector<Vec2> p(n);
  for (size_t k = 0; k < n; ++k) p[k] = Vec2(points[loop[k]].dot(u), points[loop[k]].dot(v));
  // Convex: every corner turns left, once round in all (a pentagram turns left twice round).
  bool convex = true;
  double turning = 0;
  for (size_t k = 0; k < n && convex; ++k) {
    const Vec2 a = p[(k + 1) % n] - p[k], b = p[(k + 2) % n] - p[(k + 1) % n];
    const double c = a.x() * b.y() - a.y() * b.x();
    convex = c > 0;
    turning += std::atan2(c, a.dot(b));
  }
  if (convex && std::abs(turning - 2 * M_PI) < 1e-6) return fan();
  if (crosses_itself(p)) return PolygonCut::self_intersecting;
  // Ear clipping (the polygon counter-clockwise in (u, v) by the choice of v): an ear is a
  // convex corner whose triangle holds no other remaining corner.
  std::vector<size_t> left(n);
  for (size_t k = 0; k < n; ++k) left[k] = k;
  std::vector<std::array<int, 3>> ears;
  while (left.size() > 3) {
    const size_t m = left.size();
    bool clipped = false;
    for (size_t k = 0; k < m && !clipped; ++k) {
      const size_t a = left[(k + m - 1) % m], b = left[k], c = left[(k + 1) % m];
      if (!(cross(p[a], p[b], p[c]) > 0)) continue;
      bool empty = true;
      for (size_t j = 0; j < m && empty; ++j) {
        const size_t q = left[j];
        if (q == a || q == b || q == c) continue;
        empty = !in_triangle(p[q], p[a], p[b], p[c]);
      }
      if (!empty) continue;
      ears.push_back({loop[a], loop[b], loop[c]});
      left.erase(left.begin() + static_cast<long>(k));
      clipped = true;
    }
    if (!clipped) return PolygonCut::self_intersecting;
  }
  // The last three on one line (a corner on a straight side) stay, as a zero-area triangle
  // that read_surface names.
  if (cross(p[left[0]], p[left[1]], p[left[2]]) < 0) return PolygonCut::self_intersecting;
  ears.push_back({loop[left[0]], loop[left[1]], loop[left[2]]});
  out.insert(out.end(), ears.begin(), ears.end());
  return PolygonCut::ok;
}

}  // namespace prismesh
