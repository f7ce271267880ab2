// prismesh — TetGen's interpolation of the targets (target_field.h).
#include "plugins/tetgen_fill/target_field.h"

#include <algorithm>

#include "plugins/tetgen_fill/tetgen_call.h"

namespace prismesh {

TargetField::TargetField(const std::vector<Vec3>& points, const std::vector<double>& target)
    : p_(points), h_(target) {
  TetgenInput in;
  in.points = points, in.target = target;
  TetgenOutput out = run_tetgen(in);
  t_ = std::move(out.tets), nb_ = std::move(out.neighbours);
}

// A visibility walk to the tet holding x, starting where the last one ended (the face's points
// come in quadtree order, each near the one before); barycentric weights by signed volumes, so
// TetGen's orientation does not matter.
double TargetField::at(const Vec3& x) {
  if (t_.empty()) return *std::min_element(h_.begin(), h_.end());
  int t = last_;
  std::array<double, 4> w{};
  for (size_t step = 0; step < 4 * t_.size() + 16; ++step) {
    const auto& T = t_[t];
    const double vol = orient3d(p_[T[0]], p_[T[1]], p_[T[2]], p_[T[3]]);
    int out = -1;
    for (int j = 0; j < 4; ++j) {
      const int k = static_cast<int>((j + step) % 4);
      std::array<Vec3, 4> q{p_[T[0]], p_[T[1]], p_[T[2]], p_[T[3]]};
      q[k] = x;
      w[k] = orient3d(q[0], q[1], q[2], q[3]) / vol;
      if (w[k] < 0 && out < 0 && nb_[t][k] >= 0) out = k;
    }
    if (out < 0) break;
    t = nb_[t][out];
  }
  last_ = t;
  double sum = 0, h = 0;
  for (int k = 0; k < 4; ++k) {
    const double c = std::max(w[k], 0.0);
    sum += c, h += c * h_[t_[t][k]];
  }
  return sum > 0 ? h / sum : h_[t_[t][0]];
}

}  // namespace prismesh
