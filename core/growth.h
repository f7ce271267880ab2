// prismesh — growth law and growth curves (ALGORITHM.md Sec. 0 and 3, paper Sec. IV).
#pragma once
#include <algorithm>
#include <vector>

#include "core/vec.h"

namespace prismesh {

// Geometric growth: h_i = h1 (r^i - 1) / (r - 1), i = 1..N (r = 1 gives h1 * i).
struct GrowthLaw {
  double h1 = 0;
  double r = 1;
  int n = 0;
  // How a curve's heights are reduced (Sec. II-E). The paper scales every layer, which thins
  // the first cell by the same factor: y+ rises and the first cells' aspect ratio grows past a
  // solver's bound. By default the first height is kept and the ratio lowered instead.
  bool keep_h1 = true;
  double height(int i) const;  // distance of layer point i from the wall (height(0) = 0)
  double total() const { return height(n); }
  // The law of a curve reduced to `scale` (0..1] of the total, N kept. Keeping h1, the ratio
  // falls to no less than min(1, r); below the total that allows, every layer is scaled alike.
  GrowthLaw reduced(double scale) const;
};

// Every normal of every wall node is a growth curve: a base node, a unit direction and a height
// scale (1 = full height; reduced by collision handling, Sec. II-E). Ids are sequential; the
// layer-point vertex ids follow by a prefix sum, so curves can be processed independently.
struct GrowthCurves {
  std::vector<int> base;
  std::vector<Vec3> direction;
  std::vector<double> scale;
  std::vector<int> points;  // layer points on the curve (N, fewer only if stopped early)
  // The most layers the curve may carry: N unless the last resort stopped it short (ALGORITHM.md
  // Sec. 9: a region that no height reduction makes valid keeps fewer layers).
  std::vector<int> limit;
  std::vector<long> first_vertex;  // id of the curve's layer-1 point, set by assign_vertex_ids
  // Where the wall closes round a node's only curve, the curve is lengthened so its layers keep
  // their heights from the wall (core/geometry/wall_distance.h): by `stretch` (at most
  // max_stretch; 1 = the paper's arc-length heights) up to the height `stretch_depth`, the reach
  // of the node's own triangles, above which the wall beyond them decides. Set with the points,
  // but not on curves `unstretched` (collision mending takes the stretch first, Sec. II-E).
  std::vector<double> stretch, stretch_depth;
  std::vector<char> unstretched;
  double max_stretch = 1;

  int add(int base_node, const Vec3& dir, int n_points);
  double turn(int a, int b) const;  // the angle between curves a and b, radians
  int size() const { return static_cast<int>(base.size()); }
  // Curve j's first vertex = n_surface + sum of points of curves < j. Returns the vertex count.
  long assign_vertex_ids(long n_surface);
  // Distance along curve j of its point at height t from the wall.
  double arc(int j, double t) const { return t + (stretch[j] - 1) * std::min(t, stretch_depth[j]); }
  // Vertex id of point i (0 = the base node) of curve j.
  long vertex(int j, int i) const { return i == 0 ? base[j] : first_vertex[j] + i - 1; }
};

}  // namespace prismesh
