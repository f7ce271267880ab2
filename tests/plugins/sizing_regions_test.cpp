// prismesh tests — the fill's sizing regions: what the pipeline may say and what it refuses, the
// size each region asks, where its points go, and which of the fill's free points are kept round
// an envelope (sizing_regions.h, free_points.h, envelope_clearance.h).
#include "plugins/tetgen_fill/sizing_regions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/errors.h"
#include "plugins/tetgen_fill/envelope_clearance.h"
#include "plugins/tetgen_fill/fill_estimate.h"
#include "plugins/tetgen_fill/free_points.h"

namespace prismesh {
namespace {

std::vector<RegionSpec> read(const std::string& yaml) {
  Params p(YAML::Load(yaml), "tetgen_fill", "p.yaml");
  std::vector<RegionSpec> r = read_regions(p);
  p.done();
  return r;
}

std::string refusal(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

SizingRegion box_region(const Vec3& lo, const Vec3& hi, double size) {
  SizingRegion r;
  r.o = lo, r.u = Vec3::UnitX(), r.v = Vec3::UnitY(), r.w = Vec3::UnitZ();
  r.a = hi.x() - lo.x(), r.b = hi.y() - lo.y(), r.length = hi.z() - lo.z(), r.size = size;
  return r;
}

// The unit cube's surface, two triangles a face, every corner's target `target`.
struct Cube {
  std::vector<Vec3> points;
  std::vector<double> target;
  std::vector<std::array<int, 3>> tris;
};
Cube unit_cube(double target) {
  Cube c;
  for (int k = 0; k < 8; ++k) c.points.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  c.target.assign(8, target);
  c.tris = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return c;
}

}  // namespace

TEST(SizingRegions, ReadsTheThreeShapes) {
  const std::vector<RegionSpec> r = read(
      "regions:\n"
      "  - {box: [0, 0, 0, 1, 2, 3], size: 0.1}\n"
      "  - {cylinder: [0, 0, 0, 0, 0, 2, 0.5], size: 0.2}\n"
      "  - {wake: {direction: [0, 2, 0], length: 4, size: 0.05, growth: 0.1}}\n"
      "  - {wake: {length: 1, size: 0.3}}\n");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].kind, RegionKind::box);
  EXPECT_EQ(r[0].coords, (std::vector<double>{0, 0, 0, 1, 2, 3}));
  EXPECT_EQ(r[0].size, 0.1);
  EXPECT_EQ(r[1].kind, RegionKind::cylinder);
  EXPECT_EQ(r[1].coords.size(), 7u);
  EXPECT_EQ(r[2].kind, RegionKind::wake);
  EXPECT_EQ(r[2].direction, Vec3(0, 1, 0));  // normalised
  EXPECT_EQ(r[2].length, 4);
  EXPECT_EQ(r[2].growth, 0.1);
  EXPECT_EQ(r[3].direction, Vec3(1, 0, 0));  // the default
  EXPECT_EQ(r[3].growth, 0);
  EXPECT_NE(r[2].where.find("p.yaml:4"), std::string::npos) << r[2].where;
  EXPECT_TRUE(read("{}").empty());
}

