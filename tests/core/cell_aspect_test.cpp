// prismesh tests — OpenFOAM's aspect ratio of first-layer cells, computed as checkMesh does.
#include "core/geometry/cell_aspect.h"

#include <gtest/gtest.h>

#include <cmath>

namespace prismesh {

// A right triangle in the z = 0 plane with legs L along x and y: its top and bottom sum L^2 on
// z, its sides 2 L h on x and y, so the ratio is L / (2 h) once that exceeds 1.
TEST(CellAspect, PrismOnAnAxisAlignedTriangle) {
  const double L = 1, h = 1e-3;
  const Vec3 a(0, 0, 0), b(L, 0, 0), c(0, L, 0);
  EXPECT_NEAR(prism_aspect(a, b, c, h), L / (2 * h), 1e-9);
  // The least height for a bound gives exactly that bound, and any taller prism is within it.
  const double least = prism_least_height(a, b, c, 400);
  EXPECT_NEAR(least, L / 800, 1e-12);
  EXPECT_NEAR(prism_aspect(a, b, c, least), 400, 1e-6);
  EXPECT_LT(prism_aspect(a, b, c, 2 * least), 400);
  EXPECT_GT(prism_aspect(a, b, c, 0.5 * least), 400);
}

// Tilted off the axes the sums mix and the same prism is far less stretched by this measure;
// a sliver's sides alone can exceed the bound, which no height mends (no floor then).
TEST(CellAspect, TiltedTrianglesAndSlivers) {
  const Vec3 a(0, 0, 0), b(1, 1, 0), c(0, 1, 1);
  EXPECT_LT(prism_aspect(a, b, c, 1e-3), 10);
  EXPECT_EQ(prism_least_height(a, b, c, 400), 0);
  const Vec3 s(0, 0, 0), t(1, 0, 0), u(0.5, 1e-4, 0);  // 1e4 long per unit wide
  EXPECT_GT(prism_aspect(s, t, u, 1), 1000);
  EXPECT_EQ(prism_least_height(s, t, u, 400), 0);
}

// A ridge cell's ratio falls as its segment widens up to the best angle: the least angle for a
// bound meets it exactly, and where no angle does the best (or the whole turn) is returned.
TEST(CellAspect, RidgeSegmentAngleForABound) {
  EXPECT_NEAR(ridge_cell_aspect(100, M_PI / 2), 200 * (1 + std::sin(M_PI / 4)), 1e-9);
  EXPECT_LT(ridge_cell_aspect(100, kBestRidgeSegment), ridge_cell_aspect(100, 1.0));
  EXPECT_LT(ridge_cell_aspect(100, kBestRidgeSegment), ridge_cell_aspect(100, 1.7));
  const double phi = least_segment_angle(100, M_PI, 800);
  EXPECT_NEAR(ridge_cell_aspect(100, phi), 800, 1e-6);
  EXPECT_LT(phi, kBestRidgeSegment);
  EXPECT_DOUBLE_EQ(least_segment_angle(1000, M_PI, 800), kBestRidgeSegment);
  EXPECT_DOUBLE_EQ(least_segment_angle(1000, 0.5, 800), 0.5);
}

// The fan count and the least height follow from the segment angle: a count within the bound
// has cells within it, one more does not; at the least height the best angle meets the bound.
TEST(CellAspect, RidgeFanCountAndLeastHeight) {
  const int n = ridge_segments_within(100, M_PI, 800);
  EXPECT_GE(n, 2);
  EXPECT_LE(ridge_cell_aspect(100, M_PI / n), 800 + 1e-6);
  EXPECT_GT(ridge_cell_aspect(100, M_PI / (n + 1)), 800);
  EXPECT_EQ(ridge_segments_within(1000, M_PI, 800), 2);  // none keeps it: nearest 1.35 rad
  EXPECT_EQ(ridge_segments_within(1000, 0.5, 800), 1);
  const double h = ridge_least_height(2.0, M_PI / 2, 800);
  EXPECT_NEAR(ridge_cell_aspect(2.0 / h, kBestRidgeSegment), 800, 1e-6);
}

}  // namespace prismesh
