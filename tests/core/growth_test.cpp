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
