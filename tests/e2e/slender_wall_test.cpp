// prismesh tests — a wall of slender triangles, as CAD exports an extruded aerofoil (OpenFOAM's
// NACA0012.obj: one row of span-long triangles, caps zig-zagged between the upper and lower
// sides): the mesh is valid, and the inner part of the fill (all of it when there is no cut) is
// seeded instead of refined (slender_envelope.h), where an isotropic wall's is refined as before.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include "core/vec.h"
#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

// NACA 0012 with a closed trailing edge, chord 1 along x, span y in [-0.5, 0.5], n points per
// side at cosine spacing (1e-4 of the chord at the ends for n = 150), as an OBJ file.
std::string slender_aerofoil(const std::string& path, int n) {
  auto half = [](double x) {
    return 0.6 * (0.2969 * std::sqrt(x) - 0.126 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                  0.1036 * x * x * x * x);
  };
  // The section's loop: leading edge, upper side to the trailing edge, lower side back.
  std::vector<std::array<double, 2>> loop;  // (x, z)
  for (int i = 0; i <= n; ++i) {
    const double x = 0.5 * (1 - std::cos(M_PI * i / n));
    loop.push_back({x, i == n ? 0 : half(x)});
  }
  for (int i = n - 1; i >= 1; --i) loop.push_back({loop[i][0], -loop[i][1]});
  const int m = static_cast<int>(loop.size());
  std::ofstream f(path);
  for (const double y : {-0.5, 0.5})
    for (const auto& p : loop) f << "v " << p[0] << " " << y << " " << p[1] << "\n";
  auto id = [&](int side, int k) { return 1 + side * m + (k % m); };
  // Sides: one row of two triangles a loop edge, out of the section.
  for (int k = 0; k < m; ++k) {
    f << "f " << id(0, k) << " " << id(0, k + 1) << " " << id(1, k + 1) << "\n";
    f << "f " << id(0, k) << " " << id(1, k + 1) << " " << id(1, k) << "\n";
  }
  // Caps: between upper point i (loop index i) and lower point i (loop index m - i).
  for (int side = 0; side < 2; ++side) {
    auto tri = [&](int a, int b, int c) {
      if (side == 0) std::swap(b, c);
      f << "f " << id(side, a) << " " << id(side, b) << " " << id(side, c) << "\n";
    };
    tri(0, 1, m - 1);
    for (int i = 1; i + 1 < n; ++i) {
      tri(i, i + 1, m - i - 1);
      tri(i, m - i - 1, m - i);
    }
    tri(n - 1, n, n + 1);
  }
  return path;
}

}  // namespace

TEST(SlenderWall, ExtrudedAerofoilMeshesWithItsInnerFillSeeded) {
  const std::string dir = testing::temp_dir("slender_wall");
  const std::string obj = slender_aerofoil(dir + "/naca.obj", 150);
  YAML::Node rep = testing::mesh_and_check(obj, dir + "/m.msh", true);
  ASSERT_TRUE(rep.IsMap());
  const YAML::Node fill = rep["fill"];
  EXPECT_GT(fill["unrefinable_share"].as<double>(), 0.8);
  EXPECT_GT(fill["inner_seeds"].as<long>(), 0);
  ASSERT_EQ(fill["tetgen_parts_tets"].size(), 2u) << "cut at the first shell";
  EXPECT_GT(fill["tetgen_parts_tets"][0].as<long>(), 0);
  EXPECT_EQ(fill["tetgen_parts_new_points"][0].as<long>(), 0) << "the inner part not refined";
  EXPECT_GT(fill["tetgen_parts_new_points"][1].as<long>(), 0) << "the outer part refined";
  EXPECT_GE(rep["layers"]["area_coverage"].as<double>(), 0.95);
}

// At a fine grading no sizing shell fits inside the farfield, so there is no cut there: the whole
// fill is seeded out to where the shells would stop, and tetrahedralized unrefined (in parts cut
// by planes, each unrefined).
TEST(SlenderWall, WithNoShellTheWholeFillIsSeeded) {
  const std::string dir = testing::temp_dir("slender_wall_whole");
  const std::string obj = slender_aerofoil(dir + "/naca.obj", 150);
  YAML::Node rep =
      testing::mesh_and_check(obj, dir + "/m.msh", true, "--set tetgen_fill.grading=0.05");
  ASSERT_TRUE(rep.IsMap());
  const YAML::Node fill = rep["fill"];
  EXPECT_EQ(fill["shell_points"].as<long>(), 0);
  EXPECT_EQ(fill["cut_distance"].IsDefined(), false) << "no cut at a shell";
  EXPECT_GT(fill["inner_seeds"].as<long>(), 1000);
  for (const auto& p : fill["tetgen_parts_new_points"]) EXPECT_EQ(p.as<long>(), 0) << "not refined";
  EXPECT_EQ(fill["switches"].as<std::string>().find('q'), std::string::npos);
}

TEST(SlenderWall, AnIsotropicWallIsRefinedAsBefore) {
  const std::string stl = testing::shared_dir() + "/geometry/catalog/08_sphere.stl";
  ASSERT_TRUE(testing::file_exists(stl));
  const std::string dir = testing::temp_dir("slender_wall_sphere");
  YAML::Node rep = testing::mesh_and_check(stl, dir + "/m.msh", true);
  ASSERT_TRUE(rep.IsMap());
  EXPECT_EQ(rep["fill"]["unrefinable_share"].as<double>(), 0);
  EXPECT_EQ(rep["fill"]["inner_seeds"].as<long>(), 0);
  EXPECT_GT(rep["fill"]["tetgen_parts_new_points"][0].as<long>(), 0) << "the inner part refined";
}

}  // namespace prismesh
