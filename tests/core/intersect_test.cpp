// prismesh tests — intersection predicates and the broad phase against brute force.
#include "core/geometry/intersect.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry/adt.h"
#include "core/geometry/box_pairs.h"
#include "core/geometry/crossing_triangles.h"

namespace prismesh {

TEST(Intersect, SegmentThroughTriangle) {
  Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(segment_crosses_triangle({0.2, 0.2, -1}, {0.2, 0.2, 1}, a, b, c));
  EXPECT_FALSE(segment_crosses_triangle({0.8, 0.8, -1}, {0.8, 0.8, 1}, a, b, c));
  EXPECT_FALSE(segment_crosses_triangle({0.2, 0.2, 0}, {0.2, 0.2, 1}, a, b, c));  // touches
  EXPECT_FALSE(segment_crosses_triangle({0.2, 0.2, 0.5}, {0.2, 0.2, 1}, a, b, c));
}

TEST(Intersect, SegmentMeetsClosedTriangle) {
  Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(segment_meets_triangle({0.2, 0.2, -1}, {0.2, 0.2, 1}, a, b, c));
  EXPECT_TRUE(segment_meets_triangle({0, 0, -1}, {0, 0, 1}, a, b, c));      // through a corner
  EXPECT_TRUE(segment_meets_triangle({0.5, 0, -1}, {0.5, 0, 1}, a, b, c));  // through an edge
  EXPECT_FALSE(segment_crosses_triangle({0, 0, -1}, {0, 0, 1}, a, b, c));
  EXPECT_FALSE(segment_meets_triangle({0.6, 0.6, -1}, {0.6, 0.6, 1}, a, b, c));
  EXPECT_FALSE(segment_meets_triangle({0, 0, 0}, {0, 0, 1}, a, b, c));  // ends on the plane
}

TEST(Intersect, Triangles) {
  std::array<Vec3, 3> A = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  std::array<Vec3, 3> B = {Vec3(0.2, 0.2, -1), Vec3(0.3, 0.2, 1), Vec3(0.2, 0.3, 1)};
  EXPECT_TRUE(triangles_intersect(A, B));
  std::array<Vec3, 3> C = {Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(0, 1, 1)};
  EXPECT_FALSE(triangles_intersect(A, C));
  // Sharing vertex 0 and folding through the other's interior.
  std::array<Vec3, 3> D = {Vec3(0, 0, 0), Vec3(0.5, 0.3, -1), Vec3(0.3, 0.5, 1)};
  EXPECT_TRUE(triangles_intersect(A, D, 0, 0));
  // In one plane: edges crossing, a corner inside, and apart but for a shared corner.
  std::array<Vec3, 3> E = {Vec3(0.5, -0.2, 0), Vec3(0.6, 0.8, 0), Vec3(1.5, 0.5, 0)};
  EXPECT_TRUE(triangles_intersect(A, E));
  std::array<Vec3, 3> F = {Vec3(0.1, 0.1, 0), Vec3(2, 0.1, 0), Vec3(2, 2, 0)};
  EXPECT_TRUE(triangles_intersect(A, F));
  std::array<Vec3, 3> G = {Vec3(0, 0, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)};
  EXPECT_FALSE(triangles_intersect(A, G, 0, 0));
  // The upper and lower span-long slivers at the trailing edge of OpenFOAM's NACA0012.obj:
  // 1.8e-7 apart, over the same strip, not in one plane (a dead band in orient3d's own units
  // called them coplanar and overlapping).
  std::array<Vec3, 3> upper = {Vec3(0.999999, 0.5, 8.97489e-08), Vec3(0.999999, -0.5, 8.97489e-08),
                               Vec3(1.0, 0.5, -1.66533e-17)};
  std::array<Vec3, 3> lower = {Vec3(1.0, -0.5, -1.66533e-17), Vec3(0.999999, -0.5, -8.97489e-08),
                               Vec3(0.999999, 0.5, -8.97489e-08)};
  EXPECT_FALSE(triangles_intersect(upper, lower));
}

TEST(Intersect, BroadPhaseMatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 10), s(0, 1.5);
  std::vector<Box> boxes;
  for (int i = 0; i < 400; ++i) {
    Vec3 lo(u(rng), u(rng), u(rng));
    boxes.push_back({lo, lo + Vec3(s(rng), s(rng), s(rng))});
  }
  std::vector<std::array<int, 2>> brute;
  for (int i = 0; i < 400; ++i)
    for (int j = i + 1; j < 400; ++j)
      if (boxes[i].overlaps(boxes[j])) brute.push_back({i, j});
  EXPECT_EQ(overlapping_pairs(boxes), brute);
}

std::vector<std::array<int, 2>> brute_pairs(const std::vector<Box>& boxes) {
  std::vector<std::array<int, 2>> out;
  for (size_t i = 0; i < boxes.size(); ++i)
    for (size_t j = i + 1; j < boxes.size(); ++j)
      if (boxes[i].overlaps(boxes[j])) out.push_back({static_cast<int>(i), static_cast<int>(j)});
  return out;
}

