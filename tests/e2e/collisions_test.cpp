// prismesh tests — end to end where boundary layers meet (collision issue acceptance): two
// spheres from far apart to 0.5% of the diameter, the catalog's two spheres and thin rounded
// plate, a tube whose hole is narrower than twice the layer height. Valid, N layers on every
// curve, and the two fronts stay apart: the bound is half an outer layer of the most reduced
// curve (the stage stops each curve one outer layer before the other front).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "core/io/mesh_file.h"
#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

using testing::run_command;

YAML::Node mesh(const std::string& stl, const std::string& out) {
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
  EXPECT_EQ(rep["cells_by_kind"]["layer"]["prism"].as<long>(),
            rep["layers"]["N"].as<long>() * rep["surface"]["triangles"].as<long>())
      << "N layers on every wall face";
  return rep;
}

std::string shape(const std::string& dir, const std::string& name, const std::string& args) {
  const std::string stl = dir + "/" + name + ".stl";
  EXPECT_EQ(run_command(testing::prismesh_bin() + " shape " + args + " --output " + stl).exit_code,
            0);
  return stl;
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
  // Every layer point of each sphere, split by the mid-plane between them.
  double a = -1e300, b = 1e300;
  for (const auto& p : m.prisms)
    for (int k = 0; k < 6; ++k) {
      const double x = m.points[p[k]].x();
      if (x < 0.5 + gap / 2)
        a = std::max(a, x);
      else
        b = std::min(b, x);
    }
  EXPECT_GT(b - a, 0.5 * outer) << "fronts " << a << " and " << b;
  if (gap > 2 * rep["layers"]["H"].as<double>() + outer) {
    EXPECT_EQ(rep["collisions"]["nodes_reduced"].as<long>(), 0);
    EXPECT_EQ(rep["layers"]["coverage"].as<double>(), 1.0);
  } else {
    EXPECT_GT(rep["collisions"]["nodes_reduced"].as<long>(), 0);
    EXPECT_LT(rep["layers"]["coverage"].as<double>(), 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Gaps, TwoSpheres, ::testing::Values(1.0, 0.1, 0.03, 0.01, 0.005));

TEST(Collisions, CatalogTwoSpheresAndThinPlate) {
  const std::string dir = testing::temp_dir("collide_catalog");
  for (const char* name : {"07_two_spheres", "12a_thin_plate_rounded"}) {
    const std::string stl = testing::shared_dir() + "/geometry/catalog/" + name + ".stl";
    YAML::Node rep = mesh(stl, dir + "/" + name + ".lb8.ugrid");
    ASSERT_TRUE(rep.IsMap()) << name;
    EXPECT_GT(rep["collisions"]["min_height_ratio"].as<double>(), 0.0) << name;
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

}  // namespace
}  // namespace prismesh
