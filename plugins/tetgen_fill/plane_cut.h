// prismesh — one part of the inviscid fill cut in two by a plane, so the parts can be filled at
// once (issue 21). The envelope and the farfield are never cut through a triangle: each of the
// part's boundary triangles goes to the side of its centroid (a triangle with two edges on the
// seam goes over, so the seam runs straight), and the cut face meets the boundary along the seam
// those sides leave, a loop of the boundary's own edges. The face is a triangulation of the
// plane's section (constrained_delaunay.h) whose outline is the seams, each seam point placed on
// the plane's exact section curve, in order, so the outline is simple even where the seam zig-
// zags across it; inside it lie points of our own, graded from the seams' targets as the fill is
// (plane_cut.cpp). Lifted back (the seam points to where they are), the face is checked against
// the boundary and itself: where anything touches that should not, the cut is refused and made
// elsewhere, or not at all. Both sides keep the face (-Y), so their tets meet face to face.
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/vec.h"

namespace prismesh {

// The fill's points: the whole input's, then those of the cuts' faces.
struct PointPool {
  std::vector<Vec3> points;
  std::vector<double> target;
};

// A part of the fill: its closed boundary (triangles of pool points), the free points inside
// it, its holes and its TetGen switches.
struct CutPart {
  std::vector<std::array<int, 3>> triangles;
  // Per triangle (or empty: none): a lattice's (the farfield's, the first shell's), two right
  // triangles a square of axis-aligned lines. A plane crosses it along the lattice's line nearest
  // to it, so the seam there runs straight and meets the box's edges at lattice points: a zig-
  // zag seam turning a box edge would leave the face an ear flat on the box.
  std::vector<char> lattice;
  std::vector<int> free;
  std::vector<Vec3> holes;
  std::string switches;
};

struct PlaneCut {
  std::string failure;                         // empty where the cut was made
  CutPart below, above;                        // the sides of x[axis] < at and above it
  size_t face_triangles = 0, face_points = 0;  // the cut face's, and its points of our own
  double seam_offset = 0;                      // the seam's farthest point from the plane
};

// Cuts `part` by the plane x[axis] = at; its face's new points are appended to `pool` (nothing is
// where the cut fails), about `target` apart where they lie (target_field.h) and at most L.
PlaneCut cut_by_plane(PointPool& pool, const CutPart& part, int axis, double at,
                      const std::function<double(const Vec3&)>& target, double L);

}  // namespace prismesh
