// prismesh — raw triangulated surface files (STL ASCII/binary, OBJ, OFF, PLY ASCII/binary).
// These readers keep what OpenMesh's readers drop or alter (degenerate triangles, non-manifold
// edges, STL solid and OBJ group names), so read_surface can name every input error; the
// validated surface is then built as an OpenMesh mesh.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/vec.h"

namespace prismesh {

struct RawSurface {
  std::string path;
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> tris;
  std::vector<int> patch;  // per triangle
  std::vector<std::string> patch_names;
  // Per triangle, where it came from: a line (STL ASCII, OBJ), a binary STL triangle record, or
  // a face (OFF, PLY: their faces are counted, not their lines).
  enum class Unit { line, record, face };
  std::vector<long> source;
  Unit unit = Unit::line;
  // A surface read from several files: each triangle's file, an index into `files` and their
  // `units`. Empty for one file (`path`, `unit`).
  std::vector<int> file;
  std::vector<std::string> files;
  std::vector<Unit> units;
  // "path:line", "path (triangle record k)" or "path (face k)" of triangle t, for messages.
  std::string where(size_t t) const;
};

RawSurface read_surface_file(const std::string& path);
void write_stl_binary(const std::string& path, const std::vector<Vec3>& points,
                      const std::vector<std::array<int, 3>>& tris);
void write_stl_ascii(const std::string& path, const std::vector<Vec3>& points,
                     const std::vector<std::array<int, 3>>& tris, const std::string& solid);

}  // namespace prismesh
