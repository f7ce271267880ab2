// prismesh — TetGen's interpolation of the targets (target_field.h).
#include "plugins/tetgen_fill/target_field.h"

#include <algorithm>

#include "plugins/tetgen_fill/exact_predicates.h"
#include "plugins/tetgen_fill/tetgen_call.h"

namespace prismesh {

TargetField::TargetField(const std::vector<Vec3>& points, const std::vector<double>& target)
    : p_(points), h_(target) {
  TetgenInput in;
  in.points = points, in.target = target;
  TetgenOutput out = run_tetgen(in);
  t_ = std::move(out.tets), nb_ = std::move(out.neighbours);
}

// The barycentric weights of x in tet t: the four sub-volumes x makes with t's faces, over
// their sum, so neither TetGen's orientation nor a near-flat tet's rounded volume enters. A
// weight's sign is exact, its size rounded.
std::array<double, 4> TargetField::weights(int t, const Vec3& x) const {
  const auto& T = t_[t];
  const std::array<Vec3, 4> c{p_[T[0]], p_[T[1]], p_[T[2]], p_[T[3]]};
  const bool positive = exact_orient3d(c[0], c[1], c[2], c[3]) > 0;
  std::array<double, 4> w{};
  double sum = 0;
  for (int k = 0; k < 4; ++k) {
    std::array<Vec3, 4> q = c;
    q[k] = x;
    const double side = exact_orient3d(q[0], q[1], q[2], q[3]);
    const double size = side == 0 ? 0 : std::abs(orient3d(q[0], q[1], q[2], q[3]));
    w[k] = (side > 0) == positive ? size : -size;
    sum += size;
  }
  if (sum > 0)
    for (double& v : w) v /= sum;
  return w;
}

// A visibility walk to the tet holding x, starting where the last one ended (the face's points
// come in quadtree order, each near the one before). The face tested first turns with each
// step. A Delaunay tetrahedralization has no cycle of tets each seen in front of the last
// (Edelsbrunner 1990), but cospherical points admit ties: past the cap, every tet is tried in
// order, which is slow but the same on every run.
int TargetField::locate(const Vec3& x) {
  int t = last_;
  for (size_t step = 0; step < 4 * t_.size() + 16; ++step) {
    const std::array<double, 4> w = weights(t, x);
    int out = -1;
    for (int j = 0; j < 4 && out < 0; ++j) {
      const int k = static_cast<int>((j + step) % 4);
      if (w[k] < 0 && nb_[t][k] >= 0) out = k;
    }
    if (out < 0) return t;
    t = nb_[t][out];
  }
  ++scans_;
  int best = 0;
  double best_low = -1e300;
  for (size_t u = 0; u < t_.size(); ++u) {
    const std::array<double, 4> w = weights(static_cast<int>(u), x);
    const double low = *std::min_element(w.begin(), w.end());
    if (low > best_low) best_low = low, best = static_cast<int>(u);
  }
  return best;
}

double TargetField::at(const Vec3& x) {
  if (t_.empty()) return *std::min_element(h_.begin(), h_.end());
  const int t = last_ = locate(x);
  const std::array<double, 4> w = weights(t, x);
  double sum = 0, h = 0;
  for (int k = 0; k < 4; ++k) {
    const double c = std::max(w[k], 0.0);
    sum += c, h += c * h_[t_[t][k]];
  }
  return sum > 0 ? h / sum : h_[t_[t][0]];
}

}  // namespace prismesh
