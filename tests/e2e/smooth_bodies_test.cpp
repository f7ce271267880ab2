// prismesh tests — end to end on smooth bodies with the default pipeline (foundation
// acceptance): valid by `prismesh check` and by the independent meshcheck, N prisms per wall
// triangle, first-layer height h1, inviscid tets graded from the envelope to the farfield.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "core/io/mesh_file.h"
#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

using testing::run_command;

struct Body {
  std::string name;
  std::string shape;  // shape generator arguments, or empty for `surface`
  std::string surface;
};

void PrintTo(const Body& b, std::ostream* os) { *os << b.name; }

std::string surface_for(const Body& b, const std::string& dir) {
  if (b.shape.empty()) return b.surface;
  const std::string stl = dir + "/" + b.name + ".stl";
  testing::Run g = run_command(testing::prismesh_bin() + " shape " + b.shape + " --output " + stl);
  EXPECT_EQ(g.exit_code, 0) << g.err;
  return stl;
}

class SmoothBody : public ::testing::TestWithParam<Body> {};

TEST_P(SmoothBody, DefaultPipelineGivesValidLayeredGradedMesh) {
  const Body& b = GetParam();
  const std::string dir = testing::temp_dir(b.name);
  const std::string stl = surface_for(b, dir);
  const std::string mesh = dir + "/" + b.name + ".lb8.ugrid", report = dir + "/report.json";
  testing::Run r = run_command(testing::prismesh_bin() + " run " + testing::source_dir() +
                               "/pipelines/default.yaml --input " + stl + " --output " + mesh +
                               " --report " + report);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  testing::Run own = run_command(testing::prismesh_bin() + " check " + mesh + " --surface " + stl);
  EXPECT_EQ(own.exit_code, 0) << own.out;
  if (!testing::meshcheck_bin().empty()) {
    testing::Run mc = run_command(testing::meshcheck_bin() + " --surface " + stl + " " + mesh);
    EXPECT_EQ(mc.exit_code, 0) << mc.out;
    EXPECT_NE(mc.out.find("RESULT: PASS"), std::string::npos);
  }

  YAML::Node rep = YAML::LoadFile(report);
  const long wall = rep["surface"]["triangles"].as<long>();
  const long nwall_vertices = rep["surface"]["vertices"].as<long>();
  const int N = rep["layers"]["N"].as<int>();
  const double h1 = rep["layers"]["h1"].as<double>();
  EXPECT_EQ(rep["counts"]["prisms"].as<long>(), N * wall);
  EXPECT_EQ(rep["layers"]["coverage"].as<double>(), 1.0);
  EXPECT_GE(N, 5);
  // The default pipeline starts TetGen before the collision stage; a smooth body leaves the
  // envelope as it was, so that start is the fill.
  EXPECT_TRUE(rep["fill"]["started_ahead"].as<bool>());
  EXPECT_NE(r.err.find("(started ahead)"), std::string::npos) << r.err;
  EXPECT_GT(rep["fill"]["worker_peak_mb"].as<double>(), 0.0);

  VolumeMesh m = read_mesh(mesh);
  EXPECT_EQ(static_cast<long>(m.prisms.size()), N * wall);
  long first_layer = 0;
  double worst = 0;
  for (const auto& p : m.prisms) {
    if (p[0] >= nwall_vertices || p[1] >= nwall_vertices || p[2] >= nwall_vertices) continue;
    ++first_layer;
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs((m.points[p[k + 3]] - m.points[p[k]]).norm() - h1) / h1);
  }
  EXPECT_EQ(first_layer, wall);
  EXPECT_LT(worst, 1e-9) << "first-layer height differs from h1";

  // Grading: median tet edge length rises with distance from the body, by quartiles.
  Vec3 lo = m.points[0], hi = m.points[0];
  for (long v = 0; v < nwall_vertices; ++v)
    lo = lo.cwiseMin(m.points[v]), hi = hi.cwiseMax(m.points[v]);
  const Vec3 centre = 0.5 * (lo + hi);
  std::vector<std::pair<double, double>> dist_len;
  for (const auto& t : m.tets) {
    Vec3 c = Vec3::Zero();
    double len = 0;
    for (int i = 0; i < 4; ++i) {
      c += m.points[t[i]] / 4;
      for (int j = i + 1; j < 4; ++j) len += (m.points[t[i]] - m.points[t[j]]).norm() / 6;
    }
    dist_len.push_back({(c - centre).norm(), len});
  }
  ASSERT_GT(dist_len.size(), 1000u);
  std::sort(dist_len.begin(), dist_len.end());
  std::vector<double> medians;
  const size_t q = dist_len.size() / 4;
  for (int k = 0; k < 4; ++k) {
    std::vector<double> l;
    for (size_t i = k * q; i < (k + 1) * q; ++i) l.push_back(dist_len[i].second);
    std::nth_element(l.begin(), l.begin() + l.size() / 2, l.end());
    medians.push_back(l[l.size() / 2]);
  }
  for (int k = 1; k < 4; ++k) EXPECT_GT(medians[k], medians[k - 1]) << "quartile " << k;
  EXPECT_GT(medians[3], 5 * medians[0]);
}

