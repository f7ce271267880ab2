// prismesh tests — envelopes TetGen's bound cannot meet (their share of the area) and the seeds
// of the inner part: graded as the shells, clear of the envelope, inside the cut.
#include "plugins/tetgen_fill/slender_envelope.h"

#include <gtest/gtest.h>

#include <cmath>

namespace prismesh {
namespace {

// The closed surface of box [lo, hi], two triangles a face, wound out.
void box_surface(const Vec3& lo, const Vec3& hi, std::vector<Vec3>& P,
                 std::vector<std::array<int, 3>>& T) {
  const int b = static_cast<int>(P.size());
  for (int i = 0; i < 8; ++i)
    P.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    T.push_back({b + f[0], b + f[1], b + f[2]});
    T.push_back({b + f[0], b + f[2], b + f[3]});
  }
}

double gap(const Vec3& x, const Box& b) { return (b.lo - x).cwiseMax(x - b.hi).maxCoeff(); }

// The seeds round `wall` inside an envelope that is the surface of box `envelope` (targets
// `spacing`), with the distinct distances of their boxes from the wall's box, inner first.
struct Seeds {
  std::vector<Vec3> points;
  std::vector<double> target, distances;
};
Seeds seeds_round(const Box& wall, const Box& envelope, double reach, double spacing,
                  double grading, double L) {
  std::vector<Vec3> P;
  std::vector<std::array<int, 3>> T;
  box_surface(envelope.lo, envelope.hi, P, T);
  const EnvelopeClearance clearance(P, std::vector<double>(P.size(), spacing), T, grading);
  Seeds S;
  inner_seeds(wall, envelope, reach, spacing, grading, L, clearance, S.points, S.target);
  for (const Vec3& x : S.points) {
    const double g = gap(x, wall);
    if (S.distances.empty() || std::abs(g - S.distances.back()) > 1e-9) S.distances.push_back(g);
  }
  return S;
}

}  // namespace

// Right isosceles triangles have a radius-edge ratio of 1/sqrt(2); a strip 1 long and 1e-3 wide
// has one of about 500, past 10 x 1.3. The share is by area.
TEST(SlenderEnvelope, ShareOfAreaPastTheBound) {
  std::vector<Vec3> P;
  std::vector<std::array<int, 3>> T;
  box_surface(Vec3(0, 0, 0), Vec3(1, 1, 1), P, T);
  EXPECT_EQ(unrefinable_share(P, T, T.size(), 1.3), 0);
  const int s = static_cast<int>(P.size());
  P.emplace_back(0, 0, 5), P.emplace_back(6, 0, 5), P.emplace_back(6, 1e-3, 5);
  T.push_back({s, s + 1, s + 2});  // area 3e-3 beside the box's 6
  EXPECT_NEAR(unrefinable_share(P, T, T.size(), 1.3), 3e-3 / 6.003, 1e-12);
  EXPECT_EQ(unrefinable_share(P, T, T.size() - 1, 1.3), 0) << "only the first n triangles count";
  EXPECT_EQ(unrefinable_share(P, T, T.size(), 1000), 0) << "not past 10 x a bound of 1000";
  P.emplace_back(3, 0, 5);
  T.push_back({s, s + 1, s + 3});  // degenerate: past any bound, but of no area
  EXPECT_NEAR(unrefinable_share(P, T, T.size(), 1.3), 3e-3 / 6.003, 1e-12);
}

