// prismesh tests — TetGen through its library: a good box fills, an intersecting input becomes
// a clean GeometryError instead of the double-free crash of TetGen's own error path.
#include "plugins/tetgen_fill/tetgen_call.h"

#include <gtest/gtest.h>
#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "core/errors.h"

namespace prismesh {
namespace {

// The 12 triangles of an axis-aligned box, appended to `in` with target length h.
void add_box(TetgenInput& in, const Vec3& lo, const Vec3& hi, double h) {
  const int base = static_cast<int>(in.points.size());
  for (int k = 0; k < 8; ++k) {
    in.points.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                           k & 4 ? hi.z() : lo.z());
    in.target.push_back(h);
  }
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    in.triangles.push_back({base + f[0], base + f[1], base + f[2]});
    in.triangles.push_back({base + f[0], base + f[2], base + f[3]});
  }
}

}  // namespace

TEST(TetgenCall, FillsABoxKeepingItsBoundary) {
  TetgenInput in;
  add_box(in, Vec3(0, 0, 0), Vec3(1, 1, 1), 0.2);
  in.switches = "pYq1.3/15m";
  TetgenOutput out = run_tetgen(in);
  EXPECT_GE(out.tets.size(), 6u);
  double vol = 0;
  auto P = [&](int i) { return i < 8 ? in.points[i] : out.new_points[i - 8]; };
  for (const auto& t : out.tets) vol += std::abs(orient3d(P(t[0]), P(t[1]), P(t[2]), P(t[3]))) / 6;
  EXPECT_NEAR(vol, 1.0, 1e-12);
}

TEST(TetgenCall, IntersectingInputIsACleanError) {
  TetgenInput in;
  add_box(in, Vec3(0, 0, 0), Vec3(1, 1, 1), 0.3);
  add_box(in, Vec3(0.5, 0.5, 0.5), Vec3(1.5, 1.5, 1.5), 0.3);
  in.switches = "pYq1.3/15m";
  try {
    run_tetgen(in);
    FAIL() << "TetGen accepted intersecting boxes";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("TetGen failed"), std::string::npos) << e.what();
  }
  // The library is still usable after an error.
  TetgenInput good;
  add_box(good, Vec3(0, 0, 0), Vec3(1, 1, 1), 0.3);
  good.switches = "pYq1.3/15m";
  EXPECT_GE(run_tetgen(good).tets.size(), 6u);
}

// A thin aerofoil-like section extruded along y with no point between its ends: span-long
// sliver triangles, whose edges TetGen recovers with flip stars bounded first (run_tetgen).
// Whichever attempt gives the mesh, its boundary is the input's: every face without a
// neighbour is an input triangle, and none holds a point TetGen added.
TEST(TetgenCall, SpanLongSliversKeepTheirBoundary) {
  TetgenInput in;
  add_box(in, Vec3(-2, -2, -2), Vec3(3, 3, 2), 0.5);
  const int n = 120, base = static_cast<int>(in.points.size());
  for (int end = 0; end < 2; ++end)
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n;
      in.points.emplace_back(0.5 * std::cos(a), end, 0.01 * std::sin(a));
    }
  in.points.emplace_back(0, 0, 0);
  in.points.emplace_back(0, 1, 0);
  in.target.resize(in.points.size(), 0.05);
  const int c0 = base + 2 * n, c1 = c0 + 1;
  for (int k = 0; k < n; ++k) {
    const int a = base + k, b = base + (k + 1) % n;
    in.triangles.push_back({a, b, b + n});
    in.triangles.push_back({a, b + n, a + n});
    in.triangles.push_back({c0, b, a});
    in.triangles.push_back({c1, a + n, b + n});
  }
  in.holes.push_back(Vec3(0, 0.5, 0));
  in.switches = "pY";
  const TetgenOutput out = run_tetgen(in);
  std::set<std::array<int, 3>> input, boundary;
  for (auto t : in.triangles) std::sort(t.begin(), t.end()), input.insert(t);
  const int points = static_cast<int>(in.points.size());
  for (size_t t = 0; t < out.tets.size(); ++t)
    for (int k = 0; k < 4; ++k) {
      if (out.neighbours[t][k] >= 0) continue;
      std::array<int, 3> f;
      for (int j = 0, i = 0; j < 4; ++j)
        if (j != k) f[i++] = out.tets[t][j];
      for (int v : f) EXPECT_LT(v, points);
      std::sort(f.begin(), f.end());
      boundary.insert(f);
    }
  EXPECT_EQ(boundary, input);
}

