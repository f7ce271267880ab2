// prismesh — sizing shells.
//
// Why: TetGen interpolates the -m targets inside its tets. Between the envelope (targets of its
// edge lengths) and the farfield box (L) its first tets span the whole gap, so the grading out
// there is whatever that interpolation gives, and its refinement wastes most of its work
// (aborted splits). Shells with their own targets state the grading and cut those spans. At the
// default grading 0.2 the catalog and the family get fewer tets below 15 deg than with none,
// and fine meshes fewer tets in less TetGen time; coarser gradings trade more tets below 15 deg
// for fewer tets, finer ones the reverse (bench/RESULTS.md, 2026-12-21). The tets below 15 deg
// sit at the envelope either way, where -Y keeps TetGen from splitting the envelope's faces; the
// worst can be made of envelope points alone, so the worst angle changes by chance with where
// TetGen's refinement passes. The shells are placed by the wall's spacing, not by the reference
// length: a first shell at 2 of them sat 21 diameters out on a long thin body, and its angles fell.
#include "plugins/tetgen_fill/sizing_shells.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/geometry/box_lattice.h"

namespace prismesh {

ShellBox shell_box(const Box& wall, double d, double h) {
  ShellBox s{wall.lo - Vec3::Constant(d), wall.hi + Vec3::Constant(d), h, {}};
  for (int k = 0; k < 3; ++k) s.steps[k] = std::max(1.0, std::round((s.hi - s.lo)[k] / h));
  return s;
}

std::vector<ShellBox> shell_boxes(const Box& wall, double spacing, const Box& envelope,
                                  const Box& farfield, double L, double grading) {
  std::vector<ShellBox> boxes;
  for (double d = 4 * spacing / grading; std::isfinite(d); d *= 4) {
    const double h = std::min(spacing + grading * d, L);
    const Vec3 a = wall.lo - Vec3::Constant(d), b = wall.hi + Vec3::Constant(d);
    if (((a - farfield.lo).array() < 2 * L).any() || ((farfield.hi - b).array() < 2 * L).any())
      break;
    if (((envelope.lo - a).array() < h).any() || ((b - envelope.hi).array() < h).any()) continue;
    boxes.push_back(shell_box(wall, d, h));
  }
  return boxes;
}

ShellPoints shell_points(const std::vector<ShellBox>& boxes) {
  ShellPoints S;
  for (const ShellBox& s : boxes) {
    const int n[3] = {static_cast<int>(s.steps[0]), static_cast<int>(s.steps[1]),
                      static_cast<int>(s.steps[2])};
    const Vec3 &a = s.lo, &b = s.hi;
    const bool first = S.points.empty();
    // The first shell's lattice ids, for its faces: only its surface points are numbered.
    std::unordered_map<long long, int> id;
    auto key = [&](int i, int j, int k) {
      return (static_cast<long long>(i) * (n[1] + 1) + j) * (n[2] + 1) + k;
    };
    for (int i = 0; i <= n[0]; ++i)
      for (int j = 0; j <= n[1]; ++j)
        for (int k = 0; k <= n[2];) {
          const bool inner = i != 0 && i != n[0] && j != 0 && j != n[1];
          if (first) id[key(i, j, k)] = static_cast<int>(S.points.size());
          S.points.emplace_back(a.x() + (b.x() - a.x()) * i / n[0],
                                a.y() + (b.y() - a.y()) * j / n[1],
                                a.z() + (b.z() - a.z()) * k / n[2]);
          S.target.push_back(s.target);
          k = inner && k == 0 ? n[2] : k + 1;  // inside the box's side faces: the two caps only
        }
    if (first)
      S.first = S.points.size(), S.first_faces = box_lattice_triangles(
                                     n, [&](int i, int j, int k) { return id.at(key(i, j, k)); });
  }
  return S;
}

ShellPoints sizing_shells(const Box& wall, double spacing, const Box& envelope, const Box& farfield,
                          double L, double grading) {
  return shell_points(shell_boxes(wall, spacing, envelope, farfield, L, grading));
}

}  // namespace prismesh