// A wall box of 1 x 1 x 0.1 in an envelope 0.05 beyond it, the cut 4 out, spacing 0.2, grading
// 0.25: boxes from where the envelope's box is cleared by the size there out, each the size at
// its distance beyond the last, none within a spacing of the cut.
TEST(SlenderEnvelope, SeedsGradedBetweenTheEnvelopeAndTheCut) {
  const Box wall{Vec3(0, 0, 0), Vec3(1, 1, 0.1)};
  const Box envelope{Vec3(-0.05, -0.05, -0.05), Vec3(1.05, 1.05, 0.15)};
  const Seeds S = seeds_round(wall, envelope, 4, 0.2, 0.25, 1e9);
  ASSERT_EQ(S.points.size(), S.target.size());
  ASSERT_GT(S.points.size(), 100u);
  for (size_t i = 0; i < S.points.size(); ++i) {
    const double g = gap(S.points[i], wall);
    EXPECT_NEAR(S.target[i], 0.2 + 0.25 * g, 1e-9) << "the shells' grading at the seed";
    EXPECT_GE(gap(S.points[i], envelope), S.target[i] - 1e-9) << "clear of the envelope's box";
    EXPECT_LE(g + S.target[i], 4 + 1e-9) << "a spacing inside the cut";
  }
  const std::vector<double>& d = S.distances;
  ASSERT_GE(d.size(), 3u);
  EXPECT_NEAR(d[0], (0.05 + 0.2) / (1 - 0.25), 1e-9) << "clear of the envelope by its size";
  for (size_t k = 1; k < d.size(); ++k)
    EXPECT_NEAR(d[k] - d[k - 1], 0.2 + 0.25 * d[k - 1], 1e-9) << "one size out from the last";
}

// Out to the farfield (no shell to stop at), the size stops growing at L: boxes L apart once
// the grading reaches it.
TEST(SlenderEnvelope, SeedsStopGrowingAtL) {
  const Box wall{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  const Seeds S = seeds_round(wall, wall, 12, 0.1, 0.5, 1);
  for (size_t i = 0; i < S.points.size(); ++i) {
    const double g = gap(S.points[i], wall);
    EXPECT_NEAR(S.target[i], std::min(0.1 + 0.5 * g, 1.0), 1e-9);
    EXPECT_LE(g + S.target[i], 12 + 1e-9);
  }
  const std::vector<double>& d = S.distances;
  ASSERT_GE(d.size(), 6u);
  EXPECT_NEAR(d[0], 0.1 / 0.5, 1e-9) << "clear of the envelope by its size";
  EXPECT_NEAR(d.back() - d[d.size() - 2], 1, 1e-9) << "L apart at the end";
  EXPECT_GT(d.back(), 10);
}

// A U-shaped envelope (a box with a slot cut from its top) leaves room in the wall's box: seeds
// go there, each clear of the envelope by its target, none inside the envelope.
TEST(SlenderEnvelope, SeedsInThePocketsTheBodyLeaves) {
  // The U as three boxes' surfaces would not be one closed surface; the clearance test needs
  // only triangles and an inside test, so the slot's walls are two separate closed boxes and
  // the base a third.
  std::vector<Vec3> P;
  std::vector<std::array<int, 3>> T;
  box_surface(Vec3(0, 0, 0), Vec3(4, 4, 1), P, T);
  box_surface(Vec3(0, 0, 1), Vec3(1, 4, 4), P, T);
  box_surface(Vec3(3, 0, 1), Vec3(4, 4, 4), P, T);
  const Box wall{Vec3(0, 0, 0), Vec3(4, 4, 4)};
  const EnvelopeClearance clearance(P, std::vector<double>(P.size(), 0.25), T, 0.2);
  std::vector<Vec3> seeds;
  std::vector<double> target;
  inner_seeds(wall, wall, 2, 0.25, 0.2, 1e9, clearance, seeds, target);
  size_t pocket = 0;
  for (size_t i = 0; i < seeds.size(); ++i) {
    const Vec3& x = seeds[i];
    if (gap(x, wall) > 0) continue;
    ++pocket;
    EXPECT_DOUBLE_EQ(target[i], 0.25);
    EXPECT_GT(x.x(), 1 + 0.25 - 1e-9) << "clear of the slot's walls";
    EXPECT_LT(x.x(), 3 - 0.25 + 1e-9);
    EXPECT_GT(x.z(), 1 + 0.25 - 1e-9) << "clear of the base";
  }
  EXPECT_GT(pocket, 10u);
}

}  // namespace prismesh
