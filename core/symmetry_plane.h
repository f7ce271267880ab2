// prismesh — a symmetry plane x, y or z = value (issue 19): a half model's open boundary lies on
// it. The layer stages work on the wall mirrored whole, so every star is complete (a ridge meeting
// the plane is a whole ridge to them); the fill works on the half (core/layers/halve.h).
#pragma once
#include <optional>
#include <string>

#include "core/vec.h"
#include "core/volume_mesh.h"

namespace prismesh {

struct SymmetryPlane {
  int axis = -1;  // 0, 1, 2 for x, y, z; -1: no plane
  double value = 0;
  int side = 1;  // the half model's side: +1 where the coordinate exceeds value, -1 below
  bool active() const { return axis >= 0; }
  // Signed distance of x from the plane, positive on the half model's side.
  double height(const Vec3& x) const { return side * (x[axis] - value); }
  // x lies exactly on the plane: points meant to be there are put there, so no tolerance.
  bool holds(const Vec3& x) const { return x[axis] == value; }
  Vec3 mirror(Vec3 x) const {
    x[axis] = 2 * value - x[axis];
    return x;
  }
  std::string name() const;  // "y=0"
  BoundaryKind kind() const { return symmetry_kind(axis); }
};

// "x=V", "y=V" or "z=V" (spaces allowed round '='); nullopt for anything else.
std::optional<SymmetryPlane> parse_symmetry_plane(const std::string& s);

}  // namespace prismesh
