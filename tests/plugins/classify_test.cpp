// prismesh tests — edge and node classification on in-code fixtures, one per class of Table 1
// plus the non-Lipschitz saddle.
#include <gtest/gtest.h>

#include "plugins/classify/classify_surface.h"
#include "tests/fixtures/fan_fixture.h"

namespace prismesh {

TEST(Classify, EveryNodeClassFixture) {
  for (const auto& f : testing::class_fixtures()) {
    SurfaceMesh m = testing::fan(f.z);
    classify_surface(m, {});
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    auto kind = OpenMesh::getProperty<OpenMesh::EdgeHandle, EdgeKind>(m, prop::edge_kind);
    auto centre = m.vertex_handle(0);
    int cx = 0, cc = 0;
    for (auto e : m.ve_range(centre)) {
      cx += kind[e] == EdgeKind::convex_ridge;
      cc += kind[e] == EdgeKind::concave_ridge;
    }
    EXPECT_EQ(cx, f.convex) << name(f.cls);
    EXPECT_EQ(cc, f.concave) << name(f.cls);
    EXPECT_EQ(cls[centre], f.cls) << "expected " << name(f.cls) << ", got " << name(cls[centre]);
  }
}

TEST(Classify, CubeRidgesAndCorners) {
  SurfaceMesh m = testing::cube(4);
  ClassifySummary s = classify_surface(m, {});
  EXPECT_EQ(s.convex_ridges, 12 * 4);
  EXPECT_EQ(s.concave_ridges, 0);
  EXPECT_EQ(s.nodes[static_cast<int>(NodeClass::pure_convex_corner)], 8);
  EXPECT_EQ(s.nodes[static_cast<int>(NodeClass::convex_convex_ridge)], 12 * 3);
  EXPECT_EQ(s.nodes[static_cast<int>(NodeClass::normal)], 6 * 9);
  auto turn = OpenMesh::getProperty<OpenMesh::EdgeHandle, double>(m, prop::edge_turn);
  for (auto e : m.edges()) {
    double t = std::abs(turn[e]);
    EXPECT_TRUE(t < 1e-9 || std::abs(t - M_PI / 2) < 1e-9);
  }
}

TEST(Classify, RidgeAngleIsAParameter) {
  // The convex cusp fixture's ridge turns 90 degrees: not a ridge above 100 degrees.
  SurfaceMesh m = testing::fan(testing::class_fixtures()[1].z);
  ClassifyOptions o;
  o.ridge_angle_deg = 100;
  classify_surface(m, o);
  auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
  EXPECT_EQ(cls[m.vertex_handle(0)], NodeClass::normal);
}

}  // namespace prismesh
