// prismesh — OpenFOAM's aspect ratio of the first-layer cells.
#include "core/geometry/cell_aspect.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace prismesh {
namespace {

// The prism's component sums are a + h b: a from its two triangles, b from its three sides.
struct PrismSums {
  Vec3 a, b;
};

PrismSums prism_sums(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n2 = (b - a).cross(c - a);  // twice the area, along the normal
  const double twice_area = n2.norm();
  PrismSums s{Vec3::Zero(), Vec3::Zero()};
  if (twice_area <= 0) return s;
  const Vec3 n = n2 / twice_area;
  s.a = n2.cwiseAbs();  // top and bottom: 2 A |n_k|
  const std::array<Vec3, 3> p{a, b, c};
  for (int e = 0; e < 3; ++e) s.b += (p[(e + 1) % 3] - p[e]).cross(n).cwiseAbs();
  return s;
}

}  // namespace

double prism_aspect(const Vec3& a, const Vec3& b, const Vec3& c, double h) {
  const PrismSums s = prism_sums(a, b, c);
  const Vec3 sum = s.a + h * s.b;
  return sum.maxCoeff() / std::max(sum.minCoeff(), 1e-300);
}

double prism_least_height(const Vec3& a, const Vec3& b, const Vec3& c, double bound) {
  const PrismSums s = prism_sums(a, b, c);
  double least = 0;
  // a_k + h b_k <= bound (a_l + h b_l) for every pair: h (b_k - bound b_l) <= bound a_l - a_k.
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      if (k == l) continue;
      const double D = s.b[k] - bound * s.b[l], R = bound * s.a[l] - s.a[k];
      if (D < 0) {
        if (R < 0) least = std::max(least, R / D);
      } else if (R < 0 || (D > 0 && R <= 0)) {
        return 0;  // side faces alone exceed the bound: no height helps
      }
    }
  return least;
}

double ridge_cell_aspect(double length_over_h, double phi) {
  return 2 * length_over_h * (1 + std::sin(phi / 2)) / std::sin(phi);
}

double least_segment_angle(double length_over_h, double turn, double bound) {
  const double best = std::min(turn, kBestRidgeSegment);
  if (ridge_cell_aspect(length_over_h, best) >= bound) return best;
  // The ratio falls as phi grows up to kBestRidgeSegment: bisection.
  double lo = 0, hi = best;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (ridge_cell_aspect(length_over_h, mid) > bound ? lo : hi) = mid;
  }
  return hi;
}

int ridge_segments_within(double length_over_h, double turn, double bound) {
  const double phi = least_segment_angle(length_over_h, turn, bound);
  return static_cast<int>(
      std::max({std::floor(turn / phi + 1e-9), std::round(turn / kBestRidgeSegment), 1.0}));
}

double ridge_least_height(double length, double turn, double bound) {
  return length * ridge_cell_aspect(1, std::min(turn, kBestRidgeSegment)) / bound;
}

}  // namespace prismesh
