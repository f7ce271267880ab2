// prismesh tests — the fast part of the real-CAD corpus (issue 18; bench/realcad.sh runs it
// all): CAD solids nobody here made mesh valid with the default pipeline (prismesh check and
// meshcheck --surface) and keep full layers on the area the issue asks for. Each body stands
// for a cause of lost height that was fixed; the bound is what the fix reached.
#include <gtest/gtest.h>

#include <ostream>

#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

struct Body {
  const char* name;
  double min_area;  // least area fraction at full height
};
void PrintTo(const Body& b, std::ostream* os) { *os << b.name; }

class RealCad : public ::testing::TestWithParam<Body> {};

TEST_P(RealCad, MeshesValidWithFullLayers) {
  const Body& b = GetParam();
  const std::string stl = testing::shared_dir() + "/geometry/realcad/" + b.name + ".stl";
  ASSERT_TRUE(testing::file_exists(stl)) << stl;
  const std::string dir = testing::temp_dir(std::string("realcad_") + b.name);
  YAML::Node rep = testing::mesh_and_check(stl, dir + "/m.lb8.ugrid", true);
  ASSERT_TRUE(rep.IsMap());
  EXPECT_GE(rep["layers"]["area_coverage"].as<double>(), b.min_area) << b.name;
  EXPECT_EQ(rep["collisions"]["nodes_stopped"].as<long>(), 0) << b.name << ": no layer stopped";
}

// The crankshaft's invalid prisms joined convex ridge nodes to concave ones across narrow faces:
// smoothing left the ridges' directions out and never ran on them (area 0.863 before). The
// flange's likewise (0.967). The bracket's reductions spread over four rings of nodes (0.930).
// The block-slot plate failed before the last resort existed, then kept its slot's layers only
// by stopping them at 12 nodes; with its outer cells capped, not split, it needs none (min
// height 0.49). The screw and wrench were full before and stay so.
INSTANTIATE_TEST_SUITE_P(
    Corpus, RealCad,
    ::testing::Values(Body{"02_crankshaft_4a", 0.97}, Body{"08_flange_io1", 0.99},
                      Body{"05_part_bracket", 0.97}, Body{"11_block_slot_plate", 0.97},
                      Body{"06_screw", 0.99}, Body{"09_wrench", 1.0}),
    [](const ::testing::TestParamInfo<Body>& i) { return std::string(i.param.name).substr(3); });

}  // namespace
}  // namespace prismesh
