// prismesh tests — sizing shells: where they go, their spacing and targets, and which are left
// out (too near the layers or the farfield box).
#include "plugins/tetgen_fill/sizing_shells.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace prismesh {

namespace {

// The shells' distances from the wall's box, from the points (each on its shell's faces).
std::set<long> distances(const ShellPoints& S, const Box& wall) {
  std::set<long> d;
  for (const Vec3& p : S.points) {
    const Vec3 out = (wall.lo - p).cwiseMax(p - wall.hi);
    d.insert(std::lround(out.maxCoeff() * 1000));
  }
  return d;
}

}  // namespace

// Spacing s = 0.125 (the envelope's largest target) and grading g = 0.25: shells from 4 s / g = 2
// out, four times farther each, spaced s + g d.
TEST(SizingShells, BoxesFromTheEnvelopeSpacingOutSpacedByTheGrading) {
  const Box wall{Vec3(0, 0, 0), Vec3(1, 0.5, 0.5)};
  const Box envelope{Vec3(-0.1, -0.1, -0.1), Vec3(1.1, 0.6, 0.6)};
  const Box far{wall.lo - Vec3::Constant(50), wall.hi + Vec3::Constant(50)};
  const double L = 6.25;
  const ShellPoints S = sizing_shells(wall, 0.125, envelope, far, L, 0.25);
  ASSERT_EQ(S.points.size(), S.target.size());
  // 2, 8 and 32 chords out; 128 would leave the farfield box.
  EXPECT_EQ(distances(S, wall), (std::set<long>{2000, 8000, 32000}));
  for (size_t i = 0; i < S.points.size(); ++i) {
    const Vec3 out = (wall.lo - S.points[i]).cwiseMax(S.points[i] - wall.hi);
    const double d = out.maxCoeff();
    EXPECT_DOUBLE_EQ(S.target[i], std::min(0.125 + 0.25 * d, L));  // 0.625, 2.125, then L
    EXPECT_TRUE(((S.points[i] - far.lo).array() >= 2 * L).all());
    EXPECT_TRUE(((far.hi - S.points[i]).array() >= 2 * L).all());
  }
  // Neighbours on a shell face are about one spacing apart: the first shell, x from -2 to 3, in
  // round(5 / 0.625) = 8 steps.
  std::set<double> xs;
  for (size_t i = 0; i < S.points.size(); ++i)
    if (S.target[i] == 0.625 && S.points[i].z() == -2) xs.insert(S.points[i].x());
  EXPECT_EQ(xs.size(), 9u);
  EXPECT_NEAR(*std::next(xs.begin()) - *xs.begin(), 0.625, 1e-12);
  // Deterministic: the same points in the same order.
  EXPECT_EQ(sizing_shells(wall, 0.125, envelope, far, L, 0.25).points, S.points);
}

TEST(SizingShells, NoneInTheLayersOrNearTheFarfield) {
  const Box wall{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  const Box far{wall.lo - Vec3::Constant(20), wall.hi + Vec3::Constant(20)};
  // Layers 3 tall: the shell 2 out would lie in them, the one 8 out is kept.
  const Box tall{wall.lo - Vec3::Constant(3), wall.hi + Vec3::Constant(3)};
  const ShellPoints S = sizing_shells(wall, 0.125, tall, far, 2.5, 0.25);
  EXPECT_EQ(distances(S, wall), (std::set<long>{8000}));
  // A farfield 3 out with L = 0.6 leaves no room: the first shell would be 1 < 2 L from
  // it.
  const Box near{wall.lo - Vec3::Constant(3), wall.hi + Vec3::Constant(3)};
  EXPECT_TRUE(sizing_shells(wall, 0.125, wall, near, 0.6, 0.25).points.empty());
  EXPECT_EQ(distances(sizing_shells(wall, 0.125, wall, near, 0.375, 0.25), wall),
            (std::set<long>{2000}));  // 1 >= 2 L: kept
}

// The first shell's faces close its box: every lattice edge in two faces, once each way (one
// winding), wound out (their signed volume is the box's), on the first shell's points alone.
TEST(SizingShells, TheFirstShellsFacesCloseItsBox) {
  const Box wall{Vec3(0, 0, 0), Vec3(1, 0.5, 0.5)};
  const Box far{wall.lo - Vec3::Constant(50), wall.hi + Vec3::Constant(50)};
  const ShellPoints S = sizing_shells(wall, 0.125, wall, far, 6.25, 0.25);
  ASSERT_GT(S.first, 0u);
  ASSERT_LT(S.first, S.points.size());  // more shells after it
  std::map<std::pair<int, int>, int> directed;
  double volume = 0;
  std::set<int> used;
  for (const auto& f : S.first_faces) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_LT(static_cast<size_t>(f[k]), S.first);
      used.insert(f[k]);
      ++directed[{f[k], f[(k + 1) % 3]}];
    }
    volume += S.points[f[0]].dot(S.points[f[1]].cross(S.points[f[2]])) / 6;
  }
  EXPECT_EQ(used.size(), S.first);
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(directed.count({e.second, e.first}), 1u);
  }
  // The first shell is 2 out: the box [-2, 3] x [-2, 2.5]^2.
  EXPECT_NEAR(volume, 5 * 4.5 * 4.5, 1e-9);
}

}  // namespace prismesh
