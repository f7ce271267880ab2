// prismesh — Shewchuk's exact orientation and in-circle tests, as libtet builds them in, for the
// cut's own geometry (constrained_delaunay.h, target_field.h). Their signs are exact, so a walk
// over TetGen's near-flat tets (cospherical lattice points) sees each face from one side only;
// with rounded determinants such a walk went round in circles.
#pragma once
#include "core/vec.h"

namespace prismesh {

// Positive when c lies left of a->b.
double exact_orient2d(const Vec2& a, const Vec2& b, const Vec2& c);
// Positive when d lies inside the circle through a, b, c (counterclockwise).
double exact_incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
// The sign of prismesh::orient3d(a, b, c, d), exactly.
double exact_orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace prismesh
