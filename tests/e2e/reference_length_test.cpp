// prismesh tests — the reference length (issue 19, item 4): printed on a line of its own, named
// reference_length in the report, every relative size a multiple of it, and `chord`, its former
// name, still read to the same mesh.
#include <gtest/gtest.h>

#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

struct Meshed {
  testing::Run run;
  YAML::Node report;
};

Meshed mesh(const std::string& dir, const std::string& name, const std::string& extra) {
  Meshed m;
  const std::string out = dir + "/" + name + ".msh";
  m.run = testing::run_command(testing::prismesh_bin() + " run " + testing::source_dir() +
                               "/pipelines/default.yaml --input " + testing::shared_dir() +
                               "/geometry/catalog/08_sphere.stl --output " + out + " --report " +
                               out + ".json " + extra);
  EXPECT_EQ(m.run.exit_code, 0) << m.run.err;
  if (m.run.exit_code == 0) m.report = YAML::LoadFile(out + ".json");
  return m;
}

TEST(ReferenceLength, PrintedNamedAndScalingTheRelativeSizes) {
  const std::string dir = testing::temp_dir("reference_length");
  const Meshed plain = mesh(dir, "plain", "");
  ASSERT_TRUE(plain.report);
  const double extent = plain.report["surface"]["reference_length"].as<double>();
  EXPECT_NE(plain.run.err.find("      reference length " +
                               plain.report["surface"]["reference_length"].as<std::string>() +
                               " = the largest bounding-box extent (box "),
            std::string::npos)
      << plain.run.err;
  EXPECT_NE(plain.run.err.find("set read_surface.reference_length to the body's own"),
            std::string::npos);
  EXPECT_FALSE(plain.report["surface"]["reference_length_given"].as<bool>());
  const Meshed two =
      mesh(dir, "two", "--set read_surface.reference_length=" + std::to_string(2 * extent));
  ASSERT_TRUE(two.report);
  EXPECT_NE(two.run.err.find(" (read_surface.reference_length)\n"), std::string::npos)
      << two.run.err;
  EXPECT_NE(two.run.err.find("(given)"), std::string::npos);  // the report's summary
  EXPECT_TRUE(two.report["surface"]["reference_length_given"].as<bool>());
  EXPECT_NEAR(two.report["layers"]["H"].as<double>(), 2 * plain.report["layers"]["H"].as<double>(),
              1e-9 * extent);
  EXPECT_NEAR(two.report["farfield"]["L"].as<double>(),
              2 * plain.report["farfield"]["L"].as<double>(), 1e-9 * extent);
  // The former name gives the same mesh.
  const Meshed chord = mesh(dir, "chord", "--set read_surface.chord=" + std::to_string(2 * extent));
  EXPECT_EQ(testing::read_file(dir + "/two.msh"), testing::read_file(dir + "/chord.msh"));
}

}  // namespace
}  // namespace prismesh
