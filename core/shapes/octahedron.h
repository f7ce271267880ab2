// prismesh — a regular octahedron, vertices at +-size on the axes: six corners where four convex
// ridges meet (pure convex corners). Its half y >= 0 has four ridges lying in the plane y = 0
// and four corners on it, which the symmetric fans of a half model must cut cleanly (issue 19).
#pragma once
#include "core/shapes/revolution.h"

namespace prismesh {

// Each face a lattice of n = ceil(size sqrt 2 / spacing) segments per edge, wound outward;
// `half`: only the four faces with y >= 0, open on y = 0.
Triangulation octahedron(double size, double spacing, bool half);

}  // namespace prismesh
