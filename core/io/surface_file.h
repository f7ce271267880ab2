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
  std::vector<long> source;  // per triangle: line (text) or record number (binary)
  bool binary = false;
  // "path:line" or "path (triangle record k)" of triangle t, for error messages.
  std::string where(size_t t) const;
};

RawSurface read_surface_file(const std::string& path);
void write_stl_binary(const std::string& path, const std::vector<Vec3>& points,
                      const std::vector<std::array<int, 3>>& tris);
void write_stl_ascii(const std::string& path, const std::vector<Vec3>& points,
                     const std::vector<std::array<int, 3>>& tris, const std::string& solid);

}  // namespace prismesh
