// prismesh tests — the .su2 writer: read back with a reader written here from SU2's format
// description (VTK type ids, VTK node order), every cell's volume is positive by VTK's own face
// lists (the convention SU2 computes volumes by), the counts and the markers' faces match the
// mesh, and marker names are whole words.
#include "core/io/su2_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.h"
#include "core/geometry/intersect.h"
#include "core/io/mesh_file.h"
#include "core/mesh_check.h"
#include "tests/fixtures/volume_fixture.h"

namespace prismesh {
namespace {

struct Su2 {
  std::vector<std::pair<int, std::vector<int>>> cells;  // VTK type, nodes
  std::vector<Vec3> points;
  std::map<std::string, std::vector<std::vector<int>>> markers;
};

Su2 read_su2(const std::string& path) {
  std::ifstream in(path);
  Su2 s;
  std::string line, key;
  auto count = [&](const std::string& want) {
    std::getline(in, line);
    while (!line.empty() && line[0] == '%') std::getline(in, line);
    EXPECT_EQ(line.rfind(want, 0), 0u) << line;
    return std::stol(line.substr(want.size()));
  };
  EXPECT_EQ(count("NDIME="), 3);
  const std::map<int, int> nodes = {{5, 3}, {9, 4}, {10, 4}, {12, 8}, {13, 6}, {14, 5}};
  auto element = [&]() {
    std::getline(in, line);
    std::istringstream l(line);
    int type = 0;
    l >> type;
    std::vector<int> v(nodes.at(type));
    for (int& x : v) l >> x;
    return std::pair<int, std::vector<int>>(type, v);
  };
  for (long n = count("NELEM="); n > 0; --n) s.cells.push_back(element());
  for (long n = count("NPOIN="); n > 0; --n) {
    std::getline(in, line);
    std::istringstream l(line);
    Vec3 p;
    l >> p.x() >> p.y() >> p.z();
    s.points.push_back(p);
  }
  for (long k = count("NMARK="); k > 0; --k) {
    std::getline(in, line);
    EXPECT_EQ(line.rfind("MARKER_TAG= ", 0), 0u);
    const std::string tag = line.substr(12);
    for (long n = count("MARKER_ELEMS="); n > 0; --n) s.markers[tag].push_back(element().second);
  }
  return s;
}

// VTK's faces of each cell type, each wound outward (VTK's documentation of vtkTetra,
// vtkPyramid, vtkWedge, vtkHexahedron: tet 012 seen from 3 counter-clockwise, pyramid base
// 0123 toward the apex, wedge 012 pointing away from 345, hex 0123 toward 4567).
const std::map<int, std::vector<std::vector<int>>>& vtk_outward_faces() {
  static const std::map<int, std::vector<std::vector<int>>> f = {
      {10, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}}},
      {14, {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}},
      {13, {{0, 1, 2}, {3, 5, 4}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}}},
      {12, {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}}};
  return f;
}

// The divergence theorem over the faces as VTK winds them (quads fanned from their centroid).
double vtk_volume(const Su2& s, int type, const std::vector<int>& v) {
  double vol = 0;
  for (const auto& face : vtk_outward_faces().at(type)) {
    Vec3 c = Vec3::Zero();
    for (int k : face) c += s.points[v[k]] / face.size();
    for (size_t k = 0; k < face.size(); ++k) {
      const Vec3& a = s.points[v[face[k]]];
      const Vec3& b = s.points[v[face[(k + 1) % face.size()]]];
      vol += c.dot(a.cross(b)) / 6;
    }
  }
  return vol;
}

TEST(Su2File, EveryCellPositiveByVtksFacesAndMarkersComplete) {
  const VolumeMesh m = testing::every_cell_type();
  ASSERT_TRUE(check_cells(m).ok);
  const std::string path = ::testing::TempDir() + "/every_type.su2";
  write_mesh(m, path);
  const Su2 s = read_su2(path);
  ASSERT_EQ(s.cells.size(), m.cell_count());
  ASSERT_EQ(s.points.size(), m.points.size());
  std::map<int, int> by_type;
  double total = 0;
  for (const auto& [type, v] : s.cells) {
    const double vol = vtk_volume(s, type, v);
    EXPECT_GT(vol, 0) << "VTK type " << type;
    total += vol;
    ++by_type[type];
  }
  EXPECT_EQ(by_type[10], static_cast<int>(m.tets.size()));
  EXPECT_EQ(by_type[13], 2);
  EXPECT_EQ(by_type[12], 1);
  EXPECT_EQ(by_type[14], 1);
  EXPECT_NEAR(total, check_mesh(m).cell_volume, 1e-12);
  ASSERT_EQ(s.markers.size(), 1u);
  EXPECT_EQ(s.markers.begin()->first, "body_with_spaces");
  EXPECT_EQ(s.markers.begin()->second.size(), m.tris.size() + m.quads.size());
  // .su2 is written, not read: prismesh check names the formats it reads.
  EXPECT_THROW(read_mesh(path), InputError);
}

// A line longer than the writer's buffer steps (a 300-character patch name) is written whole.
TEST(Su2File, ALongPatchNameIsWrittenWhole) {
  VolumeMesh m = testing::every_cell_type();
  const std::string name(300, 'p');
  m.tags = {{1, name, BoundaryKind::wall}};
  const std::string path = ::testing::TempDir() + "/long_name.su2";
  write_mesh(m, path);
  const Su2 s = read_su2(path);
  ASSERT_EQ(s.markers.size(), 1u);
  EXPECT_EQ(s.markers.begin()->first, name);
  EXPECT_EQ(s.cells.size(), m.cell_count());
}

}  // namespace
}  // namespace prismesh
