// prismesh tests — TetGen through its library: a good box fills, an intersecting input becomes
// a clean GeometryError instead of the double-free crash of TetGen's own error path.
#include "plugins/tetgen_fill/tetgen_call.h"

#include <gtest/gtest.h>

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

}  // namespace prismesh
