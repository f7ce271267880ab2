// prismesh tests — the fill's parts on MPI ranks (core/ranks.h, part_server.h): under mpirun
// part k runs on rank k mod ranks, in a worker of that rank's own, and the mesh is the one the
// parts make here, byte for byte. Skipped in a build without MPI.
#include <gtest/gtest.h>

#include "tests/e2e/cli.h"

namespace prismesh {

// The two spheres' fill starts ahead and is restarted once the collisions have changed the
// envelope, so the ranks' first parts are cancelled on the way.
TEST(MpiRanks, PartsOnRanksGiveTheLocalMesh) {
#ifndef PRISMESH_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  const std::string stl = testing::shared_dir() + "/geometry/catalog/07_two_spheres.stl";
  ASSERT_TRUE(testing::file_exists(stl));
  const std::string dir = testing::temp_dir("mpi_ranks");
  const std::string run = " run " + testing::source_dir() + "/pipelines/default.yaml --input " +
                          stl + " --set tetgen_fill.parts=3";
  YAML::Node here =
      testing::mesh_and_check(stl, dir + "/here.msh", true, "--set tetgen_fill.parts=3");
  ASSERT_TRUE(here.IsMap());
  EXPECT_EQ(here["fill"]["ranks"].as<long>(), 1);
  const std::string local = testing::read_file(dir + "/here.msh");
  for (int np : {2, 3}) {
    const std::string out = dir + "/np" + std::to_string(np);
    const testing::Run r = testing::run_command(
        "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " PRISMESH_MPIEXEC
        " --oversubscribe -np " +
        std::to_string(np) + " " + testing::prismesh_bin() + run + " --output " + out +
        ".msh --report " + out + ".json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("(restarted"), std::string::npos) << r.err;
    EXPECT_EQ(testing::read_file(out + ".msh"), local) << np << " ranks";
    const YAML::Node fill = YAML::LoadFile(out + ".json")["fill"];
    EXPECT_EQ(fill["ranks"].as<long>(), np);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(fill["tetgen_parts_rank"][k].as<int>(), k % np);
  }
#endif
}

}  // namespace prismesh
