// prismesh tests — the OpenFOAM polyMesh writer, read back with a reader written here from
// OpenFOAM's polyMesh description: internal faces first in upper triangular order (owner below
// neighbour, by owner then neighbour), every face's normal out of its owner (toward its
// neighbour), the boundary's patches covering the faces after the internal ones exactly, and
// every cell closed (its faces' area vectors, out of it, summing to zero).
#include "core/io/foam_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/face_index.h"
#include "core/io/mesh_file.h"
#include "tests/fixtures/volume_fixture.h"

namespace prismesh {
namespace {

// The text between a file's FoamFile header and its end: the count, then "(" ... ")".
std::string body(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  const std::string t = s.str();
  const size_t h = t.find("}\n");
  EXPECT_NE(h, std::string::npos) << path;
  return t.substr(h + 2);
}

std::vector<long> labels(const std::string& path) {
  std::istringstream in(body(path));
  size_t n = 0;
  char c;
  in >> n >> c;
  std::vector<long> v(n);
  for (long& x : v) in >> x;
  return v;
}

std::vector<std::vector<int>> face_list(const std::string& path) {
  std::string t = body(path);
  for (char& c : t)
    if (c == '(' || c == ')') c = ' ';
  std::istringstream in(t);
  size_t n = 0;
  in >> n;
  std::vector<std::vector<int>> f(n);
  for (auto& face : f) {
    int k = 0;
    in >> k;
    face.resize(k);
    for (int& x : face) in >> x;
  }
  return f;
}

Vec3 area(const VolumeMesh& m, const std::vector<int>& f) {
  Vec3 a = Vec3::Zero();
  for (size_t k = 0; k < f.size(); ++k) a += m.points[f[k]].cross(m.points[f[(k + 1) % f.size()]]);
  return a / 2;
}

TEST(PolyMesh, UpperTriangularOutOfTheOwnerAndClosedCells) {
  const VolumeMesh m = testing::every_cell_type();
  const std::string dir = ::testing::TempDir() + "/case/constant/polyMesh";
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  ASSERT_EQ(mesh_format(dir + "/"), MeshFormat::foam);
  write_mesh(m, dir);
  const auto faces = face_list(dir + "/faces");
  const auto owner = labels(dir + "/owner"), neighbour = labels(dir + "/neighbour");
  ASSERT_EQ(owner.size(), faces.size());
  ASSERT_LT(neighbour.size(), faces.size());
  const long cells = static_cast<long>(m.cell_count());
  std::vector<Vec3> centre(cells, Vec3::Zero()), closure(cells, Vec3::Zero());
  for (long c = 0; c < cells; ++c) {
    const auto [t, i] = cell_of(m, c);
    const int* v = m.cell(t, i);
    for (int k = 0; k < cell_nodes(t); ++k) centre[c] += m.points[v[k]] / cell_nodes(t);
  }
  for (size_t i = 0; i < faces.size(); ++i) {
    const Vec3 a = area(m, faces[i]);
    Vec3 mid = Vec3::Zero();
    for (int v : faces[i]) mid += m.points[v] / faces[i].size();
    EXPECT_GT(a.dot(mid - centre[owner[i]]), 0) << "face " << i << " points into its owner";
    closure[owner[i]] += a;
    if (i < neighbour.size()) {
      EXPECT_LT(owner[i], neighbour[i]);
      if (i > 0) {
        EXPECT_TRUE(owner[i - 1] < owner[i] ||
                    (owner[i - 1] == owner[i] && neighbour[i - 1] < neighbour[i]))
            << "face " << i << " breaks the upper triangular order";
      }
      closure[neighbour[i]] -= a;
    }
  }
  for (long c = 0; c < cells; ++c) EXPECT_LT(closure[c].norm(), 1e-12) << "cell " << c;
  // One patch, named as a word, covering every face after the internal ones.
  const std::string b = body(dir + "/boundary");
  EXPECT_NE(b.find("body_with_spaces\n    {\n        type            wall;"), std::string::npos)
      << b;
  EXPECT_NE(b.find("nFaces          " + std::to_string(faces.size() - neighbour.size()) + ";"),
            std::string::npos);
  EXPECT_NE(b.find("startFace       " + std::to_string(neighbour.size()) + ";"), std::string::npos);
}

}  // namespace
}  // namespace prismesh
