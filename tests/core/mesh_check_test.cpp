// prismesh tests — the validator fails on each kind of broken mesh.
#include "core/mesh_check.h"

#include <gtest/gtest.h>

#include "tests/fixtures/volume_fixture.h"

namespace prismesh {

namespace {
bool has(const CheckResult& r, const std::string& s) {
  for (const auto& f : r.failures)
    if (f.find(s) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(MeshCheck, ValidMeshPasses) {
  VolumeMesh m = testing::two_prism_cube();
  CheckResult r = check_mesh(m);
  EXPECT_TRUE(r.ok) << (r.failures.empty() ? "" : r.failures[0]);
  EXPECT_NEAR(r.cell_volume, 1.0, 1e-14);
  EXPECT_NEAR(r.boundary_volume, 1.0, 1e-14);
  EXPECT_EQ(r.interior_faces, 1u);
  EXPECT_EQ(r.exposed_faces, 4u + 4u);  // 2+2 triangles, 4 quads
}

TEST(MeshCheck, InvertedCellFails) {
  VolumeMesh m = testing::two_prism_cube();
  std::swap(m.prisms[0][1], m.prisms[0][2]);
  std::swap(m.prisms[0][4], m.prisms[0][5]);
  CheckResult r = check_mesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r, "prism 0 has a non-positive corner volume"));
}

TEST(MeshCheck, FoldedCornerFails) {
  VolumeMesh m = testing::two_prism_cube();
  m.points[4] = Vec3(0.9, 0.9, 0.05);  // top corner pulled below the others: one bad corner
  EXPECT_FALSE(check_mesh(m).ok);
}

TEST(MeshCheck, MissingBoundaryFaceFails) {
  VolumeMesh m = testing::two_prism_cube();
  m.tris.pop_back();
  m.tri_tags.pop_back();
  CheckResult r = check_mesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r, "is not a listed boundary face"));
}

TEST(MeshCheck, BoundaryFaceWoundWrongFails) {
  VolumeMesh m = testing::two_prism_cube();
  std::swap(m.tris[0][1], m.tris[0][2]);
  EXPECT_TRUE(has(check_mesh(m), "is not wound into the domain"));
}

TEST(MeshCheck, QuadAgainstTwoTrianglesFails) {
  VolumeMesh m = testing::hex_against_triangles();
  CheckResult r = check_mesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r, "faces two triangles (non-conformal interface)"));
}

TEST(MeshCheck, OverlappingCellsFail) {
  VolumeMesh m = testing::two_prism_cube();
  m.prisms.push_back(m.prisms[0]);  // same cell twice: faces used three times
  m.info[static_cast<int>(CellType::prism)].push_back({});
  EXPECT_FALSE(check_mesh(m).ok);
}

TEST(MeshCheck, SurfaceComparison) {
  VolumeMesh m = testing::two_prism_cube();
  std::vector<std::array<Vec3, 3>> wall;
  for (const auto& t : m.tris) wall.push_back({m.points[t[0]], m.points[t[1]], m.points[t[2]]});
  CheckOptions opt;
  opt.surface = &wall;
  CheckResult r = check_mesh(m, opt);
  EXPECT_FALSE(r.ok);  // the wall tag also has quads, which the input has not
  EXPECT_TRUE(has(r, "wall has a quad face"));
  wall.pop_back();
  EXPECT_TRUE(has(check_mesh(m, opt), "wall faces differ from the input surface"));
}

}  // namespace prismesh
