// prismesh — intersection predicates.
#include "core/geometry/intersect.h"

#include <algorithm>
#include <cmath>

namespace prismesh {
namespace {

int sign(double v, double eps) { return v > eps ? 1 : (v < -eps ? -1 : 0); }

// Signs of the segment against the plane (o) and against the three edges (s), with a relative
// dead band; false if pq does not cross the plane strictly.
bool edge_signs(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c,
                int s[3]) {
  const double L = std::max({(q - p).norm(), (b - a).norm(), (c - a).norm(), (c - b).norm()});
  const double eps = 1e-12 * L * L * L;
  int o1 = sign(orient3d(a, b, c, p), eps), o2 = sign(orient3d(a, b, c, q), eps);
  if (o1 == 0 || o2 == 0 || o1 == o2) return false;
  s[0] = sign(orient3d(p, q, a, b), eps), s[1] = sign(orient3d(p, q, b, c), eps),
  s[2] = sign(orient3d(p, q, c, a), eps);
  return true;
}

}  // namespace

bool segment_crosses_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                              const Vec3& c) {
  int s[3];
  return edge_signs(p, q, a, b, c, s) && s[0] != 0 && s[0] == s[1] && s[1] == s[2];
}

bool segment_meets_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                            const Vec3& c) {
  int s[3];
  if (!edge_signs(p, q, a, b, c, s)) return false;
  const bool none_neg = s[0] >= 0 && s[1] >= 0 && s[2] >= 0;
  const bool none_pos = s[0] <= 0 && s[1] <= 0 && s[2] <= 0;
  return (none_neg || none_pos) && (s[0] || s[1] || s[2]);
}

bool triangles_intersect(const std::array<Vec3, 3>& A, const std::array<Vec3, 3>& B, int sa,
                         int sb) {
  for (int k = 0; k < 3; ++k) {
    if (sa >= 0 && (k == sa || (k + 1) % 3 == sa)) continue;
    if (segment_crosses_triangle(A[k], A[(k + 1) % 3], B[0], B[1], B[2])) return true;
  }
  for (int k = 0; k < 3; ++k) {
    if (sb >= 0 && (k == sb || (k + 1) % 3 == sb)) continue;
    if (segment_crosses_triangle(B[k], B[(k + 1) % 3], A[0], A[1], A[2])) return true;
  }
  return false;
}

bool segment_meets_box(const Vec3& p, const Vec3& q, const Box& b) {
  double t0 = 0, t1 = 1;
  for (int d = 0; d < 3; ++d) {
    const double dir = q[d] - p[d];
    if (dir == 0) {
      if (p[d] < b.lo[d] || p[d] > b.hi[d]) return false;
      continue;
    }
    double a = (b.lo[d] - p[d]) / dir, c = (b.hi[d] - p[d]) / dir;
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a), t1 = std::min(t1, c);
    if (t0 > t1) return false;
  }
  return true;
}

Box Box::of(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
}

}  // namespace prismesh
