// prismesh — sizing shells: a few boxes of points between the wall and the farfield, spaced by
// a stated grading (edge length per distance from the wall), given to TetGen as free input
// points with those spacings as their targets.
#pragma once
#include <array>
#include <vector>

#include "core/geometry/intersect.h"
#include "core/vec.h"

namespace prismesh {

// One shell: its box, spacing (TetGen's target on it) and lattice steps per axis. Planned before
// any point is made, so the fill's size can be estimated (fill_estimate.h) and refused first.
struct ShellBox {
  Vec3 lo, hi;
  double target = 0;
  std::array<double, 3> steps{};  // in floating point: a tiny grading makes billions
};

struct ShellPoints {
  std::vector<Vec3> points;
  std::vector<double> target;  // the shell's spacing, TetGen's -m target there
  // The first shell (the innermost kept) as a closed surface: its points are points[0, first)
  // and `first_faces` triangulates its lattice, two right triangles a square, wound out of the
  // box. The fill can cut the region there (split_fill.h).
  size_t first = 0;
  std::vector<std::array<int, 3>> first_faces;
};

// The box round `wall` at L-infinity distance d, its faces a lattice about h apart.
ShellBox shell_box(const Box& wall, double d, double h);
// Boxes round the wall's bounding box at d = 4 spacing / grading, then four times farther each
// (spacing: the envelope's largest target), each with a lattice of points on its faces spaced
// h = min(spacing + grading d, L) (L: the farfield's edge length and target). A shell is kept
// only where it clears the envelope's bounding box by h and stays 2 L inside the farfield's
// inner box (FarfieldBox::inner), so no point lies in the layers or near a facet TetGen keeps
// (-Y).
std::vector<ShellBox> shell_boxes(const Box& wall, double spacing, const Box& envelope,
                                  const Box& farfield, double L, double grading);
// The lattice points of planned shells (each shell's steps must fit an int).
ShellPoints shell_points(const std::vector<ShellBox>& boxes);
// Both in one.
ShellPoints sizing_shells(const Box& wall, double spacing, const Box& envelope, const Box& farfield,
                          double L, double grading);

}  // namespace prismesh
