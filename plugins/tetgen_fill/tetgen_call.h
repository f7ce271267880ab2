// prismesh — one call of TetGen on a closed set of boundary triangles with per-point target
// lengths and hole points; errors become GeometryError with TetGen's reason.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/vec.h"

namespace prismesh {

struct TetgenInput {
  std::vector<Vec3> points;
  std::vector<double> target;  // per point (-m)
  std::vector<std::array<int, 3>> triangles;
  std::vector<Vec3> holes;
  std::string switches;  // e.g. "pYq1.2/18m"; n, Q and z are added
  // A half model's symmetry plane, one facet more (plane_facet.h): its segments and its single
  // points (TetGen's polygons of two and of one vertex), and points in its holes. Empty without.
  std::vector<std::array<int, 2>> plane_segments;
  size_t plane_outline = 0;  // the farfield outline's segments, which come first
  std::vector<int> plane_points;
  std::vector<Vec3> plane_holes;
};

struct TetgenOutput {
  std::vector<Vec3> new_points;          // points TetGen added, after the input ones
  std::vector<std::array<int, 4>> tets;  // indices: input points first, then new_points
  // Per tet, the tet opposite each corner, -1 on the boundary (TetGen's -n): claims for the
  // validator to verify (CheckPart::tet_neighbours), never trusted as they are.
  std::vector<std::array<int, 4>> neighbours;
};

// The largest flip star TetGen may build recovering a boundary edge in the first attempt.
constexpr int flip_star_limit = 32;

// `phases`: TetGen prints its phases ("Refining mesh...") on stdout, for the worker's log;
// else it is quiet and stdout is held off for the call.
TetgenOutput run_tetgen(const TetgenInput& in, bool phases = false);
// TetGen's -T tolerance for a boundary whose shortest edge is `shortest` inside a box of diagonal
// `diagonal`: TetGen merges input points closer than T times the diagonal, which on a boundary it
// must keep (-Y) turns into "the boundary intersects itself". Its default, 1e-8, unless that
// comes within 1000 times of the shortest edge (a farfield very far from small features); 0 for
// the default. A GeometryError when even 1e-15 would (double precision cannot tell them apart).
double merge_tolerance(double shortest, double diagonal);
// Writes `in` as TetGen's own files base.node, base.poly (with the holes) and base.mtr, all
// numbers exact (%.17g), so `tetgen -<switches>z base.poly` meshes the same input.
void save_tetgen_input(const TetgenInput& in, const std::string& base);

}  // namespace prismesh
