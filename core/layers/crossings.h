// prismesh — what is wrong with a layer mesh, for the collisions stage (paper Sec. II-E,
// ALGORITHM.md Sec. 6): growth curves that cross layer elements of another part of the front,
// envelope triangles that cross each other, and layer cells that are not valid.
#pragma once
#include <vector>

#include "core/context.h"

namespace prismesh {

// One fault, as the wall nodes of its two sides: a crossing curve's node and the wall nodes of
// the element it crosses; the wall nodes of two crossing envelope triangles; or the wall nodes
// of an invalid cell (then `b` is empty: the fault is local by nature).
struct Fault {
  std::vector<int> a, b;
  long cell = -1;  // an invalid cell's global index (tets, pyramids, prisms, hexes in turn)
};

struct Faults {
  std::vector<Fault> crossings, folds, invalid;
  bool empty() const { return crossings.empty() && folds.empty() && invalid.empty(); }
};

// Each growth curve, extended beyond its outer point by `gap` outer-layer thicknesses, is tested
// exactly against the faces (triangles; quads as both pairs of triangles) of the layer elements
// whose wall nodes are not within two rings of its own node. Candidates come from an
// alternating digital tree of element extents; the elements are grouped by their smallest wall
// node, so the tree holds one box per wall node and the tests stay O(n log n).
Faults find_faults(const Context& ctx, double gap);
// Only the invalid cells (for the heights stage, which mends nothing else).
Faults find_invalid_cells(const Context& ctx);

}  // namespace prismesh
