// prismesh tests — a part of the fill cut by a plane: both sides closed, the face shared, and
// the two fills together the whole region.
#include "plugins/tetgen_fill/plane_cut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/geometry/box_lattice.h"
#include "plugins/tetgen_fill/tetgen_call.h"
#include "tests/fixtures/tetgen_volume.h"

namespace prismesh {
namespace {

// A box's lattice surface, side `side` centred at the origin, n cells an edge, turned by `turn`
// about z, appended to the pool and the part.
void add_box(PointPool& pool, CutPart& part, double side, int n, double turn, double target) {
  std::map<std::array<int, 3>, int> ids;
  const int cells[3] = {n, n, n};
  const double c = std::cos(turn), s = std::sin(turn);
  auto id = [&](int i, int j, int k) {
    const auto [it, fresh] = ids.try_emplace({i, j, k}, static_cast<int>(pool.points.size()));
    if (fresh) {
      const Vec3 p = Vec3(i, j, k) * (side / n) - Vec3::Constant(side / 2);
      pool.points.push_back(Vec3(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z()));
      pool.target.push_back(target);
    }
    return it->second;
  };
  for (const auto& t : box_lattice_triangles(cells, id)) part.triangles.push_back(t);
}

// Each edge of a closed surface is on exactly two of its triangles.
bool closed(const std::vector<std::array<int, 3>>& T) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : T)
    for (int k = 0; k < 3; ++k)
      ++count[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  for (const auto& [e, n] : count)
    if (n != 2) return false;
  return !T.empty();
}

TetgenInput input(const PointPool& pool, const CutPart& part) {
  TetgenInput in;
  std::map<int, int> local;
  auto use = [&](int v) {
    const auto [it, fresh] = local.try_emplace(v, static_cast<int>(in.points.size()));
    if (fresh) in.points.push_back(pool.points[v]), in.target.push_back(pool.target[v]);
    return it->second;
  };
  for (const auto& t : part.triangles) in.triangles.push_back({use(t[0]), use(t[1]), use(t[2])});
  for (int v : part.free) use(v);
  in.holes = part.holes;
  in.switches = "pYq1.4m";
  return in;
}

}  // namespace

// A turned cube inside a box, cut off both lattices' lines: each side is closed, keeps the face
// and its own free points, and the two fills' volumes sum to the region's.
TEST(PlaneCut, BothSidesFillTheRegionBetweenThem) {
  PointPool pool;
  CutPart part;
  add_box(pool, part, 1, 8, 0.35, 0.125);
  add_box(pool, part, 6, 5, 0, 1.2);
  part.holes = {Vec3(0.2, 0.02, 0.03)};
  for (const Vec3& f : {Vec3(0.15, 2, 2), Vec3(-2, -2, 1), Vec3(2, 2, -2)}) {
    part.free.push_back(static_cast<int>(pool.points.size()));
    pool.points.push_back(f), pool.target.push_back(0.6);
  }
  const size_t before = pool.points.size();
  // Fine at the cube, coarse at the box.
  const auto target = [](const Vec3& x) { return 0.125 + 0.35 * std::max(0.0, x.norm() - 0.7); };
  const PlaneCut cut = cut_by_plane(pool, part, 0, 0.13, target, 1.2);
  ASSERT_EQ(cut.failure, "");
  EXPECT_GT(cut.face_points, 10u);
  EXPECT_EQ(pool.points.size(), before + cut.face_points);
  EXPECT_GT(cut.seam_offset, 0);
  EXPECT_LT(cut.seam_offset, 1.2);  // the farfield's lattice
  EXPECT_TRUE(closed(cut.below.triangles));
  EXPECT_TRUE(closed(cut.above.triangles));
  // The free point by the plane is dropped, the others kept on their sides; the hole goes above.
  EXPECT_EQ(cut.below.free, (std::vector<int>{static_cast<int>(before) - 2}));
  EXPECT_EQ(cut.above.free, (std::vector<int>{static_cast<int>(before) - 1}));
  EXPECT_TRUE(cut.below.holes.empty());
  EXPECT_EQ(cut.above.holes.size(), 1u);
  double sum = 0;
  for (const CutPart* side : {&cut.below, &cut.above}) {
    const TetgenInput in = input(pool, *side);
    const TetgenOutput out = run_tetgen(in);
    EXPECT_GT(out.tets.size(), 100u);
    sum += testing::tetgen_volume(in, out);
  }
  EXPECT_NEAR(sum, 216 - 1, 1e-9 * 216);
}

// A plane past the part, or a boundary that is not closed: refused, the pool unchanged.
TEST(PlaneCut, RefusesWhatItCannotCut) {
  PointPool pool;
  CutPart part;
  add_box(pool, part, 6, 3, 0, 2);
  const size_t n = pool.points.size();
  const auto flat = [](const Vec3&) { return 2.0; };
  EXPECT_NE(cut_by_plane(pool, part, 1, 4, flat, 2).failure, "");
  part.triangles.pop_back();
  EXPECT_NE(cut_by_plane(pool, part, 1, 0.1, flat, 2).failure, "");
  EXPECT_EQ(pool.points.size(), n);
}

}  // namespace prismesh
