// prismesh tests — node normals: unique averaging, most visible direction, and the stage's
// refusal of sharp convex features.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/node_normal.h"
#include "core/shapes/shapes.h"
#include "core/stage.h"
#include "plugins/blend/groups.h"
#include "plugins/classify/classify_surface.h"
#include "tests/fixtures/fan_fixture.h"
#include "tests/fixtures/layer_run.h"

namespace prismesh {

TEST(NodeNormal, UniqueAverageCountsNearEqualNormalsOnce) {
  // Five faces on the +z side (finely split flat region) and one tilted toward +x.
  std::vector<Vec3> n(5, Vec3(0, 0, 1));
  n.push_back(Vec3(1, 0, 0));
  Vec3 d = unique_average(n);
  EXPECT_NEAR(d.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(d.z(), std::sqrt(0.5), 1e-12);
}

TEST(NodeNormal, MostVisibleImprovesTheWorstFace) {
  std::vector<Vec3> n = {Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(0, 0, 1),
                         Vec3(std::sin(1.2), 0, std::cos(1.2)).normalized()};
  Vec3 start = Vec3(0, 0, 1);
  Vec3 best = most_visible(n, start, 0.99);
  EXPECT_GT(visibility(best, n), visibility(start, n) + 0.1);
  EXPECT_NEAR(visibility(best, n), std::cos(0.6), 1e-3);  // bisects the two extreme normals
  EXPECT_EQ(most_visible(n, start, 0.1), start);          // good enough already
}

namespace {

// A template that never finds a configuration: what the normals stage does then.
class FindsNothing : public BlendTemplate {
 public:
  NodeGroups groups(const SurfaceMesh&, const NodeStar& s, const NormalOptions&) const override {
    throw GeometryError("no configuration found (test) at node " + std::to_string(s.v.idx()));
  }
};
PRISMESH_TEMPLATE(FindsNothing, NodeClass::pure_convex_corner, "finds_nothing",
                  "test only: throws for every node");

std::unique_ptr<Stage> normals_stage() {
  YAML::Node params = YAML::Load("{templates: {complex_corner: refuse}}");
  Params p(params, "normals", "test.yaml");
  return stage_registry().get("normals", "test").make(p);
}
}  // namespace

TEST(NormalsStage, RefusedClassesFailClearly) {
  Context ctx;
  ctx.surface = testing::fan(testing::class_fixtures()[10].z);  // a complex corner
  classify_surface(ctx.surface, {});
  auto stage = normals_stage();
  try {
    stage->run(ctx);
    FAIL() << "complex corner accepted";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "no blend template for complex_corner (5 nodes); first: node 0 at (0, 0, 0)"),
              std::string::npos)
        << e.what();
  }
}

TEST(NormalsStage, OneVisibleNormalPerSmoothNode) {
  Context ctx;
  Triangulation t = make_shape("ellipsoid", {{"spacing", 0.05}});
  ctx.surface = testing::from_triangulation(t.points, t.tris);
  classify_surface(ctx.surface, {});
  auto stage = normals_stage();
  try {
    stage->run(ctx);
  } catch (const Error& e) {
    FAIL() << e.what();
  }
  EXPECT_EQ(ctx.curves.size(), static_cast<int>(ctx.surface.n_vertices()));
  auto set =
      OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(ctx.surface, prop::normal_set);
  for (auto v : ctx.surface.vertices()) {
    ASSERT_EQ(set[v].directions.size(), 1u);
    for (auto f : ctx.surface.vf_range(v))
      EXPECT_GT(set[v].directions[0].dot(face_normal(ctx.surface, f).normalized()), 0.5);
  }
}

// A template that cannot find a configuration never stops the run: the node falls back to one
// normal (the cube's corners then end their ridges as cusps), the layers stay valid, and the
// report counts the fallbacks by class and reason ("normals: no second dividing edge" stopped a
// genus-4 CAD body).
TEST(NormalsStage, ATemplateThatFindsNothingFallsBackToOneNormal) {
  Context ctx;
  try {
    ctx = testing::run_layers(testing::cube(4), "cube_fallback", "{h1: 0.004, N: 3, H: 0.3}",
                              "{pure_convex_corner: finds_nothing}");
  } catch (const Error& e) {
    FAIL() << e.what();
  }
  EXPECT_EQ(testing::layer_mesh_problem(ctx), "");
  const Json* n = ctx.report.find("normals")->find("fallbacks")->find("pure_convex_corner");
  ASSERT_NE(n, nullptr);
  const Json* count = n->find("no configuration found (test)");
  ASSERT_NE(count, nullptr);
  EXPECT_EQ(count->number(), 8);  // the cube's corners
  auto cls =
      OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(ctx.surface, prop::node_class);
  auto set =
      OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(ctx.surface, prop::normal_set);
  for (auto v : ctx.surface.vertices()) {
    if (cls[v] != NodeClass::pure_convex_corner) continue;
    EXPECT_EQ(set[v].curves.size(), 1u);
    for (auto f : ctx.surface.vf_range(v))
      EXPECT_GT(set[v].directions[0].dot(face_normal(ctx.surface, f).normalized()), 0.5);
  }
}

}  // namespace prismesh
