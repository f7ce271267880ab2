// prismesh tests — the stretch that keeps a curve's layers at their heights from the wall.
#include "core/geometry/wall_distance.h"

#include <gtest/gtest.h>

#include <cmath>

namespace prismesh {
namespace {

// A node on a crease along the x axis: wall A spans +y in z = 0, wall B leaves the axis at angle
// a from +y. With the fluid inside the opening (concave) the normals point into it; outside
// (convex) the triangles are wound the other way.
std::vector<Triangle> crease(double a, bool concave) {
  const Vec3 x(0, 0, 0), ex(1, 0, 0), ey(0, 1, 0), eb(0, std::cos(a), std::sin(a));
  const Vec3 nA(0, 0, 1), nB(0, std::sin(a), -std::cos(a));
  if (concave) return {{ex, ey, nA}, {ey, -ex, nA}, {eb, ex, nB}, {-ex, eb, nB}};
  return {{ey, ex, -nA}, {-ex, ey, -nA}, {ex, eb, -nB}, {eb, -ex, -nB}};
}

}  // namespace

// At a concave crease the bisector's point at arc length 1 lies sin(a / 2) from both walls.
TEST(WallDistance, ConcaveCreaseStretchesToTheOffset) {
  const Vec3 x(0, 0, 0);
  for (double deg : {150.0, 90.0, 70.0}) {
    const double a = deg * M_PI / 180;
    const Vec3 d(0, std::cos(a / 2), std::sin(a / 2));
    EXPECT_NEAR(offset_stretch(x, crease(a, true), d, 10), 1 / std::sin(a / 2), 1e-12) << deg;
  }
  // Narrower openings stop at the cap.
  const double a = 20 * M_PI / 180;
  EXPECT_EQ(offset_stretch(x, crease(a, true), Vec3(0, std::cos(a / 2), std::sin(a / 2)), 2), 2);
}

// A flat wall and a convex crease fall away from the curve: no stretch.
TEST(WallDistance, FlatAndConvexKeepArcLength) {
  const Vec3 x(0, 0, 0);
  EXPECT_EQ(offset_stretch(x, crease(M_PI, true), Vec3(0, 0, 1), 10), 1);
  for (double deg : {150.0, 90.0, 30.0}) {
    const double a = deg * M_PI / 180;
    const Vec3 d(0, -std::cos(a / 2), -std::sin(a / 2));
    EXPECT_EQ(offset_stretch(x, crease(a, false), d, 10), 1) << deg;
  }
}

// A curve tilted off a flat wall's normal keeps its height (cos of the tilt) by 1 / cos; one
// pointing behind a triangle gets the cap.
TEST(WallDistance, TiltAndInvisibleCurves) {
  const Vec3 x(0, 0, 0);
  const auto flat = crease(M_PI, true);
  const double t = 0.3;
  EXPECT_NEAR(offset_stretch(x, flat, Vec3(0, std::sin(t), std::cos(t)), 10), 1 / std::cos(t),
              1e-12);
  EXPECT_EQ(offset_stretch(x, flat, Vec3(0, 1, -0.1).normalized(), 3), 3);
}

}  // namespace prismesh