std::string catalog(const std::string& name) {
  return testing::shared_dir() + "/geometry/catalog/" + name;
}

INSTANTIATE_TEST_SUITE_P(
    Foundation, SmoothBody,
    ::testing::Values(Body{"sphere", "sphere radius=0.5 spacing=0.04", ""},
                      Body{"ellipsoid", "ellipsoid a=1.5 b=0.5 spacing=0.05", ""},
                      Body{"torus", "torus R=1 r=0.3 spacing=0.05", ""},
                      Body{"capsule", "capsule radius=0.5 length=2 spacing=0.06", ""},
                      Body{"catalog_08_sphere", "", catalog("08_sphere.stl")}),
    [](const auto& info) { return info.param.name; });

// Runs on 1 and on 2 threads, and with malloc off huge pages (the user's GLIBC_TUNABLES is
// kept: apps/huge_pages.h): the same bytes in every format.
TEST(Determinism, RunsOnOneAndTwoThreadsGiveIdenticalFiles) {
  const std::string dir = testing::temp_dir("determinism");
  const std::string stl = dir + "/capsule.stl";
  ASSERT_EQ(run_command(testing::prismesh_bin() + " shape capsule spacing=0.08 --output " + stl)
                .exit_code,
            0);
  for (const char* run : {"a", "b", "c"}) {
    const std::string env = run[0] == 'a' ? "PRISMESH_THREADS=1 "
                            : run[0] == 'b'
                                ? "PRISMESH_THREADS=2 "
                                : "PRISMESH_THREADS=2 GLIBC_TUNABLES=glibc.malloc.hugetlb=0 ";
    testing::Run r =
        run_command(env + testing::prismesh_bin() + " run " + testing::source_dir() +
                    "/pipelines/default.yaml --input " + stl + " --set write.output=[" + dir + "/" +
                    run + ".lb8.ugrid," + dir + "/" + run + ".msh," + dir + "/" + run + ".vtu]");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* ext : {".lb8.ugrid", ".mapbc", ".msh", ".vtu", "_boundary.vtu"}) {
    const std::string a = testing::read_file(dir + "/a" + ext),
                      b = testing::read_file(dir + "/b" + ext),
                      c = testing::read_file(dir + "/c" + ext);
    EXPECT_FALSE(a.empty()) << ext;
    EXPECT_TRUE(a == b) << ext << " differs between 1 and 2 threads";
    EXPECT_TRUE(b == c) << ext << " differs with malloc off huge pages";
  }
  testing::Run c =
      run_command(testing::prismesh_bin() + " check " + dir + "/a.msh --surface " + stl);
  EXPECT_EQ(c.exit_code, 0) << c.out;
}

}  // namespace
}  // namespace prismesh