TEST(SizingRegions, RefusesBadEntriesNamingTheirLine) {
  auto refused = [](const std::string& entry, const std::string& what) {
    const std::string e = refusal("regions:\n  - " + entry + "\n");
    EXPECT_NE(e.find(what), std::string::npos) << entry << " -> " << e;
    EXPECT_NE(e.find("p.yaml:2"), std::string::npos) << entry << " -> " << e;
  };
  refused("{size: 0.1}", "one of box, cylinder or wake");
  refused("{box: [0, 0, 0, 1, 1, 1], cylinder: [0, 0, 0, 1, 0, 0, 1], size: 1}",
          "one of box, cylinder or wake");
  refused("{box: [0, 0, 0, 1, 1], size: 0.1}", "list of 6 numbers");
  refused("{box: [0, 0, 0, 1, -1, 1], size: 0.1}", "x1 > x0");
  refused("{box: [0, 0, 0, 1, 1, x], size: 0.1}", "must be a number");
  refused("{box: [0, 0, 0, 1, 1, 1]}", "size is required");
  refused("{box: [0, 0, 0, 1, 1, 1], size: -2}", "must be positive");
  refused("{box: [0, 0, 0, 1, 1, 1], size: 1, growth: 2}", "unknown key 'growth'");
  refused("{cylinder: [0, 0, 0, 0, 0, 0, 1], size: 1}", "two distinct axis ends");
  refused("{cylinder: [0, 0, 0, 1, 0, 0, 0], size: 1}", "positive radius");
  refused("{wake: {direction: [0, 0, 0], length: 1, size: 1}}", "must not be zero");
  refused("{wake: {length: 1, size: 1, growth: -1}}", "zero or more");
  refused("{wake: {size: 1}}", "length is required");
  refused("{wake: {length: 1, size: 1, spread: 2}}", "unknown key 'spread'");
  refused("{wake: 3}", "must be a mapping");
  EXPECT_NE(refusal("regions: {box: [0, 0, 0, 1, 1, 1]}").find("list of mappings"),
            std::string::npos);
}

// Inside: the target (growing along w from the region's start, held past its end); outside: the
// target at the nearest point plus the grading times the distance; nothing without grading.
TEST(SizingRegions, FieldIsTheTargetInsideGradedOut) {
  const SizingRegion box = box_region(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.1);
  EXPECT_DOUBLE_EQ(box.field(Vec3(0.5, 0.5, 0.5), 0.2), 0.1);
  EXPECT_DOUBLE_EQ(box.field(Vec3(3, 0.5, 0.5), 0.2), 0.1 + 0.2 * 2);
  EXPECT_DOUBLE_EQ(box.field(Vec3(4, 5, 1), 0.2), 0.1 + 0.2 * 5);
  EXPECT_TRUE(std::isinf(box.field(Vec3(3, 0.5, 0.5), 0)));
  SizingRegion cyl;
  cyl.kind = RegionKind::cylinder;
  cyl.o = Vec3::Zero(), cyl.w = Vec3::UnitX(), cyl.u = Vec3::UnitY(), cyl.v = Vec3::UnitZ();
  cyl.a = 0.5, cyl.length = 2, cyl.size = 0.05;
  EXPECT_DOUBLE_EQ(cyl.distance(Vec3(1, 0.3, 0.3)), 0);
  EXPECT_NEAR(cyl.distance(Vec3(1, 0, 1.5)), 1, 1e-15);
  EXPECT_NEAR(cyl.distance(Vec3(5, 0, 4.5)), 5, 1e-15);  // 3 past the end, 4 out
  SizingRegion wake = box_region(Vec3(0, 0, 0), Vec3(1, 1, 4), 0.05);
  wake.growth = 0.1;
  EXPECT_DOUBLE_EQ(wake.field(Vec3(0.5, 0.5, 2), 0.2), 0.05 + 0.1 * 2);
  EXPECT_DOUBLE_EQ(wake.field(Vec3(0.5, 0.5, 6), 0.2), 0.05 + 0.1 * 4 + 0.2 * 2);
  EXPECT_DOUBLE_EQ(wake.area(), 2 * (1 + 2 * 4));
  EXPECT_DOUBLE_EQ(wake.volume(), 4);
}

TEST(SizingRegions, WakeStartsWhereTheEnvelopeEndsAndSpansIt) {
  RegionSpec s;
  s.kind = RegionKind::wake, s.length = 5, s.size = 0.05, s.growth = 0.1;
  const std::vector<Vec3> envelope = {Vec3(0, 0, -0.1), Vec3(1.2, 3, 0.1), Vec3(0.5, 1, 0)};
  const SizingRegion w = place_regions({s}, envelope)[0];
  EXPECT_DOUBLE_EQ(w.distance(Vec3(1.3, 1.5, 0)), 0);
  EXPECT_DOUBLE_EQ(w.distance(Vec3(6.1, 0.01, 0.09)), 0);
  EXPECT_NEAR(w.distance(Vec3(1.0, 1.5, 0)), 0.2, 1e-12);  // upstream of the envelope's end
  EXPECT_NEAR(w.distance(Vec3(3, 1.5, 0.5)), 0.4, 1e-12);  // above it
  EXPECT_NEAR(w.field(Vec3(3.2, 1.5, 0), 0.2), 0.05 + 0.1 * 2, 1e-12);
}

