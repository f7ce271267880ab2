// prismesh tests — polygon faces into triangles: convex ones fanned, concave ones cut into ears
// whatever corner they start at, self-crossing ones refused.
#include "core/geometry/polygon.h"

#include <gtest/gtest.h>

#include <cmath>

namespace prismesh {
namespace {

double signed_area_z(const std::vector<Vec3>& p, const std::array<int, 3>& t) {
  return 0.5 * triangle_normal(p[t[0]], p[t[1]], p[t[2]]).z();
}

}  // namespace

TEST(Polygon, ConvexIsFannedConcaveIsCutIntoEars) {
  // A concave quad, counter-clockwise about +z, its reflex corner second: the fan from the
  // first corner would run along the outer diagonal and fold.
  const std::vector<Vec3> p = {{2, 0, 0}, {1, 0.5, 0}, {1, 2, 0}, {0, 0, 0}};
  std::vector<std::array<int, 3>> tris;
  ASSERT_EQ(triangulate_polygon(p, {0, 1, 2, 3}, tris), PolygonCut::ok);
  ASSERT_EQ(tris.size(), 2u);
  double area = 0;
  for (const auto& t : tris) {
    EXPECT_GT(signed_area_z(p, t), 0) << "a folded triangle";
    area += signed_area_z(p, t);
  }
  EXPECT_NEAR(area, 1.25, 1e-12);  // the quad's own area
  // A square is fanned from its first corner.
  const std::vector<Vec3> sq = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  tris.clear();
  ASSERT_EQ(triangulate_polygon(sq, {0, 1, 2, 3}, tris), PolygonCut::ok);
  EXPECT_EQ(tris, (std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}}));
}

TEST(Polygon, SelfCrossingIsRefused) {
  // A pentagram: every corner turns the same way, twice round.
  std::vector<Vec3> p;
  for (int k = 0; k < 5; ++k)
    p.emplace_back(std::cos(4 * M_PI * k / 5), std::sin(4 * M_PI * k / 5), 0);
  std::vector<std::array<int, 3>> tris;
  EXPECT_EQ(triangulate_polygon(p, {0, 1, 2, 3, 4}, tris), PolygonCut::self_intersecting);
}

}  // namespace prismesh
