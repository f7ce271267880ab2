// prismesh — bodies made of axis-aligned boxes on a grid (a box, a wing-body of boxes): the
// boundary of the grid cells the boxes fill, each square face two right triangles. Sharp convex
// and concave ridges and corners of every kind, exactly where the boxes put them.
#pragma once
#include <array>
#include <vector>

#include "core/shapes/revolution.h"

namespace prismesh {

struct GridBox {
  Vec3 lo, hi;
};

// The union of `boxes` (their faces on the grid of `spacing` through the origin), wound outward.
// `half`: only y >= 0, open on y = 0 (a half model). Boxes touching only along an edge or at a
// corner would leave a non-manifold wall: the caller's boxes overlap or stay apart.
Triangulation voxel_body(const std::vector<GridBox>& boxes, double spacing, bool half);

}  // namespace prismesh
