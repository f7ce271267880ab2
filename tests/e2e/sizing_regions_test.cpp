// prismesh tests — a wake region on the catalog wing (issue 20): the mesh stays valid, and the
// tets behind the trailing edge come out at the wake's sizes where the plain fill leaves them
// up to several times coarser.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/io/mesh_file.h"
#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

// The wing spans y in [0, 3] with its trailing edge at x = 1 (its layers end at x = 1.03); the
// wake of the test starts there at 0.02 and grows 0.05 per unit length.
constexpr const char* wake = "[{wake: {length: 4, size: 0.02, growth: 0.05}}]";
double wake_target(double x) { return 0.02 + 0.05 * (x - 1.03); }

struct Slab {
  double x0, x1;
  size_t tets = 0;
  double median_edge = 0;
};

// The tets whose centroid lies behind the wing, inside its span and thickness, in slabs along x:
// their count and median mean edge length.
std::vector<Slab> wake_slabs(const std::string& mesh) {
  const VolumeMesh m = read_mesh(mesh);
  std::vector<Slab> slabs = {{1.1, 1.5}, {1.5, 2}, {2, 3}, {3, 4}};
  std::vector<std::vector<double>> edges(slabs.size());
  for (const auto& t : m.tets) {
    Vec3 c = Vec3::Zero();
    double e = 0;
    for (int i = 0; i < 4; ++i) {
      c += m.points[t[i]] / 4;
      for (int j = i + 1; j < 4; ++j) e += (m.points[t[i]] - m.points[t[j]]).norm() / 6;
    }
    if (c.y() < 0.2 || c.y() > 2.8 || std::abs(c.z()) > 0.08) continue;
    for (size_t s = 0; s < slabs.size(); ++s)
      if (c.x() > slabs[s].x0 && c.x() < slabs[s].x1) edges[s].push_back(e);
  }
  for (size_t s = 0; s < slabs.size(); ++s) {
    auto& v = edges[s];
    slabs[s].tets = v.size();
    if (v.empty()) continue;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    slabs[s].median_edge = v[v.size() / 2];
  }
  return slabs;
}

TEST(SizingRegions, WakeRefinesTheFillBehindTheWing) {
  const std::string dir = testing::temp_dir("wake_region");
  const std::string wing = testing::shared_dir() + "/geometry/catalog/11_naca0012_wing.stl";
  // In one TetGen call: a cut face through the wake (fill_parts.h) is graded as TetGen's targets
  // interpolate there, finer than TetGen's own refinement leaves a plain wake (README, Limits).
  const YAML::Node plain =
      testing::mesh_and_check(wing, dir + "/plain.msh", true, "--set tetgen_fill.parts=1");
  const YAML::Node waked = testing::mesh_and_check(
      wing, dir + "/wake.msh", true,
      std::string("--set tetgen_fill.parts=1 --set 'tetgen_fill.regions=") + wake + "'");
  ASSERT_TRUE(plain && waked);
  EXPECT_EQ(waked["fill"]["regions"].as<int>(), 1);
  EXPECT_GT(waked["fill"]["region_points"].as<long>(), 1000);
  EXPECT_GT(waked["fill"]["inviscid_tets"].as<long>(), plain["fill"]["inviscid_tets"].as<long>());
  const std::vector<Slab> a = wake_slabs(dir + "/plain.msh"), b = wake_slabs(dir + "/wake.msh");
  for (size_t s = 0; s < a.size(); ++s) {
    const double mid = 0.5 * (b[s].x0 + b[s].x1);
    SCOPED_TRACE("slab x in [" + std::to_string(b[s].x0) + ", " + std::to_string(b[s].x1) + "]");
    // At the wake's size (TetGen's edges run up to about 1.3 times its targets) ...
    EXPECT_LT(b[s].median_edge, 1.5 * wake_target(mid));
    EXPECT_GT(b[s].tets, 3 * a[s].tets);
    // ... where the plain fill is coarser (1.7 times next to the trailing edge's fine layers,
    // three times and more downstream).
    EXPECT_GT(a[s].median_edge, 1.5 * b[s].median_edge);
  }
}

}  // namespace
}  // namespace prismesh
