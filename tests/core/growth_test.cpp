// prismesh tests — growth law and curve ids.
#include "core/growth.h"

#include <gtest/gtest.h>

namespace prismesh {

TEST(GrowthLaw, GeometricHeights) {
  GrowthLaw g{0.01, 1.5, 4};
  EXPECT_DOUBLE_EQ(g.height(0), 0);
  EXPECT_DOUBLE_EQ(g.height(1), 0.01);
  EXPECT_DOUBLE_EQ(g.height(2), 0.01 + 0.015);
  EXPECT_NEAR(g.total(), 0.01 * (1 + 1.5 + 2.25 + 3.375), 1e-15);
  GrowthLaw uniform{0.1, 1.0, 3};
  EXPECT_NEAR(uniform.total(), 0.3, 1e-15);
}

// A reduction reaches scale x the total with N layers; by default the first height stays
// (so y+ does) while the total allows N layers of h1, and every layer shrinks alike below.
TEST(GrowthLaw, ReducedKeepsTheFirstHeightWhileItFits) {
  const GrowthLaw g{1e-4, 1.2, 17};
  for (double s : {1.0, 0.7, 0.3, 17e-4 / g.total() + 1e-3}) {
    const GrowthLaw k = g.reduced(s);
    EXPECT_NEAR(k.total(), s * g.total(), 1e-12 * g.total()) << s;
    EXPECT_DOUBLE_EQ(k.h1, g.h1) << s;
    EXPECT_EQ(k.n, g.n);
    EXPECT_GE(k.r, 1.0);
    EXPECT_LE(k.r, g.r);
  }
  const GrowthLaw low = g.reduced(0.05);  // 0.05 H is less than 17 h1: equal layers
  EXPECT_DOUBLE_EQ(low.r, 1.0);
  EXPECT_NEAR(low.total(), 0.05 * g.total(), 1e-15);
  EXPECT_LT(low.h1, g.h1);
  EXPECT_GT(low.h1, 0.05 * g.h1);  // thicker than the paper's scaled first layer
  // Every point moves down as the scale falls, so a smaller scale never lifts a layer.
  for (int i = 1; i <= g.n; ++i)
    EXPECT_LE(g.reduced(0.2).height(i), g.reduced(0.4).height(i) + 1e-15) << i;
}

TEST(GrowthLaw, ReducedByScaleIsThePapers) {
  GrowthLaw g{1e-4, 1.2, 17};
  g.keep_h1 = false;
  const GrowthLaw k = g.reduced(0.25);
  EXPECT_DOUBLE_EQ(k.r, g.r);
  for (int i = 0; i <= g.n; ++i) EXPECT_NEAR(k.height(i), 0.25 * g.height(i), 1e-15);
}

TEST(GrowthCurves, VertexIdsByPrefixSum) {
  GrowthCurves c;
  c.add(0, Vec3(0, 0, 2), 3);
  c.add(5, Vec3(1, 0, 0), 2);
  c.add(2, Vec3(0, 1, 0), 4);
  EXPECT_EQ(c.assign_vertex_ids(10), 10 + 3 + 2 + 4);
  EXPECT_EQ(c.vertex(0, 0), 0);
  EXPECT_EQ(c.vertex(0, 1), 10);
  EXPECT_EQ(c.vertex(1, 1), 13);
  EXPECT_EQ(c.vertex(1, 0), 5);
  EXPECT_EQ(c.vertex(2, 4), 18);
  EXPECT_NEAR(c.direction[0].norm(), 1.0, 1e-15);
}

}  // namespace prismesh
