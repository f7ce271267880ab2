// prismesh tests — progress lines of a real run (issue 20): with stderr not a terminal and a
// line every 0.2 s, the fill shows TetGen's phase and its workers' memory, the write and report
// stages theirs, and the mesh is the same as without them.
#include <gtest/gtest.h>

#include <regex>

#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

TEST(Progress, LongStagesShowWhatTheyDo) {
  const std::string dir = testing::temp_dir("progress");
  const std::string run = testing::prismesh_bin() + " run " + testing::source_dir() +
                          "/pipelines/default.yaml --input " + testing::shared_dir() +
                          "/geometry/catalog/08_sphere.stl --set tetgen_fill.size_scale=0.5 ";
  const testing::Run with =
      testing::run_command("PRISMESH_PROGRESS=lines:0.2 " + run + "--output " + dir + "/a.msh");
  ASSERT_EQ(with.exit_code, 0) << with.err;
  const std::regex tetgen(
      R"(\n      \.\.\. tetgen_fill: TetGen(: |, part 1: )[a-z ]+.*; workers? \d+ MB \(\d+\.\d s\)\n)");
  EXPECT_TRUE(std::regex_search(with.err, tetgen)) << with.err;
  EXPECT_NE(with.err.find("refining mesh"), std::string::npos) << with.err;
  const testing::Run without =
      testing::run_command("PRISMESH_PROGRESS=off " + run + "--output " + dir + "/b.msh");
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_EQ(without.err.find("      ... "), std::string::npos) << without.err;
  EXPECT_EQ(testing::read_file(dir + "/a.msh"), testing::read_file(dir + "/b.msh"));
  const testing::Run bad =
      testing::run_command("PRISMESH_PROGRESS=loud " + run + "--output " + dir + "/c.msh");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("prismesh: error: PRISMESH_PROGRESS: expected off, live, lines"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(testing::file_exists(dir + "/c.msh"));
}

}  // namespace
}  // namespace prismesh