// The surface at its target, then halos 4 size / grading out and four times farther each, each
// the region grown by d (at L-infinity distance d for a box) and spaced size + grading d, until
// that reaches L.
TEST(SizingRegions, SamplesItsSurfaceThenHalosOut) {
  const SizingRegion box = box_region(Vec3(0, 0, 0), Vec3(2, 1, 1), 0.1);
  std::vector<Vec3> pts;
  std::vector<double> t;
  sample_region(box, 0.25, 5, pts, t);
  ASSERT_EQ(pts.size(), t.size());
  std::set<long> halos;
  const Box b{Vec3(0, 0, 0), Vec3(2, 1, 1)};
  for (size_t i = 0; i < pts.size(); ++i) {
    const Vec3 out = (b.lo - pts[i]).cwiseMax(pts[i] - b.hi);
    const double d = std::max(out.maxCoeff(), 0.0);
    halos.insert(std::lround(d * 1000));
    EXPECT_NEAR(t[i], 0.1 + 0.25 * d, 1e-12);
    if (d == 0)  // on the surface, not inside
      EXPECT_NEAR(std::min(out.cwiseAbs().minCoeff(), 1.0), 0, 1e-12) << pts[i].transpose();
  }
  EXPECT_EQ(halos, (std::set<long>{0, 1600, 6400}));  // 25.6 would be spaced 6.5 > L
  // Neighbours along the box's long edge are one target apart: 2 / 0.1 = 20 steps.
  std::set<long> xs;
  for (const Vec3& p : pts)
    if (p.y() == 0 && p.z() == 0) xs.insert(std::lround(p.x() * 1000));
  EXPECT_EQ(xs.size(), 21u);
  // No grading: the surface alone.
  std::vector<Vec3> bare;
  t.clear();
  sample_region(box, 0, 5, bare, t);
  for (const Vec3& p : bare) EXPECT_EQ(box.distance(p), 0);
}

TEST(SizingRegions, CylinderPointsLieOnItsSideAndEnds) {
  RegionSpec s;
  s.kind = RegionKind::cylinder, s.coords = {0, 0, 0, 0, 0, 2, 0.5}, s.size = 0.1;
  const SizingRegion c = place_regions({s}, {})[0];
  std::vector<Vec3> pts;
  std::vector<double> t;
  sample_region(c, 0, 1, pts, t);
  size_t side = 0;
  for (const Vec3& p : pts) {
    const double r = std::hypot(p.x(), p.y());
    const bool end = std::abs(p.z()) < 1e-12 || std::abs(p.z() - 2) < 1e-12;
    EXPECT_TRUE(end ? r <= 0.5 + 1e-12 : std::abs(r - 0.5) < 1e-12) << p.transpose();
    side += !end;
  }
  // 19 stations between the ends, each a ring of round(2 pi 0.5 / 0.1) = 31 points.
  EXPECT_EQ(side, 19u * 31);
}

