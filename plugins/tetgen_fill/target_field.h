// prismesh — the fill's target lengths between its input points, as TetGen takes them: -m
// interpolates the points' targets linearly over the tets that hold each new point, and its first
// tets are the Delaunay tetrahedralization of the input points. A cut face's own points
// (plane_cut.h) take their targets, and so their spacing, from the same interpolation: a face
// finer than that adds tets round it, and a coarser one coarsens the fill, as its targets spread.
#pragma once
#include <array>
#include <vector>

#include "core/vec.h"

namespace prismesh {

class TargetField {
 public:
  // The Delaunay tetrahedralization of `points` (TetGen, in this process: points only).
  TargetField(const std::vector<Vec3>& points, const std::vector<double>& target);
  // The interpolated target at x (outside the points' hull, at the nearest tet's face).
  double at(const Vec3& x);
  // Queries whose walk gave up and tried every tet (ties among cospherical points).
  size_t scans() const { return scans_; }

 private:
  std::array<double, 4> weights(int t, const Vec3& x) const;
  int locate(const Vec3& x);

  std::vector<Vec3> p_;
  std::vector<double> h_;
  std::vector<std::array<int, 4>> t_, nb_;  // nb_[t][k]: the tet opposite corner k, or -1
  int last_ = 0;
  size_t scans_ = 0;
};

}  // namespace prismesh
