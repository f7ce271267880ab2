// prismesh — exact-enough intersection predicates for triangles and segments (double
// orientation tests with a relative dead band: touching counts as not crossing).
#pragma once
#include <array>
#include <vector>

#include "core/vec.h"

namespace prismesh {

// Segment pq crosses the interior of triangle abc (strictly: endpoints on the plane or the
// segment through an edge do not count).
bool segment_crosses_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                              const Vec3& c);

// Segment pq crosses the plane of abc strictly and meets the closed triangle (its interior,
// an edge or a corner): for tests that must not miss symmetric configurations, such as two
// collinear curves meeting at a vertex.
bool segment_meets_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                            const Vec3& c);

// Triangles A and B intersect, where `shared` vertices (indices into A and B that coincide) are
// excluded: with one shared vertex only the opposite edges are tested. Triangles in one plane
// intersect where they overlap in it (an edge crossing an edge, a corner inside the other).
bool triangles_intersect(const std::array<Vec3, 3>& A, const std::array<Vec3, 3>& B,
                         int shared_a = -1, int shared_b = -1);

struct Box {
  Vec3 lo, hi;
  static Box of(const Vec3& a, const Vec3& b, const Vec3& c);
  static Box empty() { return {Vec3::Constant(1e300), Vec3::Constant(-1e300)}; }
  void extend(const Vec3& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  void extend(const Box& b) { lo = lo.cwiseMin(b.lo), hi = hi.cwiseMax(b.hi); }
  bool overlaps(const Box& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
};

// Segment pq meets the closed box (slab test); much more selective than box overlap for an
// oblique segment.
bool segment_meets_box(const Vec3& p, const Vec3& q, const Box& b);

// The point of triangle abc nearest to x (by its Voronoi regions: Ericson, Real-Time Collision
// Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace prismesh
