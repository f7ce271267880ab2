// prismesh tests — layers keep their heights from the wall at a concave crease (the offset
// surface), not only along the curve: the crease node's curve is stretched (layers.stretch).
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/fixtures/fan_fixture.h"
#include "tests/fixtures/layer_run.h"

namespace prismesh {
namespace {

// Distance from p to the triangle (a, b, c): to its plane where p projects inside, else to the
// nearest of its sides.
double triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 q = p - (p - a).dot(n) * n;
  const bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                      (a - c).cross(q - c).dot(n) >= 0;
  if (inside) return std::abs((p - a).dot(n));
  auto side = [&](const Vec3& u, const Vec3& w) {
    const double t = std::clamp((p - u).dot(w - u) / (w - u).squaredNorm(), 0.0, 1.0);
    return (p - (u + t * (w - u))).norm();
  };
  return std::min({side(a, b), side(b, c), side(c, a)});
}

// Wall distance of every layer point of the node at the origin (to the nearest wall triangle),
// over the law's height at that layer.
std::vector<double> crease_height_ratios(const std::string& stretch) {
  // A straight valley along x through the node, z = |y| (a 90 degree opening) to r = 1.
  std::vector<double> z(32);
  for (int k = 0; k < 32; ++k) z[k] = std::abs(std::sin(2 * M_PI * k / 32));
  Context ctx = testing::run_layers(testing::plateau(z), "crease_stretch_" + stretch,
                                    "{h1: 0.001, N: 4, H: 0.02, stretch: " + stretch + "}");
  const SurfaceMesh& m = ctx.surface;
  const GrowthCurves& C = ctx.curves;
  std::vector<double> out;
  for (int j = 0; j < C.size(); ++j) {
    const auto v = m.vertex_handle(C.base[j]);
    if (point(m, v).norm() > 1e-12) continue;
    EXPECT_EQ(C.scale[j], 1.0) << "the crease keeps its full height";
    for (int i = 1; i <= C.points[j]; ++i) {
      const Vec3 p = ctx.mesh.points[C.vertex(j, i)];
      double d = 1e300;
      for (const auto& t : face_triangles(m))
        d = std::min(d, triangle_distance(p, t[0], t[1], t[2]));
      out.push_back(d / ctx.law.height(i));
    }
  }
  return out;
}

}  // namespace

// The valley's flanks rise at 45 degrees, so arc length alone leaves the crease's layers at
// cos 45 of their heights; stretched, every layer point is its height from both flanks.
TEST(LayerOffset, ConcaveCreaseKeepsWallHeights) {
  const auto stretched = crease_height_ratios("2");
  ASSERT_EQ(stretched.size(), 4u);
  for (double r : stretched) EXPECT_NEAR(r, 1.0, 1e-6);
  const auto arc = crease_height_ratios("1");
  ASSERT_EQ(arc.size(), 4u);
  for (double r : arc) EXPECT_LT(r, 0.9);
}

}  // namespace prismesh
