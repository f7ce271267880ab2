// prismesh — the fill's worst tets mended by moving their free corners (the sizing points, our
// cut faces' and TetGen's own: none on a facet nor a layer cell's). TetGen cannot split a face
// it keeps (-Y), so next to the faces the parts share (fill_parts.h) some tets stay below its
// bound that one call would have refined away; once the parts are joined those faces are
// inside the mesh and their points are as free as any. Each such corner goes toward the mean
// of its neighbours or off the plane of its worst tet's opposite face (a sliver's), a whole step
// or a half, quarter or eighth of one, wherever its tets' smallest dihedral angle is largest,
// all of them positive.
#pragma once
#include <array>
#include <vector>

#include "core/vec.h"

namespace prismesh {

// Moves points [first_free, ...) that are corners of `tets` (positively oriented) whose
// smallest dihedral angle has cosine above `bound_cos`, in a fixed order; returns how many moved.
size_t smooth_fill(std::vector<Vec3>& points, const std::array<int, 4>* tets, size_t n_tets,
                   int first_free, double bound_cos, int passes = 3);

// Cosine of the smallest dihedral angle of a positively oriented tet (1 for a flat one).
double smallest_dihedral_cos(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace prismesh
