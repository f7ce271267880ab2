// prismesh tests — the fill's two parts: how the whole input is shared between them.
#include "plugins/tetgen_fill/split_fill.h"

#include <gtest/gtest.h>

namespace prismesh {
namespace {

// One envelope triangle, one farfield triangle, a cut of one triangle and a free point beyond it,
// laid out as the fill lays them out.
TetgenInput whole() {
  TetgenInput in;
  for (int k = 0; k < 10; ++k) in.points.push_back(Vec3(k, k * k, 1)), in.target.push_back(k + 1);
  in.triangles = {{0, 1, 2}, {3, 4, 5}};
  in.holes = {Vec3(9, 9, 9)};
  in.switches = "pYq1.3/15m";
  return in;
}

}  // namespace

// Inner: the envelope's points and the cut's, the envelope's and the cut's triangles, the body's
// holes. Outer: every point from the farfield's on, the farfield's and the cut's triangles, a
// hole inside the cut. Each part's points map back to the whole input's.
TEST(SplitFill, EachPartHasItsSideOfTheWholeInput) {
  const TetgenInput in = whole();
  FillLayout L;
  L.envelope_points = 3, L.envelope_triangles = 1, L.cut_first = 6, L.cut_end = 9;
  L.inner_end = 9;
  L.cut = {{6, 7, 8}};
  L.inside = Vec3(0.5, 0.5, 0.5);
  const auto parts = split_fill(in, L);
  const FillPart &I = parts[0], &O = parts[1];
  EXPECT_EQ(I.whole, (std::vector<int>{0, 1, 2, 6, 7, 8}));
  EXPECT_EQ(I.in.triangles, (std::vector<std::array<int, 3>>{{0, 1, 2}, {3, 4, 5}}));
  EXPECT_EQ(I.in.holes, in.holes);
  EXPECT_EQ(O.whole, (std::vector<int>{3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(O.in.triangles, (std::vector<std::array<int, 3>>{{0, 1, 2}, {3, 4, 5}}));
  EXPECT_EQ(O.in.holes, (std::vector<Vec3>{L.inside}));
  for (const FillPart* P : {&I, &O}) {
    EXPECT_EQ(P->in.switches, in.switches);
    for (size_t l = 0; l < P->whole.size(); ++l) {
      EXPECT_EQ(P->in.points[l], in.points[P->whole[l]]);
      EXPECT_EQ(P->in.target[l], in.target[P->whole[l]]);
    }
  }
}

// A sizing region's free point inside the cut (point 9 here) is the inner part's, and only
// its: the outer part's points skip it, its triangles keep their indices.
TEST(SplitFill, RegionPointsInsideTheCutAreTheInnerPartsOnly) {
  TetgenInput in = whole();
  in.points.push_back(Vec3(20, 0, 0)), in.target.push_back(11);
  FillLayout L;
  L.envelope_points = 3, L.envelope_triangles = 1, L.cut_first = 6, L.cut_end = 9;
  L.inner_end = 10;
  L.cut = {{6, 7, 8}};
  const auto parts = split_fill(in, L);
  EXPECT_EQ(parts[0].whole, (std::vector<int>{0, 1, 2, 6, 7, 8, 9}));
  EXPECT_EQ(parts[1].whole, (std::vector<int>{3, 4, 5, 6, 7, 8, 10}));
  EXPECT_EQ(parts[1].in.triangles, (std::vector<std::array<int, 3>>{{0, 1, 2}, {3, 4, 5}}));
}

}  // namespace prismesh
