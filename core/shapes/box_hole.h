// prismesh — a box with a square hole through it: sharp convex rims, concave inner corners and
// two facing walls a hole's width apart (the collision issue's narrow-hole case).
#pragma once
#include "core/shapes/revolution.h"

namespace prismesh {

// The cube [0, size]^3 minus the square prism |x - c|, |y - c| < hole / 2 (c = size / 2)
// through it along z; a structured grid of about `spacing`, at least 2 cells across the hole.
// Wound outward.
Triangulation box_with_hole(double size, double hole, double spacing);

}  // namespace prismesh
