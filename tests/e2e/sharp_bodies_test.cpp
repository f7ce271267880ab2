// prismesh tests — end to end on bodies with sharp convex ridges and cusps (ridge issue
// acceptance): valid by `prismesh check` and meshcheck, all N layers at full height everywhere
// (coverage 1.0), blend cells present, and layer cells usable: scaled corner Jacobian >= 0.02
// for every kind of layer cell but the first-layer cusp tets, whose bound is 1e-4 (they span
// the fan at a cusp within one first-layer height, so they are as thin as h1 / edge allows).
// Also the swap of the convex-convex ridge template from YAML.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

using testing::run_command;

struct Body {
  std::string name, shape, surface;
};
void PrintTo(const Body& b, std::ostream* os) { *os << b.name; }

std::string surface_of(const Body& b, const std::string& dir) {
  if (b.shape.empty()) return testing::shared_dir() + "/geometry/catalog/" + b.surface;
  const std::string stl = dir + "/" + b.name + ".stl";
  EXPECT_EQ(
      run_command(testing::prismesh_bin() + " shape " + b.shape + " --output " + stl).exit_code, 0);
  return stl;
}

YAML::Node mesh(const std::string& stl, const std::string& out, const std::string& extra = "") {
  const std::string report = out + ".json";
  testing::Run r = run_command(testing::prismesh_bin() + " run " + testing::source_dir() +
                               "/pipelines/default.yaml --input " + stl + " --output " + out +
                               " --report " + report + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return YAML::Node();
  testing::Run own = run_command(testing::prismesh_bin() + " check " + out + " --surface " + stl);
  EXPECT_EQ(own.exit_code, 0) << own.out;
  if (!testing::meshcheck_bin().empty()) {
    testing::Run mc = run_command(testing::meshcheck_bin() + " --surface " + stl + " " + out);
    EXPECT_EQ(mc.exit_code, 0) << mc.out;
  }
  return YAML::LoadFile(report);
}

class SharpBody : public ::testing::TestWithParam<Body> {};

TEST_P(SharpBody, FullHeightLayersWithUsableBlends) {
  const Body& b = GetParam();
  const std::string dir = testing::temp_dir("sharp_" + b.name);
  const std::string stl = surface_of(b, dir);
  YAML::Node rep = mesh(stl, dir + "/" + b.name + ".lb8.ugrid");
  ASSERT_TRUE(rep.IsMap());
  EXPECT_EQ(rep["layers"]["coverage"].as<double>(), 1.0);
  EXPECT_EQ(rep["collisions"]["nodes_reduced"].as<long>(), 0);
  EXPECT_GT(rep["classification"]["convex_ridges"].as<long>(), 0);
  EXPECT_GT(rep["cells_by_kind"]["ridge_blend"]["hex"].as<long>(), 0);
  EXPECT_GT(rep["layers"]["fans"]["blended_edges"].as<long>(), 0);
  for (const auto& kv : rep["layer_quality"]) {
    const std::string kind = kv.first.as<std::string>();
    EXPECT_GE(kv.second.as<double>(), kind == "cusp_blend" ? 1e-4 : 0.02) << kind;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Ridges, SharpBody,
    ::testing::Values(Body{"hemisphere_cylinder", "", "09_hemisphere_cylinder.stl"},
                      Body{"payload_sharp_rim", "", "10a_payload_sharp_rim.stl"},
                      Body{"double_cone", "", "10b_double_cone.stl"},
                      Body{"flat_cylinder", "cylinder radius=0.5 length=2 spacing=0.05", ""}),
    [](const auto& info) { return info.param.name; });

TEST(TemplateSwap, SingleHexRidgeFromYamlIsValidToo) {
  const std::string dir = testing::temp_dir("swap");
  const Body cyl{"cylinder", "cylinder radius=0.5 length=2 spacing=0.05", ""};
  const std::string stl = surface_of(cyl, dir);
  // H = 0.15 makes the default fan several segments wide (the aspect cap lifted); single_hex
  // keeps one.
  const std::string layers = "--set layers.H=0.15 --set layers.fan_aspect=1e6";
  YAML::Node fan = mesh(stl, dir + "/fan.msh", layers);
  YAML::Node one = mesh(stl, dir + "/single.msh",
                        layers + " --set 'normals.templates={convex_convex_ridge: single_hex}'");
  ASSERT_TRUE(fan.IsMap() && one.IsMap());
  EXPECT_EQ(one["normals"]["templates"]["convex_convex_ridge"].as<std::string>(),
            "convex_convex_ridge/single_hex");
  EXPECT_EQ(fan["normals"]["templates"]["convex_convex_ridge"].as<std::string>(),
            "convex_convex_ridge/fan");
  const long ridge_edges = one["layers"]["fans"]["blended_edges"].as<long>();
  EXPECT_EQ(one["layers"]["fans"]["fan_curves"].as<long>(), 0);
  EXPECT_GT(fan["layers"]["fans"]["fan_curves"].as<long>(), 0);
  EXPECT_EQ(one["cells_by_kind"]["ridge_blend"]["prism"].as<long>(), ridge_edges);
  const YAML::Node chains = fan["layers"]["fans"]["chains_by_segments"];
  ASSERT_EQ(chains.size(), 1u);  // both rims: one fan size
  const long seg = std::stol(chains.begin()->first.as<std::string>());
  EXPECT_GE(seg, 2);
  EXPECT_EQ(fan["cells_by_kind"]["ridge_blend"]["prism"].as<long>(), seg * ridge_edges);
  EXPECT_EQ(fan["layers"]["fans"]["fan_curves"].as<long>(), (seg - 1) * ridge_edges);
}

}  // namespace
}  // namespace prismesh
