// prismesh tests — the isotropy stop (layers.stop: isotropic): N is the first layer count whose
// last layer is as thick as the wall's median edge, and the layers stage builds that law.
#include "plugins/layers/isotropic_stop.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/fixtures/fan_fixture.h"
#include "tests/fixtures/layer_run.h"

namespace prismesh {
namespace {

TEST(IsotropicStop, TheFirstLayerCountReachingTheEdge) {
  for (const double r : {1.1, 1.2, 1.5}) {
    const double h1 = 1e-4, edge = 0.04;
    const int n = isotropic_layers(h1, r, edge);
    EXPECT_GE(h1 * std::pow(r, n - 1), edge) << r;
    EXPECT_LT(h1 * std::pow(r, n - 2), edge) << r;
  }
  EXPECT_EQ(isotropic_layers(1e-4, 1.2, 0.04), 34);  // 1 + ceil(log(400) / log(1.2) = 32.86)
  EXPECT_EQ(isotropic_layers(0.1, 1.2, 0.04), 1);    // the first layer is thick enough already
}

// cube(4): 192 edges a quarter long, 96 diagonals: the median is 0.25.
TEST(IsotropicStop, TheLayersStageStopsThereWithHFollowing) {
  const SurfaceMesh cube = testing::cube(4);
  EXPECT_DOUBLE_EQ(median_edge_length(cube), 0.25);
  Context ctx = testing::run_layers(cube, "iso_cube", "{h1: 0.004, stop: isotropic}");
  ASSERT_EQ(testing::layer_mesh_problem(ctx), "");
  EXPECT_EQ(ctx.law.n, isotropic_layers(0.004, 1.2, 0.25));
  EXPECT_DOUBLE_EQ(ctx.law.r, 1.2);
  EXPECT_NEAR(ctx.law.total(), 0.004 * (std::pow(1.2, ctx.law.n) - 1) / 0.2, 1e-12);
  EXPECT_NE(ctx.report.find("layers")->find("derived")->str().find("isotropic stop"),
            std::string::npos);
}

}  // namespace
}  // namespace prismesh
