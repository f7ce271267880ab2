// prismesh — the wall from one or several surface files, and the types of its patches
// (read_surface.input, read_surface.patches: issue 19, item 2).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/context.h"
#include "core/io/surface_file.h"
#include "core/symmetry_plane.h"
#include "core/volume_mesh.h"
#include "plugins/read_surface/surface_checks.h"

namespace prismesh {

// The files' triangles in order as one surface, each file's patches after the ones before,
// every triangle keeping its file and line for messages.
RawSurface read_surface_files(const std::vector<std::string>& paths);

struct PatchType {
  std::string name, type, where;  // type: wall, symmetry, farfield, inlet or outlet
};

// Takes the triangles of the patches typed farfield, inlet or outlet out of `raw` into a surface
// of their own (the outer boundary the user made, its patch names kept), renumbering the patches
// left; an empty surface when none is so typed. The names must be the input's (drop_symmetry_
// patches checks them).
RawSurface take_outer_patches(RawSurface& raw, const std::vector<PatchType>& types,
                              std::vector<BoundaryKind>& kinds);

// Drops the triangles of the patches typed symmetry, which must lie on one axis plane (a
// triangulated symmetry plane closing a half model), and renumbers the patches left. Returns
// that plane (its side unset), or nullopt when no patch is typed symmetry. Refuses a patch name
// the input does not have, naming those it has.
std::optional<SymmetryPlane> drop_symmetry_patches(RawSurface& raw,
                                                   const std::vector<PatchType>& types, double tol);

// The outer boundary of those patches, checked: one closed, manifold, consistently wound surface
// that does not cross itself, encloses the wall (`wall`, checked) and does not cross it.
InputOuter outer_boundary(const RawSurface& outer, const std::vector<BoundaryKind>& kinds,
                          const RawSurface& wall_raw, const CheckedSurface& wall,
                          const SurfaceCheckOptions& opt);

}  // namespace prismesh
