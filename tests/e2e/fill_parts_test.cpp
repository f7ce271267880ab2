// prismesh tests — the fill in parts cut by planes (fill_parts.h): the mesh is valid, its parts
// are those asked, and it is the same byte for byte on one core as on two.
#include <gtest/gtest.h>

#include "tests/e2e/cli.h"

namespace prismesh {

TEST(FillParts, ThreePartsMeshValidAndTheSameOnAnyCoreCount) {
  const std::string stl = testing::shared_dir() + "/geometry/catalog/09_hemisphere_cylinder.stl";
  ASSERT_TRUE(testing::file_exists(stl));
  const std::string dir = testing::temp_dir("fill_parts");
  YAML::Node rep =
      testing::mesh_and_check(stl, dir + "/two.msh", true, "--set tetgen_fill.parts=3");
  ASSERT_TRUE(rep.IsMap());
  const YAML::Node fill = rep["fill"];
  EXPECT_EQ(fill["parts"].as<long>(), 3);
  EXPECT_GE(fill["cut_planes"].as<long>(), 1);
  EXPECT_GT(fill["cut_face_points"].as<long>(), 0);
  EXPECT_EQ(fill["split_failed"].as<std::string>(), "");
  long tets = 0;
  for (const auto& t : fill["tetgen_parts_tets"]) tets += t.as<long>();
  EXPECT_EQ(tets, fill["inviscid_tets"].as<long>());
  const testing::Run one =
      testing::run_command("PRISMESH_THREADS=1 " + testing::prismesh_bin() + " run " +
                           testing::source_dir() + "/pipelines/default.yaml --input " + stl +
                           " --output " + dir + "/one.msh --set tetgen_fill.parts=3");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(testing::read_file(dir + "/one.msh"), testing::read_file(dir + "/two.msh"));
}

}  // namespace prismesh
