// prismesh tests — every writer's file reads back to the same mesh (orderings permuted and
// restored), and files are written atomically.
#include "core/io/mesh_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <set>

#include "core/errors.h"
#include "core/mesh_check.h"
#include "tests/fixtures/volume_fixture.h"

namespace prismesh {

namespace {
VolumeMesh sample() {
  VolumeMesh m;
  for (int z = 0; z < 2; ++z)
    for (auto xy : {std::array<int, 2>{0, 0}, {1, 0}, {1, 1}, {0, 1}})
      m.points.emplace_back(xy[0], xy[1], z);
  m.points.emplace_back(0.5, 0.5, 1.6);  // 8: apex over the top face
  m.points.emplace_back(0.5, 0.5, 2.2);  // 9: above the apex
  const int h[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  const int pyr[5] = {4, 5, 6, 7, 8};
  m.add(CellType::hex, h, {1, CellKind::layer, -1});
  m.add(CellType::pyramid, pyr, {2, CellKind::outer_split, -1});
  for (int k = 0; k < 4; ++k) {
    int t[4] = {4 + k, 4 + (k + 1) % 4, 8, 9};
    if (orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0)
      std::swap(t[0], t[1]);
    m.add(CellType::tet, t, {});
  }
  testing::close_boundary(m, 1);
  m.tags = {{1, "body", BoundaryKind::wall}};
  return m;
}
}  // namespace

TEST(MeshFile, SampleIsValid) {
  VolumeMesh m = sample();
  CheckResult r = check_mesh(m);
  ASSERT_TRUE(r.ok) << r.failures[0];
}

TEST(MeshFile, RoundTripEveryReadableFormat) {
  VolumeMesh m = sample();
  const std::string dir = ::testing::TempDir();
  for (const char* ext : {".ugrid", ".lb8.ugrid", ".b8.ugrid", ".msh"}) {
    const std::string path = dir + "/roundtrip" + ext;
    write_mesh(m, path);
    VolumeMesh r = read_mesh(path);
    EXPECT_EQ(r.points, m.points) << ext;
    EXPECT_EQ(r.tets, m.tets) << ext;
    EXPECT_EQ(r.pyramids, m.pyramids) << ext;
    EXPECT_EQ(r.hexes, m.hexes) << ext;
    EXPECT_EQ(r.tris, m.tris) << ext;
    EXPECT_EQ(r.quads, m.quads) << ext;
    EXPECT_EQ(r.tri_tags, m.tri_tags) << ext;
    ASSERT_FALSE(r.tags.empty()) << ext;
    EXPECT_EQ(r.tags[0].name, "body") << ext;
    EXPECT_TRUE(check_mesh(r).ok) << ext;
  }
}

TEST(MeshFile, UgridPyramidIsPermutedOnDisk) {
  VolumeMesh m = sample();
  const std::string path = ::testing::TempDir() + "/pyr.ugrid";
  write_mesh(m, path);
  std::ifstream in(path);
  long h[7];
  for (long& x : h) in >> x;
  double d;
  for (long i = 0; i < 3 * h[0]; ++i) in >> d;
  long skip = 3 * h[1] + 4 * h[2] + h[1] + h[2] + 4 * h[3];
  for (long i = 0; i < skip; ++i) in >> d;
  long u[5];
  for (long& x : u) in >> x;
  // AFLR3 pyramid: base (u0,u1,u4,u3), apex u2 (1-based).
  EXPECT_EQ(u[2], 9);
  EXPECT_EQ(u[0], 5);
  EXPECT_EQ(u[1], 8);
}

TEST(MeshFile, VtuHasCellData) {
  VolumeMesh m = sample();
  const std::string path = ::testing::TempDir() + "/m.vtu";
  write_mesh(m, path);
  std::ifstream in(path, std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  for (const char* name : {"Name=\"layer\"", "Name=\"kind\"", "Name=\"node_class\"",
                           "NumberOfCells=\"6\"", "NumberOfPoints=\"10\""})
    EXPECT_NE(s.find(name), std::string::npos) << name;
}

// Beside NAME.vtu, NAME_boundary.vtu: every boundary face on the points it uses, a patch tag and
// kind per face, so ParaView colours the boundary by patch.
TEST(MeshFile, VtuBoundaryHasEveryFaceByPatch) {
  VolumeMesh m = sample();
  const std::string path = ::testing::TempDir() + "/b.vtu";
  EXPECT_EQ(mesh_files(path),
            (std::vector<std::string>{path, ::testing::TempDir() + "/b_boundary.vtu"}));
  write_mesh(m, path);
  std::ifstream in(::testing::TempDir() + "/b_boundary.vtu", std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  std::set<int> used;
  for (const auto& t : m.tris) used.insert(t.begin(), t.end());
  for (const auto& q : m.quads) used.insert(q.begin(), q.end());
  const std::string counts = "NumberOfPoints=\"" + std::to_string(used.size()) +
                             "\" NumberOfCells=\"" +
                             std::to_string(m.tris.size() + m.quads.size()) + "\"";
  EXPECT_NE(s.find(counts), std::string::npos) << counts;
  for (const char* name : {"Name=\"patch\"", "Name=\"patch_kind\"", "Scalars=\"patch\""})
    EXPECT_NE(s.find(name), std::string::npos) << name;
}

TEST(MeshFile, UnknownFormatAndFailedWriteLeaveNothing) {
  VolumeMesh m = sample();
  EXPECT_THROW(write_mesh(m, ::testing::TempDir() + "/m.foo"), InputError);
  EXPECT_THROW(write_mesh(m, "/nonexistent-dir/m.msh"), InputError);
  EXPECT_NE(access("/nonexistent-dir/m.msh", F_OK), 0);
}

namespace {

std::string read_error(const std::string& name, const std::string& data) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << data;
  try {
    read_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// A header's counts are checked against the file's size before anything is allocated for them
// (a 28-byte .lb8.ugrid claiming 5e7 nodes reached 1.2 GB before "file ends early").
TEST(MeshFile, CountsBeyondTheFileAreRefusedFirst) {
  const std::string dir = ::testing::TempDir() + "/";
  const std::int32_t header[7] = {50000000, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(read_error("big.lb8.ugrid", std::string(reinterpret_cast<const char*>(header), 28)),
            dir +
                "big.lb8.ugrid: UGRID header declares 50000000 nodes, 0 + 0 boundary faces and "
                "0 cells, at least 1200000000 bytes; the file has 0 after it: truncated or "
                "corrupt");
  EXPECT_EQ(read_error("big.ugrid", "50000000 0 0 0 0 0 0\n"),
            dir +
                "big.ugrid: UGRID header declares 50000000 nodes, 0 + 0 boundary faces and 0 "
                "cells, at least 150000000 bytes; the file has 1 after it: truncated or corrupt");
  const std::string head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  EXPECT_EQ(read_error("big.msh", head + "$Nodes\n50000000\n"),
            dir +
                "big.msh:5: node count 50000000 needs at least 400000000 bytes, the file has 1 "
                "left: truncated or corrupt");
  // "internal error: vector::_M_default_append" named no file.
  EXPECT_EQ(read_error("neg.msh", head + "$Nodes\n-1\n"),
            dir + "neg.msh:5: node count -1 is out of range (0 to 2147483647)");
}

TEST(MeshFile, EveryErrorNamesTheFileAndTheRecord) {
  const std::string dir = ::testing::TempDir() + "/";
  EXPECT_EQ(read_error("garbage.msh", "\x7f\x45\x4c\x46 not a mesh"),
            dir + "garbage.msh: not a Gmsh MSH file (it does not begin with $MeshFormat)");
  const std::string head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  EXPECT_EQ(read_error("dup.msh", head + "$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n$Elements\n0\n"
                                         "$EndElements\n"),
            dir + "dup.msh: duplicate node id 1 in $Nodes");
  EXPECT_EQ(read_error("unknown.msh", head + "$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n"
                                             "1 15 2 0 0 7\n$EndElements\n"),
            dir + "unknown.msh:10: element 1 references unknown node 7");
  EXPECT_EQ(read_error("idx.ugrid", "4 0 0 1 0 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 2 3 99\n"),
            dir + "idx.ugrid:6: tet 1: node index 99 out of range (1 to 4)");
  EXPECT_EQ(read_error("nan.ugrid", "1 0 0 0 0 0 0\n0 nan 0\n"),
            dir + "nan.ugrid:2: node 1 has a non-finite coordinate");
}

}  // namespace prismesh
