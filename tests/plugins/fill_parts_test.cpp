// prismesh tests — the fill in K parts: each part closed, the parts together the whole region,
// the same parts every time.
#include "plugins/tetgen_fill/fill_parts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/geometry/box_lattice.h"
#include "tests/fixtures/tetgen_volume.h"

namespace prismesh {
namespace {

// A box's lattice surface, side `side` centred at the origin, n cells an edge, appended.
void add_box(TetgenInput& in, double side, int n, double target) {
  std::map<std::array<int, 3>, int> ids;
  const int cells[3] = {n, n, n};
  auto id = [&](int i, int j, int k) {
    const auto [it, fresh] = ids.try_emplace({i, j, k}, static_cast<int>(in.points.size()));
    if (fresh) {
      in.points.push_back(Vec3(i, j, k) * (side / n) - Vec3::Constant(side / 2));
      in.target.push_back(target);
    }
    return it->second;
  };
  for (const auto& t : box_lattice_triangles(cells, id)) in.triangles.push_back(t);
}

// A unit cube's envelope inside a farfield box of side 6, laid out as the fill lays it out
// (no sizing shells: no first shell to cut at).
struct Whole {
  TetgenInput in;
  FillLayout layout;
  FillFrame frame;
};

Whole whole() {
  Whole w;
  add_box(w.in, 1, 8, 0.125);
  w.layout.envelope_points = w.in.points.size();
  w.layout.envelope_triangles = w.in.triangles.size();
  add_box(w.in, 6, 5, 1.2);
  w.layout.cut_first = w.layout.cut_end = w.layout.inner_end = w.in.points.size();
  w.in.holes = {Vec3(0.01, 0.02, 0.03)};
  w.in.switches = "pYq1.4m";
  w.frame.wall = {Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  w.frame.farfield = {Vec3::Constant(-3), Vec3::Constant(3)};
  w.frame.spacing = 0.125, w.frame.grading = 0.3, w.frame.L = 1.2;
  return w;
}

}  // namespace

// Four parts by planes (three cuts), each TetGen's to fill: together they fill the region
// between the cube and the box, their estimates balanced, every point the whole input's or a
// cut face's.
TEST(FillParts, FourPartsFillTheRegion) {
  const Whole w = whole();
  const FillParts R = fill_parts(w.in, w.layout, 4, true, true, w.frame);
  ASSERT_EQ(R.parts.size(), 4u) << R.short_by;
  EXPECT_EQ(R.planes, 3);
  EXPECT_GT(R.face_points.size(), 0u);
  const double mean = (R.estimate[0] + R.estimate[1] + R.estimate[2] + R.estimate[3]) / 4;
  double sum = 0;
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_LT(R.estimate[k], 1.5 * mean);
    const FillPart& P = R.parts[k];
    for (size_t l = 0; l < P.whole.size(); ++l) {
      const size_t v = static_cast<size_t>(P.whole[l]);
      ASSERT_LT(v, w.in.points.size() + R.face_points.size());
      EXPECT_EQ(P.in.points[l],
                v < w.in.points.size() ? w.in.points[v] : R.face_points[v - w.in.points.size()]);
    }
    sum += testing::tetgen_volume(P.in, run_tetgen(P.in));
  }
  EXPECT_NEAR(sum, 216 - 1, 1e-9 * 216);
}

// The same input gives the same parts, point for point; one part asked gives the whole.
TEST(FillParts, TheSamePartsEveryTime) {
  const Whole w = whole();
  const FillParts a = fill_parts(w.in, w.layout, 3, true, true, w.frame);
  const FillParts b = fill_parts(w.in, w.layout, 3, true, true, w.frame);
  ASSERT_EQ(a.parts.size(), 3u);
  ASSERT_EQ(b.parts.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a.parts[k].whole, b.parts[k].whole);
    EXPECT_EQ(a.parts[k].in.triangles, b.parts[k].in.triangles);
  }
  EXPECT_EQ(a.face_points, b.face_points);
  const FillParts one = fill_parts(w.in, w.layout, 1, true, true, w.frame);
  ASSERT_EQ(one.parts.size(), 1u);
  EXPECT_EQ(one.parts[0].in.points, w.in.points);
}

}  // namespace prismesh
