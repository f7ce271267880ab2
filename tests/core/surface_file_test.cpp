// prismesh tests — the surface readers: STL (ASCII with several solids, binary), OBJ with
// groups, OFF, PLY (ASCII and binary) give the same triangles; patch names are kept.
#include "core/io/surface_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/errors.h"
#include "core/shapes/shapes.h"

namespace prismesh {
namespace {

const Triangulation& body() {
  static const Triangulation t = make_shape("sphere", {{"spacing", 0.2}});
  return t;
}

std::string path(const std::string& name) { return ::testing::TempDir() + "/" + name; }

void expect_same(const RawSurface& r) {
  const Triangulation& t = body();
  ASSERT_EQ(r.tris.size(), t.tris.size()) << r.path;
  for (size_t i = 0; i < t.tris.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((r.points[r.tris[i][k]] - t.points[t.tris[i][k]]).norm(), 1e-6) << r.path;
}

}  // namespace

TEST(SurfaceFile, StlBinaryAndAsciiWithSolids) {
  write_stl_binary(path("b.stl"), body().points, body().tris);
  const RawSurface b = read_surface_file(path("b.stl"));
  expect_same(b);
  EXPECT_EQ(b.where(5), path("b.stl") + " (triangle record 5)");
  write_stl_ascii(path("a.stl"), body().points, body().tris, "hull");
  RawSurface a = read_surface_file(path("a.stl"));
  expect_same(a);
  EXPECT_EQ(a.where(1), path("a.stl") + ":9");  // "solid", then 7 lines per facet
  EXPECT_EQ(a.patch_names, std::vector<std::string>{"hull"});
  // Two solids: two patches.
  std::string text;
  {
    std::ifstream in(path("a.stl"));
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string second = text;
  second.replace(second.find("solid hull"), 10, "solid fin");
  std::ofstream(path("two.stl")) << text << second;
  RawSurface two = read_surface_file(path("two.stl"));
  EXPECT_EQ(two.patch_names, (std::vector<std::string>{"hull", "fin"}));
  EXPECT_EQ(two.tris.size(), 2 * body().tris.size());
  EXPECT_EQ(two.patch.back(), 1);
}

TEST(SurfaceFile, ObjWithGroupsOffAndPly) {
  const Triangulation& t = body();
  {
    std::ofstream o(path("s.obj"));
    o.precision(17);
    for (const auto& p : t.points) o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    o << "g upper\n";
    for (size_t i = 0; i < t.tris.size(); ++i) {
      if (i == t.tris.size() / 2) o << "g lower\n";
      o << "f " << t.tris[i][0] + 1 << "/1 " << t.tris[i][1] + 1 << " "
        << -(static_cast<long>(t.points.size()) - t.tris[i][2]) << "\n";
    }
  }
  RawSurface obj = read_surface_file(path("s.obj"));
  expect_same(obj);
  EXPECT_EQ(obj.patch_names, (std::vector<std::string>{"upper", "lower"}));
  {
    std::ofstream o(path("s.off"));
    o.precision(17);
    o << "OFF\n" << t.points.size() << " " << t.tris.size() << " 0\n";
    for (const auto& p : t.points) o << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (const auto& f : t.tris) o << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  }
  // OFF counts faces, not lines: a triangle is named by its face.
  const RawSurface off = read_surface_file(path("s.off"));
  expect_same(off);
  EXPECT_EQ(off.where(3), path("s.off") + " (face 3)");
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    std::ofstream o(path("s.ply"), std::ios::binary);
    o << "ply\nformat " << format << " 1.0\nelement vertex " << t.points.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << t.tris.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    const bool big = std::strcmp(format, "binary_big_endian") == 0;
    auto put = [&](const void* v, int n) {
      char b[8];
      std::memcpy(b, v, n);
      if (big) std::reverse(b, b + n);
      o.write(b, n);
    };
    o.precision(17);
    for (const auto& p : t.points)
      for (int d = 0; d < 3; ++d) {
        if (std::strcmp(format, "ascii") == 0)
          o << p[d] << (d == 2 ? "\n" : " ");
        else
          put(&p[d], 8);
      }
    for (const auto& f : t.tris) {
      if (std::strcmp(format, "ascii") == 0) {
        o << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
      } else {
        const unsigned char n = 3;
        put(&n, 1);
        for (int k = 0; k < 3; ++k) put(&f[k], 4);
      }
    }
    o.close();
    const RawSurface ply = read_surface_file(path("s.ply"));
    expect_same(ply);
    EXPECT_EQ(ply.where(3), path("s.ply") + " (face 3)");
  }
}

TEST(SurfaceFile, UnknownExtensionAndMalformedText) {
  std::ofstream(path("s.xyz")) << "1 2 3\n";
  EXPECT_THROW(read_surface_file(path("s.xyz")), InputError);
  std::ofstream(path("bad.obj")) << "v 1 2\n";
  try {
    read_surface_file(path("bad.obj"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj:1: malformed OBJ vertex"), std::string::npos);
  }
}

// A regular file is read in one piece, a pipe as a stream; a directory is named as one.
TEST(SurfaceFile, DirectoryIsNamedAndPipeIsRead) {
  std::filesystem::create_directories(path("dir.stl"));
  try {
    read_surface_file(path("dir.stl"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  const std::string pipe = path("pipe.stl");
  std::filesystem::remove(pipe);
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  write_stl_ascii(path("plain.stl"), body().points, body().tris, "wall");
  std::thread feed([&] {
    std::ifstream from(path("plain.stl"), std::ios::binary);
    std::ofstream(pipe, std::ios::binary) << from.rdbuf();
  });
  const RawSurface r = read_surface_file(pipe);
  feed.join();
  expect_same(r);
}

namespace {

std::string read_error(const std::string& name, const std::string& data) {
  { std::ofstream(path(name), std::ios::binary) << data; }
  try {
    read_surface_file(path(name));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string ply_head(const std::string& format, const std::string& vertex_count,
                     const std::string& index_type) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + vertex_count +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
         "property list uchar " +
         index_type + " vertex_indices\nend_header\n";
}

}  // namespace

// Every integer of a file is read as an integer and range-checked: a NaN face index compared as
// a double passed `v < 0 || v >= nv` and crashed (SIGSEGV), in ASCII and binary PLY alike.
TEST(SurfaceFile, PlyIndicesAreIntegersInRange) {
  const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(read_error("nan.ply", ply_head("ascii", "3", "float") + verts + "3 0 1 nan\n"),
            path("nan.ply") + ":13: PLY face 0 vertex_indices must be an integer, got 'nan'");
  EXPECT_EQ(read_error("frac.ply", ply_head("ascii", "3", "int") + verts + "3 0 1 1.5\n"),
            path("frac.ply") + ":13: PLY face 0 vertex_indices must be an integer, got '1.5'");
  std::string bin = ply_head("binary_little_endian", "3", "float");
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bin.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  const float face[3] = {0, 1, std::nanf("")};
  bin += '\3';
  bin.append(reinterpret_cast<const char*>(face), sizeof face);
  EXPECT_NE(
      read_error("nan_bin.ply", bin).find("PLY face 0 vertex_indices must be an integer, got nan"),
      std::string::npos);
  EXPECT_EQ(
      read_error("range.ply", ply_head("ascii", "3", "int") + verts + "3 0 1 3\n"),
      path("range.ply") + ":13: PLY face 0: vertex index 3 out of range (3 vertices before it)");
  for (const char* count : {"4e9", "abc", "-5", "4294967296"})
    EXPECT_EQ(read_error("count.ply", ply_head("ascii", count, "int") + verts),
              path("count.ply") + ":3: PLY element 'vertex' count '" + count +
                  "' is not a count (an integer from 0 to 2147483647)")
        << count;
  // A header claiming more than the body holds is refused before anything is allocated.
  EXPECT_EQ(read_error("big.ply", ply_head("binary_little_endian", "50000000", "int")),
            path("big.ply") +
                ":3: PLY element 'vertex' of 50000000 items needs at least "
                "600000000 bytes of data up to its end, the body has 0: truncated or "
                "corrupt");
}

TEST(SurfaceFile, ControlBytesAndCountsInTextFormats) {
  write_stl_ascii(path("ctl.stl"), body().points, body().tris, "hull");
  std::string stl;
  {
    std::ifstream in(path("ctl.stl"), std::ios::binary);
    stl.assign(std::istreambuf_iterator<char>(in), {});
  }
  stl[stl.find("vertex") + 8] = '\x07';
  EXPECT_EQ(read_error("ctl.stl", stl),
            path("ctl.stl") +
                ":4: control byte \\x07 in ASCII STL (a binary STL is 84 + 50 n "
                "bytes long)");
  EXPECT_EQ(read_error("nan.off", "OFF\nnan 1 0\n"),
            path("nan.off") + ":2: OFF vertex count must be an integer, got 'nan'");
  EXPECT_EQ(read_error("big.off", "OFF\n50000000 1 0\n"),
            path("big.off") +
                ":2: OFF vertex count 50000000 needs at least 150000000 bytes, the "
                "file has 1 left: truncated or corrupt");
  EXPECT_EQ(read_error("idx.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n"),
            path("idx.obj") + ":4: bad OBJ face index '99999999999999999999'");
  // Control bytes stay in the message as they are here; main prints them escaped.
  EXPECT_EQ(read_error("ctl.obj", std::string("v 0 0 0\n\x01\x02 x\n")),
            path("ctl.obj") + ":2: unexpected '\\x01\\x02' in OBJ");
}

// A concave polygon is cut into ears whatever corner it starts at (a fan from its first corner
// folded onto itself); one that crosses itself is refused.
TEST(SurfaceFile, ConcavePolygonsAreCutNotFolded) {
  const std::string v = "v 2 0 0\nv 1 0.5 0\nv 1 2 0\nv 0 0 0\n";
  std::ofstream(path("concave.obj")) << v << "f 1 2 3 4\n";
  const RawSurface r = read_surface_file(path("concave.obj"));
  ASSERT_EQ(r.tris.size(), 2u);
  for (const auto& t : r.tris)
    EXPECT_GT(triangle_normal(r.points[t[0]], r.points[t[1]], r.points[t[2]]).z(), 0);
  EXPECT_EQ(r.where(1), path("concave.obj") + ":5");
  std::string star;
  for (int k = 0; k < 5; ++k)
    star += "v " + std::to_string(std::cos(4 * M_PI * k / 5)) + " " +
            std::to_string(std::sin(4 * M_PI * k / 5)) + " 0\n";
  EXPECT_EQ(read_error("star.obj", star + "f 1 2 3 4 5\n"),
            path("star.obj") +
                ":6: polygon face of 5 corners crosses itself (cannot be cut into "
                "triangles)");
}

// Patch names are found by hash: 100,000 groups read in linear time (41 s when each name was
// searched for in a list).
TEST(SurfaceFile, ManyGroupsAndSolids) {
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n", stl;
  for (int g = 0; g < 100000; ++g) {
    obj += "g part" + std::to_string(g) + "\nf 1 2 3\n";
    stl += "solid s" + std::to_string(g) +
           "\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
           "endloop\nendfacet\nendsolid\n";
  }
  std::ofstream(path("groups.obj")) << obj;
  std::ofstream(path("solids.stl")) << stl;
  EXPECT_EQ(read_surface_file(path("groups.obj")).patch_names.size(), 100000u);
  EXPECT_EQ(read_surface_file(path("solids.stl")).patch_names.size(), 100000u);
}

}  // namespace prismesh

namespace prismesh {

// Patch names are kept whole (issue 19): an STL solid's and an OBJ group's name is the rest of
// its line, spaces inside kept and the ends trimmed, quotes and slashes made '_'; a binary STL's
// header names its solid when it reads "solid NAME", and nothing else in it does.
TEST(SurfaceFile, PatchNamesAreKeptWhole) {
  write_stl_ascii(path("spaced.stl"), body().points, body().tris, "left wing  tip \"2\"/a ");
  EXPECT_EQ(read_surface_file(path("spaced.stl")).patch_names,
            std::vector<std::string>{"left wing  tip _2__a"});
  {
    std::ofstream o(path("spaced.obj"));
    for (const auto& p : body().points) o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    o << "g\tmain flap \n";
    for (const auto& t : body().tris)
      o << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  EXPECT_EQ(read_surface_file(path("spaced.obj")).patch_names,
            std::vector<std::string>{"main flap"});
  auto header = [&](const std::string& h) {
    write_stl_binary(path("h.stl"), body().points, body().tris);
    std::fstream f(path("h.stl"), std::ios::in | std::ios::out | std::ios::binary);
    std::string head(80, '\0');
    head.replace(0, h.size(), h);
    f.write(head.data(), 80);
    f.close();
    return read_surface_file(path("h.stl")).patch_names;
  };
  EXPECT_EQ(header("solid fuselage main"), std::vector<std::string>{"fuselage main"});
  EXPECT_EQ(header("SOLID nacelle"), std::vector<std::string>{"nacelle"});
  EXPECT_EQ(header("Exported by SomeCAD 3.1"), std::vector<std::string>{"wall"});
  EXPECT_EQ(header("solid \x01\x02"), std::vector<std::string>{"wall"});
  EXPECT_EQ(header("solid "), std::vector<std::string>{"wall"});
}

}  // namespace prismesh
