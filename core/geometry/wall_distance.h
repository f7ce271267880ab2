// prismesh — how far a growth curve's points stand from the wall near its node. Curves grow at
// arc-length heights; where the wall closes round a curve (a concave ridge, corner or pocket) a
// point at arc length t lies nearer than t to the wall, so the layers dip at the crease, the cells
// there shear, and y+ falls. Dividing the arc length by the distance found here keeps each layer
// at its height from the wall (the offset surface), as most layer meshers do at concave nodes.
#pragma once
#include <vector>

#include "core/vec.h"

namespace prismesh {

// How near the wall closes round unit d at x through triangle (x, a, b) (x, a, b
// counter-clockwise about its unit normal n): d.n where d projects into the triangle's corner
// at x (the wall there lies beside the curve, d.n from x + d), else 1 (the triangle falls away
// from the curve, as at convex nodes, where the offset is the arc of radius t). Negative where
// d points behind the triangle.
double wedge_distance(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& n, const Vec3& d);

// A triangle of a node's star: the node's two neighbours in it, counter-clockwise, and its normal.
struct Triangle {
  Vec3 a, b, n;
};
// How much longer than t a curve must be for its point to lie t from the wall: 1 over the least
// wedge distance of the node's triangles, in [1, cap]; cap where d does not see a triangle.
// Flat and convex walls give 1; a concave ridge of opening angle a gives 1 / sin(a / 2).
double offset_stretch(const Vec3& x, const std::vector<Triangle>& star, const Vec3& d, double cap);
// How far the node's triangles describe the wall: the least distance from x to a triangle's
// opposite side. Above it the wall beyond the star decides (a pit smaller than the layers does
// not lengthen them).
double star_reach(const Vec3& x, const std::vector<Triangle>& star);

}  // namespace prismesh
