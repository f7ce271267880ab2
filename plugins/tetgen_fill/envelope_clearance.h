// prismesh — which free points of the fill stand clear of the layer envelope: outside it, no
// nearer to it than their own target, and not coarser than the envelope's targets graded out to
// them. A point inside the envelope would lie in the layers or the body (TetGen would mesh it
// into a hole); one nearer than its target makes tets on the envelope's faces that -Y cannot
// refine; and one coarser than the grading from a fine part of the envelope (a trailing edge's
// fans) would coarsen the fill there, where a sizing region must only refine.
#pragma once
#include <array>
#include <vector>

#include "core/geometry/adt.h"
#include "core/vec.h"

namespace prismesh {

// A free point may be this much coarser than asked: the shells' and halos' own targets sit on
// the fields they sample, and rounding the lattice steps makes them a little finer or coarser.
constexpr double lattice_coarser = 1.25;

class EnvelopeClearance {
 public:
  // The envelope: closed, its triangles indexing `points`, which have TetGen's targets
  // `target`; `grading`: how fast the fill's size grows away from it.
  EnvelopeClearance(const std::vector<Vec3>& points, const std::vector<double>& target,
                    const std::vector<std::array<int, 3>>& triangles, double grading);
  // A point of target t at x: outside the envelope, no triangle of it within t, and t at most
  // `coarser` times a triangle's target plus the grading times its distance.
  bool clear(const Vec3& x, double t, double coarser) const;

 private:
  bool inside(const Vec3& x) const;
  std::vector<std::array<Vec3, 3>> tris_;
  std::vector<double> target_;  // per triangle, its corners' mean
  double grading_;
  Box box_;
  AlternatingDigitalTree adt_;
};

}  // namespace prismesh
