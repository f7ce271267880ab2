// prismesh tests — the farfield's shapes end to end (issue 19, item 3): a sphere and a box that
// reaches further downstream, each filled by TetGen to a valid mesh (prismesh check and
// meshcheck) whose farfield patch is the shape's.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/mesh_file.h"
#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

// The farfield patch's points, from the mesh as written.
std::vector<Vec3> farfield_points(const std::string& mesh) {
  const VolumeMesh m = read_mesh(mesh);
  int tag = -1;
  for (const auto& t : m.tags)
    if (t.kind == BoundaryKind::farfield) tag = t.id;
  std::vector<Vec3> p;
  for (size_t i = 0; i < m.tris.size(); ++i)
    if (m.tri_tags[i] == tag)
      for (int v : m.tris[i]) p.push_back(m.points[v]);
  return p;
}

TEST(FarfieldShapes, SphereAndLongBoxMeshValid) {
  const std::string dir = testing::temp_dir("farfield_shapes");
  const std::string body = testing::shared_dir() + "/geometry/catalog/08_sphere.stl";
  const YAML::Node s =
      testing::mesh_and_check(body, dir + "/s.msh", true, "--set farfield.shape=sphere");
  ASSERT_TRUE(s);
  EXPECT_EQ(s["farfield"]["shape"].as<std::string>(), "sphere");
  const double R = s["farfield"]["radius"].as<double>();
  const std::vector<Vec3> sp = farfield_points(dir + "/s.msh");
  ASSERT_FALSE(sp.empty());
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : sp) c += p / sp.size();
  for (const Vec3& p : sp) EXPECT_NEAR((p - c).norm(), R, 1e-6 * R);  // the .msh keeps 17 digits
  const YAML::Node b = testing::mesh_and_check(
      body, dir + "/b.msh", true, "--set farfield.downstream=60 --set farfield.upstream=10");
  ASSERT_TRUE(b);
  const double ref = b["surface"]["reference_length"].as<double>();
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& p : farfield_points(dir + "/b.msh")) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // 10 reference lengths upstream and 60 down along x, D = 20 across (the faceted sphere's own
  // extents agree to 1e-3).
  EXPECT_NEAR((hi - lo).x() - (hi - lo).y(), 30 * ref, 1e-2 * ref);
  EXPECT_NEAR(hi.x() - hi.y(), 40 * ref, 1e-2 * ref);
  EXPECT_NEAR(lo.x() - lo.y(), 10 * ref, 1e-2 * ref);
}

// farfield.split on the sphere: four patches whose FUN3D codes reach the .mapbc and whose
// names reach Gmsh's physical names, and the mesh reads back valid from both.
TEST(FarfieldShapes, SplitPatchesReachTheWriters) {
  const std::string dir = testing::temp_dir("farfield_split");
  const std::string body = testing::shared_dir() + "/geometry/catalog/08_sphere.stl";
  ASSERT_TRUE(testing::mesh_and_check(body, dir + "/s.ugrid", true, "--set farfield.split=true"));
  EXPECT_EQ(testing::read_file(dir + "/s.mapbc"),
            "4\n1 4000 wall\n2 5000 farfield\n3 7011 inlet\n4 7012 outlet\n");
  ASSERT_TRUE(testing::mesh_and_check(body, dir + "/s.msh", true, "--set farfield.split=true"));
  const std::string msh = testing::read_file(dir + "/s.msh");
  for (const char* name : {"2 2 \"farfield\"", "2 3 \"inlet\"", "2 4 \"outlet\""})
    EXPECT_NE(msh.find(name), std::string::npos) << name;
  const VolumeMesh m = read_mesh(dir + "/s.msh");
  ASSERT_EQ(m.tags.size(), 4u);
  EXPECT_EQ(m.tags[2].kind, BoundaryKind::inlet);
  EXPECT_EQ(m.tags[3].kind, BoundaryKind::outlet);
}

}  // namespace
}  // namespace prismesh
