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

double orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Triangles in one plane overlap: an edge crosses an edge strictly, or a corner lies strictly
// inside the other triangle (edges and corners at the shared vertex left out, as in 3D).
bool coplanar_overlap(const std::array<Vec3, 3>& A, const std::array<Vec3, 3>& B, int sa, int sb,
                      double eps2) {
  const Vec3 n = triangle_normal(A[0], A[1], A[2]).cwiseAbs();
  const int drop = n.x() >= n.y() && n.x() >= n.z() ? 0 : (n.y() >= n.z() ? 1 : 2);
  auto flat = [&](const Vec3& p) { return Eigen::Vector2d(p[(drop + 1) % 3], p[(drop + 2) % 3]); };
  Eigen::Vector2d a[3], b[3];
  for (int k = 0; k < 3; ++k) a[k] = flat(A[k]), b[k] = flat(B[k]);
  auto at_shared = [](int k, int s) { return s >= 0 && (k == s || (k + 1) % 3 == s); };
  for (int i = 0; i < 3; ++i) {
    if (at_shared(i, sa)) continue;
    for (int j = 0; j < 3; ++j) {
      if (at_shared(j, sb)) continue;
      const auto &p = a[i], &q = a[(i + 1) % 3], &r = b[j], &t = b[(j + 1) % 3];
      const int s1 = sign(orient2d(p, q, r), eps2), s2 = sign(orient2d(p, q, t), eps2);
      const int s3 = sign(orient2d(r, t, p), eps2), s4 = sign(orient2d(r, t, q), eps2);
      if (s1 * s2 < 0 && s3 * s4 < 0) return true;
    }
  }
  auto inside = [&](const Eigen::Vector2d& p, const Eigen::Vector2d* T) {
    const int s0 = sign(orient2d(T[0], T[1], p), eps2), s1 = sign(orient2d(T[1], T[2], p), eps2),
              s2 = sign(orient2d(T[2], T[0], p), eps2);
    return s0 != 0 && s0 == s1 && s1 == s2;
  };
  for (int k = 0; k < 3; ++k) {
    if (k != sa && inside(a[k], b)) return true;
    if (k != sb && inside(b[k], a)) return true;
  }
  return false;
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
  // In one plane no edge crosses the other's plane strictly: compared in that plane instead.
  const double L = std::max({(A[1] - A[0]).norm(), (A[2] - A[0]).norm(), (A[2] - A[1]).norm(),
                             (B[1] - B[0]).norm(), (B[2] - B[0]).norm(), (B[2] - B[1]).norm()});
  // One plane: every corner of each within 1e-12 L of the other's plane (orient3d is the
  // distance times the other's doubled area). A dead band in orient3d's own units would call the
  // upper and lower span-long slivers at an aerofoil's trailing edge, 1e-7 apart, coplanar.
  const double area_eps = 1e-9 * L * L;  // a sliver has no plane to compare in
  const double nA = triangle_normal(A[0], A[1], A[2]).norm();
  const double nB = triangle_normal(B[0], B[1], B[2]).norm();
  bool coplanar = nA > area_eps && nB > area_eps;
  for (int k = 0; k < 3 && coplanar; ++k)
    coplanar = std::abs(orient3d(A[0], A[1], A[2], B[k])) <= 1e-12 * L * nA &&
               std::abs(orient3d(B[0], B[1], B[2], A[k])) <= 1e-12 * L * nB;
  if (coplanar) return coplanar_overlap(A, B, sa, sb, 1e-12 * L * L);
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

Vec3 closest_on_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ax = x - a;
  const double d1 = ab.dot(ax), d2 = ac.dot(ax);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bx = x - b;
  const double d3 = ab.dot(bx), d4 = ac.dot(bx);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cx = x - c;
  const double d5 = ab.dot(cx), d6 = ac.dot(cx);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double den = 1 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

}  // namespace prismesh
