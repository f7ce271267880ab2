// prismesh — the wall from one or several surface files, and the types of its patches
// (read_surface.input, read_surface.patches: issue 19, item 2).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/io/surface_file.h"
#include "core/symmetry_plane.h"

namespace prismesh {

// The files' triangles in order as one surface, each file's patches after the ones before,
// every triangle keeping its file and line for messages.
RawSurface read_surface_files(const std::vector<std::string>& paths);

struct PatchType {
  std::string name, type, where;  // type: wall or symmetry
};

// Drops the triangles of the patches typed symmetry, which must lie on one axis plane (a
// triangulated symmetry plane closing a half model), and renumbers the patches left. Returns
// that plane (its side unset), or nullopt when no patch is typed symmetry. Refuses a patch name
// the input does not have, naming those it has.
std::optional<SymmetryPlane> drop_symmetry_patches(RawSurface& raw,
                                                   const std::vector<PatchType>& types, double tol);

}  // namespace prismesh
