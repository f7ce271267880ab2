// prismesh — all overlapping pairs of a set of boxes (the broad phase of crossing_triangles).
#pragma once
#include <array>
#include <vector>

#include "core/geometry/intersect.h"

namespace prismesh {

// All pairs (i < j) of boxes that overlap (closed boxes), each once, sorted. Boxes of about one
// size (a surface's triangles) are binned in a uniform grid; sets with boxes many cells wide are
// queried against an alternating digital tree of all. Threads over fixed ranges of i, joined in
// order: the same answer for any thread count, either way.
std::vector<std::array<int, 2>> overlapping_pairs(const std::vector<Box>& boxes);

}  // namespace prismesh
