// prismesh — OpenFOAM's aspect ratio of the first-layer cells, as a bound the layers aim for.
// checkMesh (primitiveMeshTools::cellClosedness) sums each face's area vector component-wise in
// absolute value and takes the largest over the smallest sum; it fails a mesh above 1000. For a
// thin cell that is about its length over its height, and so a bound on h1 for a given wall.
#pragma once
#include "core/vec.h"

namespace prismesh {

// The ratio of the prism extruded by h along the unit normal of triangle (a, b, c).
double prism_aspect(const Vec3& a, const Vec3& b, const Vec3& c, double h);

// The least h at which that prism's ratio is at most `bound`; 0 where any h is (no lower bound),
// and also where none is: a sliver triangle's side faces alone exceed the bound.
double prism_least_height(const Vec3& a, const Vec3& b, const Vec3& c, double bound);

// A first-layer ridge blend cell: a wedge `length` long along the ridge, legs h across a fan
// segment of angle phi. Its ratio where the ridge runs along an axis (the worst direction):
// (2 length / h) (1 + sin(phi / 2)) / sin(phi), least near phi = 1.35 rad.
double ridge_cell_aspect(double length_over_h, double phi);
constexpr double kBestRidgeSegment = 1.35;  // radians

// The smallest segment angle (up to min(turn, kBestRidgeSegment)) whose ridge cell keeps the
// ratio within `bound`; that largest angle where none does.
double least_segment_angle(double length_over_h, double turn, double bound);

// The most segments a fan across `turn` may have so its first-layer cells keep `bound`; where
// no count does, the one nearest the best angle (at least 1).
int ridge_segments_within(double length_over_h, double turn, double bound);

// The least h at which a ridge edge `length` long turning by `turn` has a fan (one at the best
// segment angle) whose first-layer cells keep `bound`.
double ridge_least_height(double length, double turn, double bound);

}  // namespace prismesh
