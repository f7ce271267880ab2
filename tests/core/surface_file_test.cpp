// prismesh tests — the surface readers: STL (ASCII with several solids, binary), OBJ with
// groups, OFF, PLY (ASCII and binary) give the same triangles; patch names are kept.
#include "core/io/surface_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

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

}  // namespace prismesh
