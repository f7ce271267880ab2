// prismesh tests — OpenFOAM's quality figures (core/mesh_quality.h) on two hexes whose values
// follow by hand: a unit cube A and beside it, sharing its x = 1 face, the cube sheared by 1 in y
// along x (B, a parallelepiped of volume 1). The centres are the centroids, (0.5, 0.5, 0.5) and
// (1.5, 1, 0.5), so the shared face's non-orthogonality is atan(0.5) (its skewness: the line's
// offset at the face, 0.25, over the face's half width that way, 0.5). The worst skewness is
// B's far end x = 2, a boundary face against a mirror cell: its centre (2, 1.5, 0.5) is 0.5 off
// the normal through B's centre, over its half width 0.5: 1. B's faces project 4, 2, 2 on x, y,
// z: aspect ratio 2.
#include "core/mesh_quality.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh_check.h"
#include "tests/fixtures/volume_fixture.h"

namespace prismesh {
namespace {

VolumeMesh cube_and_sheared_cube() {
  VolumeMesh m;
  for (int z = 0; z < 2; ++z)
    for (auto xy : {std::array<double, 2>{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 1}, {2, 2}})
      m.points.emplace_back(xy[0], xy[1], z);
  const int a[8] = {0, 1, 2, 3, 6, 7, 8, 9}, b[8] = {1, 4, 5, 2, 7, 10, 11, 8};
  m.add(CellType::hex, a, {1, CellKind::layer, -1});
  m.add(CellType::hex, b, {});
  testing::close_boundary(m, 1);
  m.tags = {{1, "wall", BoundaryKind::wall}};
  return m;
}

TEST(MeshQuality, HandValuesOnACubeBesideASheared) {
  const VolumeMesh m = cube_and_sheared_cube();
  ASSERT_TRUE(check_mesh(m).ok) << check_mesh(m).failures[0];
  const MeshQuality q = mesh_quality(m);
  EXPECT_NEAR(q.all.max_non_orthogonality, std::atan(0.5) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(q.all.mean_non_orthogonality, std::atan(0.5) * 180 / M_PI, 1e-9);  // one face
  EXPECT_NEAR(q.all.max_skewness, 1, 1e-9);
  EXPECT_NE(q.worst_skewness.find("at (2, 1.5, 0.5)"), std::string::npos) << q.worst_skewness;
  EXPECT_NEAR(q.all.max_aspect, 2, 1e-9);
  EXPECT_NEAR(q.all.max_volume_ratio, 1, 1e-9);
  EXPECT_NEAR(q.max_volume_ratio_layer_fill, 1, 1e-9);  // the layer hex against the fill's
  EXPECT_EQ(q.all.non_orthogonal_above_70 + q.all.skewness_above_4 + q.all.aspect_above_1000, 0);
  EXPECT_EQ(q.non_orthogonality_bins[2], 1);  // 26.6 deg: the 20-30 bin
  EXPECT_NE(q.worst_aspect.find("hex (inviscid, layer 0) at (1.5, 1, 0.5)"), std::string::npos)
      << q.worst_aspect;
  // B's corners between its sheared edge (1, 1, 0) and the unit ones: 1 / sqrt(2); A's: 1.
  EXPECT_NEAR(q.all.min_scaled_jacobian, 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(q.by_type[static_cast<int>(CellType::hex)].min_scaled_jacobian, 1 / std::sqrt(2.0),
              1e-12);
  EXPECT_EQ(q.by_type[static_cast<int>(CellType::tet)].min_scaled_jacobian, 1);  // none
  EXPECT_NE(q.worst_scaled_jacobian.find("at (1.5, 1, 0.5)"), std::string::npos)
      << q.worst_scaled_jacobian;
}

// A flat hex (1 x 1 x 0.01): projections 0.02, 0.02, 2, so aspect ratio 100 (the cube-area term
// is 2.04 / 6 / 0.01^(2/3) = 7.3); a skewness of zero on every (boundary) face of a box.
TEST(MeshQuality, AFlatBoxHasAspectHundred) {
  VolumeMesh m;
  for (double z : {0.0, 0.01})
    for (auto xy : {std::array<double, 2>{0, 0}, {1, 0}, {1, 1}, {0, 1}})
      m.points.emplace_back(xy[0], xy[1], z);
  const int h[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  m.add(CellType::hex, h, {});
  testing::close_boundary(m, 1);
  m.tags = {{1, "wall", BoundaryKind::wall}};
  const MeshQuality q = mesh_quality(m);
  EXPECT_NEAR(q.all.max_aspect, 100, 1e-9);
  EXPECT_NEAR(q.all.max_skewness, 0, 1e-12);
  EXPECT_EQ(q.aspect_bins[2], 1);  // 100 to 1000
}

}  // namespace
}  // namespace prismesh