// The grid's cases: boxes that only touch on cell boundaries (closed boxes overlap there), a set
// of thin boxes along one axis, one box many cells wide among small ones (the tree instead), and
// boxes of no extent.
TEST(Intersect, BroadPhaseGridCasesMatchBruteForce) {
  std::vector<Box> lattice;
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z) lattice.push_back({Vec3(x, y, z), Vec3(x + 1, y + 1, z + 1)});
  const auto touching = overlapping_pairs(lattice);
  EXPECT_EQ(touching, brute_pairs(lattice));
  EXPECT_EQ(touching.size(),
            7u * 8 * 8 * 3 + 7u * 7 * 8 * 6 + 7u * 7 * 7 * 4);  // faces, edges, corners
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Box> thin;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 lo(50 * u(rng), u(rng), 0.01 * u(rng));
    thin.push_back({lo, lo + Vec3(0.05 * u(rng), 0.05 * u(rng), 0.001 * u(rng))});
  }
  EXPECT_EQ(overlapping_pairs(thin), brute_pairs(thin));
  std::vector<Box> wide = thin;
  wide.push_back({Vec3(10, 0, 0), Vec3(30, 1, 0.01)});
  EXPECT_EQ(overlapping_pairs(wide), brute_pairs(wide));
  std::vector<Box> points;
  for (int i = 0; i < 500; ++i) {
    const Vec3 p(i % 10, (i / 10) % 10, 0);
    points.push_back({p, p});
  }
  EXPECT_EQ(overlapping_pairs(points), brute_pairs(points));
  std::vector<Box> apart = thin;  // a far cluster: too many cells along one axis
  for (int i = 0; i < 300; ++i) {
    const Box& b = thin[static_cast<size_t>(i)];
    apart.push_back({b.lo + Vec3(1e20, 0, 0), b.hi + Vec3(1e20, 0, 0)});
  }
  EXPECT_EQ(overlapping_pairs(apart), brute_pairs(apart));
}

TEST(AlternatingDigitalTree, SameAnswersAsBruteForceOnRandomBoxes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 10), s(0, 0.8);
  std::vector<Box> boxes;
  for (int i = 0; i < 2500; ++i) {
    Vec3 lo(u(rng), u(rng), u(rng));
    boxes.push_back({lo, lo + Vec3(s(rng), s(rng), s(rng))});
  }
  // Graded and repeated boxes too: a cluster a thousandth of the region wide (where bisection
  // goes deep) and one box stored 100 times (every split ties).
  for (int i = 0; i < 400; ++i) {
    Vec3 lo = Vec3(5, 5, 5) + 0.01 * Vec3(u(rng), u(rng), u(rng));
    boxes.push_back({lo, lo + 1e-4 * Vec3(s(rng), s(rng), s(rng))});
  }
  for (int i = 0; i < 100; ++i) boxes.push_back({Vec3(2, 3, 4), Vec3(2.5, 3.5, 4.5)});
  std::vector<int> ids;  // stored under ids of their own, to see they come back
  for (int i = 0; i < 3000; ++i) ids.push_back(7 * i + 3);
  const AlternatingDigitalTree adt(boxes, ids);
  EXPECT_EQ(adt.size(), 3000u);
  for (int k = 0; k < 400; ++k) {
    Vec3 lo(u(rng) - 1, u(rng) - 1, u(rng) - 1);
    if (k % 4 == 0) lo = Vec3(5, 5, 5) + 0.01 * Vec3(u(rng), u(rng), u(rng)) / 10;
    Box q{lo, lo + (k % 4 ? 2.0 : 1e-3) * Vec3(s(rng), s(rng), s(rng))};
    std::vector<int> got, want;
    adt.query(q, got);
    for (int i = 0; i < 3000; ++i)
      if (boxes[i].overlaps(q)) want.push_back(7 * i + 3);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want);
  }
  std::vector<int> none;  // far from every box, and in an empty tree
  adt.query({Vec3(20, 20, 20), Vec3(21, 21, 21)}, none);
  AlternatingDigitalTree({}).query(boxes[0], none);
  EXPECT_TRUE(none.empty());
}

// Triangles sharing an edge never cross; sharing a vertex, they are tested by their other edges;
// apart, in full. Pairs come in order, and first_only keeps the first.
TEST(CrossingTriangles, SharedEdgesVerticesAndApart) {
  const std::vector<Vec3> P = {{0, 0, 0},     {1, 0, 0},       {0, 1, 0}, {1, 1, 0}, {0.2, 0.2, -1},
                               {0.3, 0.3, 1}, {0.9, 0.1, 0.5}, {5, 5, 5}, {6, 5, 5}, {5, 6, 5}};
  const std::vector<std::array<int, 3>> T = {
      {0, 1, 2},   // the base
      {1, 3, 2},   // shares edge 1-2 with it: never crosses
      {0, 4, 5},   // shares vertex 0; its edge 4-5 pierces the base
      {4, 5, 6},   // apart from the base, crosses it
      {7, 8, 9}};  // far away
  const auto all = crossing_triangles(P, T);
  const std::vector<std::array<int, 2>> want = {{0, 2}, {0, 3}};
  EXPECT_EQ(all, want);
  const std::vector<std::array<int, 2>> first = {{0, 2}};
  EXPECT_EQ(crossing_triangles(P, T, true), first);
}

}  // namespace prismesh
