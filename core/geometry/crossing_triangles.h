// prismesh — triangles of a set that cross each other: the self-intersection test of the wall
// (read_surface) and of the layer envelope (collisions' folds).
#pragma once
#include <array>
#include <vector>

#include "core/vec.h"

namespace prismesh {

// Pairs (i < j) of triangles of T (indices into P) that cross (triangles_intersect), in pair
// order. Triangles sharing an edge never cross; those sharing a vertex are tested by their
// other edges. Candidates are the overlapping boxes (box_pairs.h), tested on threads over
// fixed ranges. With `first_only`, at most the first crossing pair.
std::vector<std::array<int, 2>> crossing_triangles(const std::vector<Vec3>& P,
                                                   const std::vector<std::array<int, 3>>& T,
                                                   bool first_only = false);

}  // namespace prismesh
