// prismesh tests — the cut's plane triangulation: segments kept, the inside by even-odd,
// configurations it cannot make reported.
#include "plugins/tetgen_fill/constrained_delaunay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace prismesh {
namespace {

double area(const std::vector<Vec2>& p, const std::array<int, 3>& t) {
  const Vec2 u = p[t[1]] - p[t[0]], v = p[t[2]] - p[t[0]];
  return 0.5 * (u.x() * v.y() - u.y() * v.x());
}

// A loop of n points on a circle of radius r (counterclockwise), appended.
void circle(std::vector<Vec2>& p, std::vector<std::array<int, 2>>& s, int n, double r) {
  const int first = static_cast<int>(p.size());
  for (int k = 0; k < n; ++k) {
    p.push_back(Vec2(r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n)));
    s.push_back({first + k, first + (k + 1) % n});
  }
}

}  // namespace

// An annulus: every triangle counterclockwise and inside, their area the annulus's polygon
// area, every segment an edge, and the points inserted inside only.
TEST(ConstrainedDelaunay, AnAnnulusWithPointsInsideIt) {
  std::vector<Vec2> p;
  std::vector<std::array<int, 2>> s;
  circle(p, s, 64, 4);
  circle(p, s, 7, 1);  // coarse: its segments cut across the Delaunay triangulation of the rest
  ConstrainedDelaunay cdt(p, s);
  ASSERT_EQ(cdt.failure(), "");
  std::vector<Vec2> all = p;
  int inside = 0, outside = 0;
  for (double x = -4.05; x < 4.1; x += 0.3)
    for (double y = -4.05; y < 4.1; y += 0.3) {
      const double r = std::hypot(x, y);
      const int id = cdt.insert_inside(Vec2(x, y));
      if (r < 3.9 && r > 1.1) {
        EXPECT_GE(id, 0) << x << " " << y;
      }
      if (r > 4.01 || r < 0.85) {
        EXPECT_EQ(id, -1) << x << " " << y;
      }
      if (id >= 0) {
        EXPECT_EQ(id, static_cast<int>(all.size()));
        all.push_back(Vec2(x, y));
        ++inside;
      } else {
        ++outside;
      }
    }
  EXPECT_GT(inside, 100);
  const auto tris = cdt.inside_triangles();
  double sum = 0;
  std::set<std::pair<int, int>> edges;
  for (const auto& t : tris) {
    EXPECT_GT(area(all, t), 0);
    sum += area(all, t);
    for (int k = 0; k < 3; ++k) edges.insert({t[k], t[(k + 1) % 3]});
  }
  const double outer = 0.5 * 64 * 16 * std::sin(2 * M_PI / 64),
               hole = 0.5 * 7 * std::sin(2 * M_PI / 7);
  EXPECT_NEAR(sum, outer - hole, 1e-9);
  for (const auto& e : s) EXPECT_TRUE(edges.count({e[0], e[1]}) || edges.count({e[1], e[0]}));
  // Each segment has a triangle on one side only (the other side is outside).
  for (const auto& e : s) EXPECT_NE(edges.count({e[0], e[1]}), edges.count({e[1], e[0]}));
}

// Segments that cross, a point on a segment, a repeated point: reported.
TEST(ConstrainedDelaunay, ReportsWhatItCannotTriangulate) {
  const std::vector<Vec2> bow = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  EXPECT_NE(ConstrainedDelaunay(bow, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}).failure(), "");
  const std::vector<Vec2> on = {{0, 0}, {2, 0}, {1, 1}, {1, 0}, {1, -1}};
  EXPECT_NE(ConstrainedDelaunay(on, {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 3}}).failure(), "");
  const std::vector<Vec2> twice = {{0, 0}, {1, 0}, {0, 1}, {1, 0}};
  EXPECT_NE(ConstrainedDelaunay(twice, {{0, 1}, {1, 2}, {2, 0}}).failure(), "");
  const std::vector<Vec2> open = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_NE(ConstrainedDelaunay(open, {{0, 1}, {1, 2}}).failure(), "");
}

}  // namespace prismesh
