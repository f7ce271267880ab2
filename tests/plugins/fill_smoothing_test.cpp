// prismesh tests — the fill's worst tets mended by moving free corners (toward their neighbours
// or off a sliver's plane), never the fixed ones, never inverting a tet.
#include "plugins/tetgen_fill/fill_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>

namespace prismesh {
namespace {

// An octahedron's eight tets round its centre (point 6), wound positive.
std::vector<std::array<int, 4>> star(const std::vector<Vec3>& P) {
  std::vector<std::array<int, 4>> T;
  const int ring[4] = {0, 2, 1, 3};  // +x, +y, -x, -y
  for (int cap : {4, 5})
    for (int k = 0; k < 4; ++k) {
      std::array<int, 4> t{ring[k], ring[(k + 1) % 4], cap, 6};
      if (orient3d(P[t[0]], P[t[1]], P[t[2]], P[t[3]]) < 0) std::swap(t[0], t[1]);
      T.push_back(t);
    }
  return T;
}

double worst(const std::vector<Vec3>& P, const std::vector<std::array<int, 4>>& T) {
  double w = -1;
  for (const auto& t : T)
    w = std::max(w, smallest_dihedral_cos(P[t[0]], P[t[1]], P[t[2]], P[t[3]]));
  return w;
}

}  // namespace

// The centre pushed near a face: its tets are slivers; smoothing moves it back toward the middle,
// the octahedron's corners stay, and every tet stays positive.
TEST(FillSmoothing, MovesAFreeCornerOfBadTetsAndOnlyIt) {
  std::vector<Vec3> P = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},       {0, -1, 0},
                         {0, 0, 1}, {0, 0, -1}, {0.3, 0.3, 0.35}};
  const auto T = star(P);
  const std::vector<Vec3> corners(P.begin(), P.begin() + 6);
  const double before = worst(P, T), bound = std::cos(15 * M_PI / 180);
  ASSERT_GT(before, bound);
  EXPECT_EQ(smooth_fill(P, T.data(), T.size(), 6, bound), 1u);
  EXPECT_LT(worst(P, T), before);
  EXPECT_LT(P[6].norm(), Vec3(0.3, 0.3, 0.35).norm());
  for (int k = 0; k < 6; ++k) EXPECT_EQ(P[k], corners[k]);
  for (const auto& t : T) EXPECT_GT(orient3d(P[t[0]], P[t[1]], P[t[2]], P[t[3]]), 0);
}

// A sliver whose free corner stands just above the middle of its opposite face: the mean of
// its neighbours lies in that face, so only a move off the face's plane mends it.
TEST(FillSmoothing, LiftsASliversCornerOffItsPlane) {
  std::vector<Vec3> P = {{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(0.75), 0}, {0.5, 0.29, 0.02}};
  std::vector<std::array<int, 4>> T = {{0, 1, 2, 3}};
  if (orient3d(P[0], P[1], P[2], P[3]) < 0) std::swap(T[0][0], T[0][1]);
  const double before = worst(P, T), bound = std::cos(15 * M_PI / 180);
  ASSERT_GT(before, std::cos(5 * M_PI / 180));
  EXPECT_EQ(smooth_fill(P, T.data(), T.size(), 3, bound), 1u);
  EXPECT_LT(worst(P, T), bound);
  EXPECT_GT(P[3].z(), 0.02);
  EXPECT_GT(orient3d(P[T[0][0]], P[T[0][1]], P[T[0][2]], P[T[0][3]]), 0);
}

// No free corner (all fixed), or no tet below the bound: nothing moves.
TEST(FillSmoothing, LeavesFixedPointsAndGoodTets) {
  std::vector<Vec3> P = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},       {0, -1, 0},
                         {0, 0, 1}, {0, 0, -1}, {0.3, 0.3, 0.35}};
  const auto T = star(P);
  const std::vector<Vec3> before = P;
  EXPECT_EQ(smooth_fill(P, T.data(), T.size(), 7, std::cos(15 * M_PI / 180)), 0u);
  EXPECT_EQ(P, before);
  P[6] = Vec3::Zero();
  EXPECT_EQ(smooth_fill(P, T.data(), T.size(), 6, std::cos(15 * M_PI / 180)), 0u);
  EXPECT_EQ(P[6], Vec3::Zero());
}

}  // namespace prismesh
