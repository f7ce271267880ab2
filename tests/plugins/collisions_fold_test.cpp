// prismesh tests — the collisions stage on a front folding on itself (contiguous, paper Sec.
// II-E): one growth direction of a sphere tilted far over its neighbours. Smoothing of the
// directions must unfold it with no height lost; with smoothing off the same fold costs height,
// as it does with the heights stage, which only reduces.
#include <gtest/gtest.h>

#include "core/layers/rebuild.h"
#include "core/pipeline.h"
#include "core/shapes/shapes.h"
#include "tests/fixtures/fan_fixture.h"
#include "tests/fixtures/layer_run.h"

namespace prismesh {
namespace {

// Layers of H = 0.2 on a sphere of radius 0.5 (spacing 0.05), then node `v`'s direction tilted
// by 60 degrees: its curve runs through the columns three rings away and the prisms around it
// invert.
Context folded(const std::string& name, int* v_out) {
  const Triangulation t = make_shape("sphere", {{"radius", 0.5}, {"spacing", 0.05}});
  Context ctx =
      testing::run_layers(testing::from_triangulation(t.points, t.tris), name, "{N: 8, H: 0.2}");
  EXPECT_EQ(testing::layer_mesh_problem(ctx), "");
  const int v = static_cast<int>(t.points.size() / 2);
  auto set =
      OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(ctx.surface, prop::normal_set);
  const VH h = ctx.surface.vertex_handle(v);
  EXPECT_EQ(set[h].curves.size(), 1u);
  const int c = set[h].curves[0];
  const Vec3 n = ctx.curves.direction[c];
  const Vec3 side = n.cross(std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).normalized();
  const double a = 60 * M_PI / 180;
  ctx.curves.direction[c] = set[h].directions[0] = std::cos(a) * n + std::sin(a) * side;
  rebuild_layers(ctx);
  EXPECT_NE(testing::layer_mesh_problem(ctx), "") << "the tilt must break the layer mesh";
  *v_out = v;
  return ctx;
}

void run_stage(Context& ctx, const std::string& name, const std::string& params) {
  const auto& entry = stage_registry().get(name, "test");
  Params p(YAML::Load(params), name, "test.yaml");
  auto stage = entry.make(p);
  p.done();
  stage->run(ctx);
}

TEST(CollisionsFold, SmoothingUnfoldsAFrontWithFullHeight) {
  int v = 0;
  Context ctx = folded("fold_smooth", &v);
  run_stage(ctx, "collisions", "{}");
  const Json& r = *ctx.report.find("collisions");
  EXPECT_GT(r.find("invalid_cells_first_round")->number(), 0);
  EXPECT_GT(r.find("crossing_curves_first_round")->number(), 0);
  EXPECT_GT(r.find("nodes_smoothed")->number(), 0);
  EXPECT_EQ(r.find("nodes_reduced")->number(), 0);
  EXPECT_EQ(r.find("min_height_ratio")->number(), 1.0);
  EXPECT_EQ(testing::layer_mesh_problem(ctx), "");
  // The tilted direction came back toward the wall normal.
  auto set =
      OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(ctx.surface, prop::normal_set);
  const VH h = ctx.surface.vertex_handle(v);
  const Vec3 wall = point(ctx.surface, h).normalized();  // the sphere is centred at 0
  EXPECT_GT(ctx.curves.direction[set[h].curves[0]].dot(wall), std::cos(20 * M_PI / 180));
}

TEST(CollisionsFold, WithoutSmoothingTheFoldCostsHeight) {
  int v = 0;
  Context ctx = folded("fold_reduce", &v);
  run_stage(ctx, "collisions", "{smooth_tries: 0}");
  const Json& r = *ctx.report.find("collisions");
  EXPECT_EQ(r.find("nodes_smoothed")->number(), 0);
  EXPECT_GT(r.find("nodes_reduced")->number(), 0);
  EXPECT_LT(r.find("min_height_ratio")->number(), 1.0);
  EXPECT_EQ(testing::layer_mesh_problem(ctx), "");
}

// The heights stage (outside the default pipeline) mends the same fold by reduction alone.
TEST(CollisionsFold, HeightsStageReducesWhereCellsAreInvalid) {
  int v = 0;
  Context ctx = folded("fold_heights", &v);
  run_stage(ctx, "heights", "{}");
  const Json& r = *ctx.report.find("heights");
  EXPECT_GT(r.find("rounds")->number(), 0);
  EXPECT_GT(r.find("nodes_scaled")->number(), 0);
  EXPECT_LT(r.find("min_scale")->number(), 1.0);
  EXPECT_EQ(testing::layer_mesh_problem(ctx), "");
}

}  // namespace
}  // namespace prismesh
