// prismesh tests — end to end where boundary layers meet (collision issue acceptance): two
// spheres from far apart to 0.5% of the diameter, the catalog's two spheres and thin rounded
// plate, a tube and a box whose holes are narrower than twice the layer height. Valid, N layers on
// every curve, and the two fronts stay apart: the bound is half an outer layer of the most reduced
// curve (the stage stops each curve one outer layer before the other front).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>

#include "core/io/mesh_file.h"
#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

using testing::run_command;

// Meshes stl with the default pipeline and checks it twice (prismesh check, meshcheck); with
// `all_layers`, that every wall face carries N layer prisms.
YAML::Node mesh(const std::string& stl, const std::string& out, bool all_layers = true) {
  testing::Run r = run_command(testing::prismesh_bin() + " run " + testing::source_dir() +
                               "/pipelines/default.yaml --input " + stl + " --output " + out +
                               " --report " + out + ".json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code) return YAML::Node();
  EXPECT_EQ(run_command(testing::prismesh_bin() + " check " + out + " --surface " + stl).exit_code,
            0);
  if (!testing::meshcheck_bin().empty()) {
    testing::Run mc = run_command(testing::meshcheck_bin() + " --surface " + stl + " " + out);
    EXPECT_EQ(mc.exit_code, 0) << mc.out;
  }
  YAML::Node rep = YAML::LoadFile(out + ".json");
  if (all_layers) {
    EXPECT_EQ(rep["cells_by_kind"]["layer"]["prism"].as<long>(),
              rep["layers"]["N"].as<long>() * rep["surface"]["triangles"].as<long>())
        << "N layers on every wall face";
  }
  return rep;
}

std::string shape(const std::string& dir, const std::string& name, const std::string& args) {
  const std::string stl = dir + "/" + name + ".stl";
  EXPECT_EQ(run_command(testing::prismesh_bin() + " shape " + args + " --output " + stl).exit_code,
            0);
  return stl;
}

// Smallest distance between layer points of different fronts (connected sets of prisms), found
// with a hash grid of cell `reach`; returns `reach` if no two fronts come closer.
double front_distance(const VolumeMesh& m, double reach) {
  std::vector<int> up(m.points.size());
  std::iota(up.begin(), up.end(), 0);
  auto root = [&](int v) {
    while (up[v] != v) v = up[v] = up[up[v]];
    return v;
  };
  std::vector<char> layer(m.points.size(), 0);
  for (const auto& p : m.prisms)
    for (int k = 0; k < 6; ++k) layer[p[k]] = 1, up[root(p[k])] = root(p[0]);
  std::map<std::array<long, 3>, std::vector<int>> grid;
  auto cell = [&](const Vec3& x) {
    return std::array<long, 3>{static_cast<long>(std::floor(x.x() / reach)),
                               static_cast<long>(std::floor(x.y() / reach)),
                               static_cast<long>(std::floor(x.z() / reach))};
  };
  for (size_t v = 0; v < m.points.size(); ++v)
    if (layer[v]) grid[cell(m.points[v])].push_back(static_cast<int>(v));
  double best = reach;
  for (const auto& [c, pts] : grid)
    for (long i = -1; i <= 1; ++i)
      for (long j = -1; j <= 1; ++j)
        for (long k = -1; k <= 1; ++k) {
          auto it = grid.find({c[0] + i, c[1] + j, c[2] + k});
          if (it == grid.end()) continue;
          for (int a : pts)
            for (int b : it->second)
              if (root(a) != root(b)) best = std::min(best, (m.points[a] - m.points[b]).norm());
        }
  return best;
}

class TwoSpheres : public ::testing::TestWithParam<double> {};

TEST_P(TwoSpheres, FrontsKeepAGap) {
  const double gap = GetParam();
  const std::string dir =
      testing::temp_dir("two_spheres_" + std::to_string(static_cast<int>(gap * 1e4)));
  const std::string stl =
      shape(dir, "s", "two_spheres radius=0.5 gap=" + std::to_string(gap) + " spacing=0.04");
  YAML::Node rep = mesh(stl, dir + "/m.lb8.ugrid");
  ASSERT_TRUE(rep.IsMap());
  VolumeMesh m = read_mesh(dir + "/m.lb8.ugrid");
  const double h1 = rep["layers"]["h1"].as<double>(), r = rep["layers"]["r"].as<double>();
  const int N = rep["layers"]["N"].as<int>();
  const double outer = h1 * std::pow(r, N - 1) * rep["collisions"]["min_height_ratio"].as<double>();
  EXPECT_GE(front_distance(m, outer), 0.5 * outer);
  // The true gap is the wall facing the other sphere within two fronts and their clearance:
  // none when the spheres stand further apart, else some, all of it among the reduced area.
  const double true_gap = rep["layers"]["area_true_gap"].as<double>();
  if (gap > 2 * rep["layers"]["H"].as<double>() + outer) {
    EXPECT_EQ(rep["collisions"]["nodes_reduced"].as<long>(), 0);
    EXPECT_EQ(rep["layers"]["coverage"].as<double>(), 1.0);
    EXPECT_EQ(true_gap, 0.0);
  } else {
    EXPECT_GT(rep["collisions"]["nodes_reduced"].as<long>(), 0);
    EXPECT_LT(rep["layers"]["coverage"].as<double>(), 1.0);
    EXPECT_GT(true_gap, 0.0);
    EXPECT_LE(true_gap, 1 - rep["layers"]["area_coverage"].as<double>());
  }
  // By area: the reduced faces are the small ones near the gap, so the area at full height is
  // at least the fraction of faces; the mean height lies between the least and the full height,
  // which is the least the collisions left; nothing stops short of N layers.
  const YAML::Node L = rep["layers"];
  const double area = L["area_coverage"].as<double>(), mean = L["mean_height_ratio"].as<double>();
  const double least = L["min_height_ratio"].as<double>();
  EXPECT_GE(area, L["coverage"].as<double>());
  EXPECT_LE(area, 1.0);
  EXPECT_GE(mean, least);
  EXPECT_LE(mean, 1.0);
  EXPECT_NEAR(least, rep["collisions"]["min_height_ratio"].as<double>(), 1e-12);
  EXPECT_EQ(L["area_stopped"].as<double>(), 0.0);
  EXPECT_EQ(L["patches"]["wall"]["area_full"].as<double>(), area);  // the one patch is the wall
  if (area < 1) {
    EXPECT_LT(mean, 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Gaps, TwoSpheres, ::testing::Values(1.0, 0.1, 0.03, 0.01, 0.005));

TEST(Collisions, CatalogTwoSpheresAndThinPlate) {
  const std::string dir = testing::temp_dir("collide_catalog");
  for (const char* name : {"07_two_spheres", "12a_thin_plate_rounded"}) {
    const std::string stl = testing::shared_dir() + "/geometry/catalog/" + name + ".stl";
    YAML::Node rep = mesh(stl, dir + "/" + name + ".lb8.ugrid");
    ASSERT_TRUE(rep.IsMap()) << name;
    const double ratio = rep["collisions"]["min_height_ratio"].as<double>();
    EXPECT_GT(ratio, 0.0) << name;
    // Separate fronts stay at least half an outer layer of the most reduced curve apart.
    const double h1 = rep["layers"]["h1"].as<double>(), r = rep["layers"]["r"].as<double>();
    const double outer = h1 * std::pow(r, rep["layers"]["N"].as<int>() - 1) * ratio;
    EXPECT_GE(front_distance(read_mesh(dir + "/" + name + ".lb8.ugrid"), outer), 0.5 * outer)
        << name;
  }
}

TEST(Collisions, TubeWithAHoleNarrowerThanTwoLayerHeights) {
  const std::string dir = testing::temp_dir("tube");
  const std::string stl = shape(dir, "tube", "tube radius=0.5 hole=0.004 length=1 spacing=0.04");
  YAML::Node rep = mesh(stl, dir + "/tube.lb8.ugrid");
  ASSERT_TRUE(rep.IsMap());
  EXPECT_LT(2 * 0.004, 2 * rep["layers"]["H"].as<double>());
  EXPECT_GT(rep["collisions"]["nodes_reduced"].as<long>(), 0);
}

// Spheres 0.001 apart close their gap at exactly the smallest height scale, 0.02: reductions by
// 0.7 a round stop there instead of stepping past it to 0.0198 and giving up.
TEST(Collisions, ReducesDownToTheSmallestScaleNotPastIt) {
  const std::string dir = testing::temp_dir("floor");
  const std::string stl = shape(dir, "s", "two_spheres radius=0.5 gap=0.001 spacing=0.05");
  YAML::Node rep = mesh(stl, dir + "/s.lb8.ugrid");
  ASSERT_TRUE(rep.IsMap());
  EXPECT_NEAR(rep["collisions"]["min_height_ratio"].as<double>(), 0.02, 1e-12);
}

// Spheres 1e-4 apart need less than the smallest height scale: a clear error naming the place,
// and no mesh.
// Where fronts still meet at the smallest scale (two spheres 1e-4 and 1e-6 of a diameter apart,
// layers 0.01 tall), the last resort stops their layers short there (ALGORITHM.md Sec. 9): the
// run meshes, valid, and says where and how much. It used to fail naming the region. At 1e-6
// the nodes in the gap keep no layers: their wall faces meet the fill.
TEST(Collisions, StopsLayersShortWhereHeightRunsOut) {
  for (const char* gap : {"0.0001", "0.000001"}) {
    const std::string dir = testing::temp_dir(std::string("too_close_") + gap);
    const std::string stl =
        shape(dir, "s", std::string("two_spheres radius=0.5 gap=") + gap + " spacing=0.04");
    const std::string out = dir + "/m.lb8.ugrid";
    YAML::Node rep = mesh(stl, out, false);
    ASSERT_TRUE(rep.IsMap()) << gap;
    const YAML::Node c = rep["collisions"], L = rep["layers"];
    EXPECT_GT(c["nodes_stopped"].as<long>(), 0) << gap;
    EXPECT_GT(c["layers_removed"].as<long>(), c["nodes_stopped"].as<long>()) << gap;
    // Only the few faces in the gap: some of the area, far from all of it.
    EXPECT_GT(L["area_stopped"].as<double>(), 0.0) << gap;
    EXPECT_LT(L["area_stopped"].as<double>(), 0.02) << gap;
    EXPECT_LT(L["area_coverage"].as<double>(), 1.0) << gap;
    EXPECT_GT(L["area_coverage"].as<double>(), 0.9) << gap;
    EXPECT_LT(rep["cells_by_kind"]["layer"]["prism"].as<long>(),
              L["N"].as<long>() * rep["surface"]["triangles"].as<long>())
        << gap;
    EXPECT_NEAR(c["min_height_ratio"].as<double>(), 0.02, 1e-12) << gap;  // reduced, then stopped
    EXPECT_GT(rep["fill"]["inviscid_tets"].as<long>(), 0) << gap;
    if (std::string(gap) == "0.000001") {
      EXPECT_EQ(L["min_height_ratio"].as<double>(), 0.0);
    }
  }
}

// A cube with a square hole 1.5% of its size wide: the facing hole walls, the hole's sharp rims
// and concave corners all at once, with layers of 1% each side.
TEST(Collisions, BoxWithAHoleNarrowerThanTwoLayerHeights) {
  const std::string dir = testing::temp_dir("box_hole");
  const std::string stl = shape(dir, "box_hole", "box_hole size=1 hole=0.015 spacing=0.05");
  YAML::Node rep = mesh(stl, dir + "/box_hole.lb8.ugrid");
  ASSERT_TRUE(rep.IsMap());
  EXPECT_LT(0.015, 2 * rep["layers"]["H"].as<double>());
  EXPECT_GT(rep["collisions"]["nodes_reduced"].as<long>(), 0);
  EXPECT_LT(rep["layers"]["coverage"].as<double>(), 1.0);
}

}  // namespace
}  // namespace prismesh
