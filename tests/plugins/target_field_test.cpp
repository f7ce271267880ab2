// prismesh tests — TetGen's interpolation of the fill's targets, found by a walk over the
// Delaunay tets of the points: exact where the target is linear, on lattices whose cospherical
// points give TetGen's near-flat tets, and the exact orientation it walks by.
#include "plugins/tetgen_fill/target_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "plugins/tetgen_fill/exact_predicates.h"
#include "plugins/tetgen_fill/tetgen_call.h"

namespace prismesh {
namespace {

double linear(const Vec3& x) { return 1 + 0.3 * x.x() - 0.2 * x.y() + 0.1 * x.z(); }

// The points of an n^3 lattice in [-1, 1]^3, each with the linear target.
void lattice(int n, std::vector<Vec3>& p, std::vector<double>& h) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        p.push_back(Vec3(-1 + 2.0 * i / (n - 1), -1 + 2.0 * j / (n - 1), -1 + 2.0 * k / (n - 1)));
        h.push_back(linear(p.back()));
      }
}

// The largest of the smallest barycentric weights over every tet of `out`: the target where x
// lies.
double brute_force(const std::vector<Vec3>& p, const std::vector<double>& h,
                   const TetgenOutput& out, const Vec3& x) {
  double best = -1e300, at = 0;
  for (const auto& T : out.tets) {
    const double vol = orient3d(p[T[0]], p[T[1]], p[T[2]], p[T[3]]);
    std::array<double, 4> w;
    for (int k = 0; k < 4; ++k) {
      std::array<Vec3, 4> q{p[T[0]], p[T[1]], p[T[2]], p[T[3]]};
      q[k] = x;
      w[k] = orient3d(q[0], q[1], q[2], q[3]) / vol;
    }
    const double low = *std::min_element(w.begin(), w.end());
    if (low <= best) continue;
    best = low, at = 0;
    double sum = 0;
    for (int k = 0; k < 4; ++k) sum += std::max(w[k], 0.0), at += std::max(w[k], 0.0) * h[T[k]];
    at /= sum;
  }
  return at;
}

}  // namespace

// Swapping two points flips the sign and a cyclic turn of the last three keeps it, exactly,
// even for points a few units in the last place off a common plane, where the rounded triple
// product breaks both.
TEST(ExactPredicates, OrientationIsConsistentNearAPlane) {
  const Vec3 a(0.1, 0.2, 0.3), b(1.7, -0.4, 2.9), c(-3.1, 5.3, 0.7);
  const Vec3 n = (b - a).cross(c - a).normalized();
  int rounded_breaks = 0;
  for (int i = -40; i <= 40; ++i)
    for (int j = -5; j <= 5; ++j) {
      const Vec3 in_plane = a + 0.37 * (b - a) + 0.21 * (c - a) + j * 1e-3 * (c - b);
      const Vec3 d = in_plane + i * 1e-16 * n;
      const double s = exact_orient3d(a, b, c, d);
      EXPECT_EQ(s > 0, exact_orient3d(b, a, c, d) < 0);
      EXPECT_EQ(s > 0, exact_orient3d(a, c, d, b) > 0);
      EXPECT_EQ(s > 0, exact_orient3d(d, a, b, c) < 0);
      EXPECT_EQ(s == 0, exact_orient3d(b, a, c, d) == 0);
      if (std::abs(i) > 8) EXPECT_EQ(s > 0, i > 0) << i;  // well off the plane: its side
      const double r = orient3d(a, b, c, d);
      if ((r > 0) != (orient3d(b, a, c, d) < 0) || (r > 0) != (orient3d(d, a, b, c) < 0))
        ++rounded_breaks;
    }
  EXPECT_GT(rounded_breaks, 0) << "the test lost the rounding it is about";
  const Vec3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  EXPECT_GT(exact_orient3d(o, x, y, z), 0);  // the sign of prismesh::orient3d
  EXPECT_GT(orient3d(o, x, y, z), 0);
  EXPECT_EQ(exact_orient3d(o, x, y, Vec3(0.3, 0.4, 0)), 0);
}

// A lattice's Delaunay tets are many ways degenerate (eight cospherical points per cube); a
// linear target interpolates exactly in any of them, and every query is found by the walk.
TEST(TargetField, LinearTargetsExactOnALattice) {
  std::vector<Vec3> p;
  std::vector<double> h;
  lattice(9, p, h);
  TargetField field(p, h);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.999, 0.999);
  for (int q = 0; q < 4000; ++q) {
    const Vec3 x(u(rng), u(rng), u(rng));
    ASSERT_NEAR(field.at(x), linear(x), 1e-12) << x.transpose();
  }
  // On the lattice's own planes and points, where every weight test is a tie.
  for (int q = 0; q < 2000; ++q) {
    const Vec3 x(std::round(4 * u(rng)) / 4, std::round(4 * u(rng)) / 4, u(rng));
    ASSERT_NEAR(field.at(x), linear(x), 1e-12) << x.transpose();
  }
  EXPECT_EQ(field.scans(), 0u);
}

// Rings of points a few 1e-18 off one plane in a lattice box, queried on that plane in
// boustrophedon order (a cut face's quadtree): the same targets as trying every tet.
TEST(TargetField, NearlyCoplanarRingsAsTryingEveryTet) {
  std::vector<Vec3> p;
  std::vector<double> h;
  lattice(5, p, h);
  for (int r = 1; r <= 6; ++r)
    for (int j = 0; j < 32; ++j) {
      const double t = 2 * M_PI * j / 32, y = (j % 3 - 1) * 1e-18 * r;
      p.push_back(Vec3(0.1 * r * std::cos(t), y, 0.1 * r * std::sin(t)));
      h.push_back(0.02 * r);
    }
  TargetField field(p, h);
  TetgenInput in;
  in.points = p, in.target = h;
  const TetgenOutput tets = run_tetgen(in);
  for (int i = 0; i <= 24; ++i)
    for (int j = 0; j <= 24; ++j) {
      const Vec3 x(-0.7 + 1.4 * i / 24, 3e-19, -0.7 + 1.4 * (i % 2 ? 24 - j : j) / 24);
      ASSERT_NEAR(field.at(x), brute_force(p, h, tets, x), 1e-12) << x.transpose();
    }
  EXPECT_EQ(field.scans(), 0u);
}

// Outside the points' hull the target is the nearest tet's, within the targets' range.
TEST(TargetField, OutsideTheHullTheNearestTets) {
  std::vector<Vec3> p;
  std::vector<double> h;
  lattice(4, p, h);
  TargetField field(p, h);
  const double lo = *std::min_element(h.begin(), h.end()),
               hi = *std::max_element(h.begin(), h.end());
  for (const Vec3& x : {Vec3(5, 0, 0), Vec3(-3, 2, 7), Vec3(0, -1.5, 0.2)}) {
    const double t = field.at(x);
    EXPECT_GE(t, lo - 1e-12);
    EXPECT_LE(t, hi + 1e-12);
  }
}

}  // namespace prismesh