// TetGen merges input points closer than -T times its box's diagonal: a unit box deep inside one
// of 2e8 loses its corners at the default 1e-8 and fails; at merge_tolerance's it fills, every
// corner of the small box kept. Past double precision it is a clean error naming farfield.D.
TEST(TetgenCall, SmallFeaturesFarInsideAHugeBoxGetASmallerTolerance) {
  EXPECT_EQ(merge_tolerance(0.05, 70), 0);  // the default capsule in its box: TetGen's own 1e-8
  EXPECT_DOUBLE_EQ(merge_tolerance(1, 3.5e8), 1e-3 / 3.5e8);
  try {
    merge_tolerance(0.05, 1e13);
    FAIL() << "a box 2e14 times the shortest edge was accepted";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("lower farfield.D"), std::string::npos) << e.what();
  }
  TetgenInput in;
  add_box(in, Vec3::Constant(-1e8), Vec3::Constant(1e8), 1e7);
  add_box(in, Vec3(0, 0, 0), Vec3(1, 1, 1), 0.5);
  for (int k = 12; k < 24; ++k) std::swap(in.triangles[k][1], in.triangles[k][2]);
  in.holes.push_back(Vec3::Constant(0.5));
  in.switches = "pYq1.3/15m";
  EXPECT_THROW(run_tetgen(in), GeometryError);
  char T[32];
  std::snprintf(T, sizeof T, "T%.3g", merge_tolerance(1, 2e8 * std::sqrt(3.0)));
  in.switches += T;
  const TetgenOutput out = run_tetgen(in);
  std::vector<bool> used(8, false);
  for (const auto& t : out.tets)
    for (int v : t)
      if (v >= 8 && v < 16) used[v - 8] = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), true), 8);
}

TEST(TetgenCall, SavedInputReadsBackExactly) {
  TetgenInput in;
  add_box(in, Vec3(0, 0, 0), Vec3(3, 3, 3), 0.7);
  add_box(in, Vec3(1, 1, 1), Vec3(1 + 1.0 / 3, 1.1, 1 + M_PI / 10), 0.1 / 3);
  for (int k = 12; k < 24; ++k) std::swap(in.triangles[k][1], in.triangles[k][2]);
  in.holes.push_back(Vec3(1.1, 1.05, 1.2));
  const std::string base = ::testing::TempDir() + "/saved_box";
  save_tetgen_input(in, base);
  tetgenio io;
  std::vector<char> name(base.begin(), base.end());
  name.push_back(0);
  ASSERT_TRUE(io.load_poly(name.data()));
  ASSERT_TRUE(io.load_mtr(name.data()));
  ASSERT_EQ(io.numberofpoints, static_cast<int>(in.points.size()));
  for (int i = 0; i < io.numberofpoints; ++i) {
    for (int d = 0; d < 3; ++d) EXPECT_EQ(io.pointlist[3 * i + d], in.points[i][d]);
    EXPECT_EQ(io.pointmtrlist[i], in.target[i]);
  }
  ASSERT_EQ(io.numberoffacets, static_cast<int>(in.triangles.size()));
  for (int f = 0; f < io.numberoffacets; ++f) {
    const tetgenio::polygon& p = io.facetlist[f].polygonlist[0];
    ASSERT_EQ(p.numberofvertices, 3);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p.vertexlist[k] - io.firstnumber, in.triangles[f][k]);
  }
  ASSERT_EQ(io.numberofholes, 1);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(io.holelist[d], in.holes[0][d]);
}

}  // namespace prismesh
