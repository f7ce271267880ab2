// prismesh tests — end to end on the whole catalog (corner issue): every surface, with the
// default pipeline, gives a mesh valid by `prismesh check` and meshcheck --surface; the ridge
// angle is a parameter (20, 30, 60 degrees all valid; 90 on cubes); real CAD from Debian's
// openfoam-examples (multi-patch flange, a bullet, a car with two shells); the slice picture.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

using testing::mesh_and_check;
using testing::run_command;

class Catalog : public ::testing::TestWithParam<std::string> {};

TEST_P(Catalog, DefaultPipelineIsValid) {
  const std::string name = GetParam();
  const std::string dir = testing::temp_dir("catalog_" + name);
  YAML::Node rep = mesh_and_check(testing::shared_dir() + "/geometry/catalog/" + name + ".stl",
                                  dir + "/m.lb8.ugrid", true);
  ASSERT_TRUE(rep.IsMap());
  // No collision here: every curve keeps its full height.
  EXPECT_EQ(rep["layers"]["coverage"].as<double>(), 1.0);
  EXPECT_EQ(rep["collisions"]["nodes_reduced"].as<long>(), 0);
}

INSTANTIATE_TEST_SUITE_P(Corners, Catalog,
                         ::testing::Values("01_unit_box", "02_box_wedge", "03_cube_missing_octant",
                                           "04_two_box", "05_box_through_hole",
                                           "06_two_cubes_saddle", "08_sphere",
                                           "09_hemisphere_cylinder", "10a_payload_sharp_rim",
                                           "10b_double_cone", "11_naca0012_wing",
                                           "12b_thin_plate_sharp"));

// The box-wedge's two non-Lipschitz nodes: smoothing the blend normals along their ridges (paper
// Fig. 13) keeps the full height; without it the twisted first-layer blends cost height there.
TEST(Saddle, BlendNormalSmoothingKeepsFullHeight) {
  const std::string dir = testing::temp_dir("saddle");
  const std::string stl = testing::shared_dir() + "/geometry/catalog/02_box_wedge.stl";
  YAML::Node on = mesh_and_check(stl, dir + "/on.lb8.ugrid", true);
  YAML::Node off =
      mesh_and_check(stl, dir + "/off.lb8.ugrid", true, "--set smooth_normals.saddle_rings=0");
  ASSERT_TRUE(on.IsMap() && off.IsMap());
  EXPECT_EQ(on["classification"]["node_classes"]["non_lipschitz"].as<long>(), 2);
  EXPECT_GT(on["smoothing"]["saddle_blend_moves"].as<long>(), 0);
  EXPECT_EQ(on["collisions"]["nodes_reduced"].as<long>(), 0);
  EXPECT_EQ(off["smoothing"]["saddle_blend_moves"].as<long>(), 0);
  EXPECT_GT(off["collisions"]["nodes_reduced"].as<long>(), 0);
}

TEST(RidgeAngle, TwentyThirtySixtyDegreesAllValid) {
  const std::string dir = testing::temp_dir("ridge_angle");
  long ridges_prev = 1L << 40;
  for (int angle : {20, 30, 60}) {
    YAML::Node rep = mesh_and_check(testing::shared_dir() + "/geometry/catalog/10b_double_cone.stl",
                                    dir + "/a" + std::to_string(angle) + ".lb8.ugrid", true,
                                    "--set classify.ridge_angle=" + std::to_string(angle));
    ASSERT_TRUE(rep.IsMap()) << angle;
    const long ridges = rep["classification"]["convex_ridges"].as<long>();
    EXPECT_LE(ridges, ridges_prev) << "fewer edges are ridges at a larger angle";
    ridges_prev = ridges;
  }
}

// The cube edges (90 deg) are no ridges at ridge_angle=90: one normal each, layers reduced and
// stopped at some nodes. It once ended with TetGen 1.5.0 aborting on a part of the split fill
// (the fallback is FinishFill's test now); it must mesh valid.
TEST(RidgeAngle, NinetyOnCubesMeshesValid) {
  const std::string dir = testing::temp_dir("ridge_angle_90");
  YAML::Node rep =
      mesh_and_check(testing::shared_dir() + "/geometry/catalog/06_two_cubes_saddle.stl",
                     dir + "/m.lb8.ugrid", true, "--set classify.ridge_angle=90");
  ASSERT_TRUE(rep.IsMap());
  EXPECT_EQ(rep["classification"]["convex_ridges"].as<long>(), 0);
  EXPECT_GT(rep["layers"]["area_coverage"].as<double>(), 0.95);
}

TEST(RealCad, OpenFoamExampleSurfaces) {
  const std::string geo = "/usr/share/doc/openfoam-examples/examples/resources/geometry";
  ASSERT_TRUE(testing::file_exists(geo + "/flange.stl.gz"))
      << "install openfoam-examples (.ci/setup --tests)";
  const std::string dir = testing::temp_dir("cad");
  const std::string car =
      "/usr/share/doc/openfoam-examples/examples/heatTransfer/buoyantSimpleFoam/"
      "simpleCarSolarPanel/"
      "constant/triSurface/simpleCar.stl.gz";
  struct Cad {
    std::string name, gz;
    bool one_patch;
  };
  for (const Cad& c : {Cad{"flange", geo + "/flange.stl.gz", false},
                       Cad{"bullet", geo + "/bullet.stl.gz", true}, Cad{"simpleCar", car, false}}) {
    const std::string stl = dir + "/" + c.name + ".stl";
    ASSERT_EQ(run_command("zcat " + c.gz + " > " + stl).exit_code, 0) << c.gz;
    YAML::Node rep = mesh_and_check(stl, dir + "/" + c.name + ".lb8.ugrid", c.one_patch);
    EXPECT_TRUE(rep.IsMap()) << c.name;
  }
}

TEST(Slice, PictureOfTheCutCells) {
  const std::string dir = testing::temp_dir("slice");
  ASSERT_EQ(run_command(testing::prismesh_bin() + " shape cylinder spacing=0.1 --output " + dir +
                        "/c.stl")
                .exit_code,
            0);
  ASSERT_EQ(
      run_command(testing::prismesh_bin() + " run " + testing::source_dir() +
                  "/pipelines/default.yaml --input " + dir + "/c.stl --output " + dir + "/c.msh")
          .exit_code,
      0);
  testing::Run s = run_command(testing::prismesh_bin() + " slice " + dir +
                               "/c.msh --plane x=1 --output " + dir + "/c.svg");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string svg = testing::read_file(dir + "/c.svg");
  size_t polygons = 0;
  for (size_t at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1))
    ++polygons;
  EXPECT_GT(polygons, 100u);
  EXPECT_NE(svg.find("#5b8def"), std::string::npos) << "prisms drawn";
  testing::Run miss = run_command(testing::prismesh_bin() + " slice " + dir +
                                  "/c.msh --plane x=1000 --output " + dir + "/none.svg");
  EXPECT_EQ(miss.exit_code, 1);
  EXPECT_NE(miss.err.find("no cell crosses the slice plane"), std::string::npos);
  EXPECT_FALSE(testing::file_exists(dir + "/none.svg"));
}

}  // namespace
}  // namespace prismesh
