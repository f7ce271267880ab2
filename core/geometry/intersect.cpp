// prismesh — intersection predicates and a hash-grid broad phase.
#include "core/geometry/intersect.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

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

std::vector<std::array<int, 2>> overlapping_pairs(const std::vector<Box>& boxes, double cell) {
  std::vector<std::array<int, 2>> pairs;
  if (boxes.empty()) return pairs;
  Vec3 origin = boxes[0].lo;
  for (const auto& b : boxes) origin = origin.cwiseMin(b.lo);
  auto idx = [&](double x, double o) { return static_cast<long long>(std::floor((x - o) / cell)); };
  auto key = [](long long i, long long j, long long k) {
    return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
  };
  struct Item {
    long long i, j, k;
    int box;
  };
  std::unordered_map<long long, std::vector<Item>> grid;
  for (int n = 0; n < static_cast<int>(boxes.size()); ++n) {
    const Box& b = boxes[n];
    for (long long i = idx(b.lo.x(), origin.x()); i <= idx(b.hi.x(), origin.x()); ++i)
      for (long long j = idx(b.lo.y(), origin.y()); j <= idx(b.hi.y(), origin.y()); ++j)
        for (long long k = idx(b.lo.z(), origin.z()); k <= idx(b.hi.z(), origin.z()); ++k)
          grid[key(i, j, k)].push_back({i, j, k, n});
  }
  for (const auto& [h, items] : grid) {
    for (size_t a = 0; a < items.size(); ++a)
      for (size_t b = a + 1; b < items.size(); ++b) {
        const Item& x = items[a];
        const Item& y = items[b];
        if (x.i != y.i || x.j != y.j || x.k != y.k) continue;  // hash collision
        const Box& A = boxes[x.box];
        const Box& B = boxes[y.box];
        if (!A.overlaps(B)) continue;
        // Report the pair only in the cell holding the low corner of the overlap box.
        Vec3 lo = A.lo.cwiseMax(B.lo);
        if (idx(lo.x(), origin.x()) != x.i || idx(lo.y(), origin.y()) != x.j ||
            idx(lo.z(), origin.z()) != x.k)
          continue;
        pairs.push_back({std::min(x.box, y.box), std::max(x.box, y.box)});
      }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace prismesh