// Round a unit cube of targets 0.05: a region's points inside the cube, nearer to it than their
// target, or coarser than its targets graded out are dropped; a shell's point coarser than the
// region asks is dropped; two equal regions give the points of one.
TEST(FreePoints, KeptClearOfTheEnvelopeAndNotCoarserThanAsked) {
  const Cube cube = unit_cube(0.05);
  const EnvelopeClearance env(cube.points, cube.target, cube.tris, 0.2);
  EXPECT_FALSE(env.clear(Vec3(0.5, 0.5, 0.5), 0.01, 1.25));  // inside
  EXPECT_FALSE(env.clear(Vec3(1.05, 0.5, 0.5), 0.1, 1.25));  // nearer than its target
  EXPECT_FALSE(env.clear(Vec3(1.3, 0.5, 0.5), 0.25, 1.25));  // 0.25 > 1.25 (0.05 + 0.2 * 0.3)
  EXPECT_TRUE(env.clear(Vec3(1.3, 0.5, 0.5), 0.1, 1.25));
  EXPECT_TRUE(env.clear(Vec3(5, 5, 5), 1.5, 1.25));  // 6.93 from the cube: 1.25 x 1.44 allowed
  EXPECT_FALSE(env.clear(Vec3(5, 5, 5), 3, 1.25));

  FreePointFrame f;
  f.wall = Box{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  f.farfield = Box{Vec3::Constant(-40), Vec3::Constant(41)};
  f.spacing = 0.05, f.L = 5, f.grading = 0.2;
  const SizingRegion through = box_region(Vec3(0.5, -0.5, -0.5), Vec3(3, 1.5, 1.5), 0.1);
  std::vector<ShellBox> shells = {{Vec3::Constant(-1), Vec3::Constant(2), 0.25, {12, 12, 12}}};
  const FreePoints one = free_points(shells, {through}, &env, f);
  ASSERT_GT(one.region_points, 0u);
  EXPECT_EQ(one.cut, 0u);  // the region crosses the first shell
  EXPECT_FALSE(one.uncut.empty());
  const size_t shell_total = 12 * 12 * 6 + 2;  // the lattice's surface points
  for (size_t i = 0; i < one.points.size(); ++i) {
    const Vec3& p = one.points[i];
    EXPECT_TRUE(env.clear(p, std::min(one.target[i], 0.25), 1.25)) << p.transpose();
    EXPECT_LE(one.target[i], 1.25 * through.field(p, 0.2) + 1e-12);
  }
  EXPECT_LT(one.points.size() - one.region_points, shell_total);  // some shell points dropped
  const FreePoints two = free_points(shells, {through, through}, &env, f);
  EXPECT_EQ(two.points, one.points);
}

// A region well inside the first shell leaves it whole as the fill's cut, its points the inner
// part's; the cut's faces still index the shell's points.
TEST(FreePoints, RegionInsideTheFirstShellKeepsTheCut) {
  const Cube cube = unit_cube(0.05);
  const EnvelopeClearance env(cube.points, cube.target, cube.tris, 0.2);
  FreePointFrame f;
  f.wall = Box{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  f.farfield = Box{Vec3::Constant(-200), Vec3::Constant(201)};
  f.spacing = 0.05, f.L = 6, f.grading = 0.2;
  const std::vector<ShellBox> shells = {{Vec3::Constant(-50), Vec3::Constant(51), 6, {10, 10, 10}}};
  const SizingRegion near = box_region(Vec3(1.2, 0, 0), Vec3(2.2, 1, 1), 0.1);
  const FreePoints S = free_points(shells, {near}, &env, f);
  EXPECT_EQ(S.uncut, "");
  EXPECT_EQ(S.cut, 11u * 11 * 11 - 9 * 9 * 9);
  EXPECT_GT(S.inner, S.cut);
  EXPECT_EQ(S.inner - S.cut, S.region_points);  // every region point is inside the cut
  for (const auto& t : S.cut_faces)
    for (int v : t) EXPECT_LT(static_cast<size_t>(v), S.cut);
}

// A region whose fill would not fit in memory is refused before any point is made.
TEST(FreePoints, OversizedRegionIsRefusedUpFront) {
  const SizingRegion huge = box_region(Vec3(0, 0, 0), Vec3(10, 10, 10), 1e-4);
  const Box far{Vec3::Constant(-50), Vec3::Constant(60)};
  const double tets = estimate_region_tets({huge}, far, 0.2);
  EXPECT_GT(tets, 1e15);
  try {
    refuse_oversized_fill(tets, 1, 0.2, tets);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tetgen_fill.regions"), std::string::npos) << e.what();
  }
  // Cut to the farfield box: the part outside costs nothing.
  const SizingRegion outside = box_region(Vec3(100, 0, 0), Vec3(110, 10, 10), 1e-4);
  EXPECT_EQ(estimate_region_tets({outside}, far, 0.2), 0);
}

}  // namespace prismesh
