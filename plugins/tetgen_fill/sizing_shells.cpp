// prismesh — sizing shells.
//
// Why: TetGen interpolates the -m targets inside its tets. Between the envelope (targets of its
// edge lengths) and the farfield box (L) its first tets span the whole gap, so the grading out
// there is whatever that interpolation gives (edge/distance about 0.3 on the family, finer on
// the default capsule), and its refinement wastes most of its work: on the family's mesh 2 it
// aborted 57% of its splits. Shells with their own targets state the grading and cut those
// spans. Grading 0.2 (the default) against none (tets, TetGen s, min dihedral, tets below 15):
//   family (bench/family.sh) mesh 0 414k/321k, 7.5/5.2 deg, 551/1397; mesh 1 596k/613k, 7.1/7.0,
//   894/1287; mesh 2 884k/1.11M, 8.7/13.6 s, 7.0/6.9, 1627/1550.
//   bundled capsule 218k/130k, 8.8/3.9, 131/444; catalog 01 5.5/4.2, 248/369; 02 7.0/6.5,
//   272/385; 03 4.1/5.2, 227/468; 04 6.2/4.9, 265/454; 05 5.2/3.8, 284/500; 06 6.8/7.2, 290/551;
//   07 7.5/6.4, 187/512; 08 8.4/5.7, 171/780; 09 7.2/4.1, 852/1279; 10a 6.3/4.9, 251/570; 10b
//   6.1/5.2, 214/832; 11 wing 583k/481k, 7.0/11.3 s, 1.3/2.0, 5504/6860; 12a plate 3.8/5.1,
//   2119/1942; 12b 5.8/2.8, 1750/2541. TetGen's time within +-25% on the catalog but the wing's.
// Fewer tets below the bound on 14 of 15 (in all 12765 against 18487), a better worst angle on
// 11 of 15. The tets below 15 deg sit at the envelope either way (on 12a 96% within 0.06 chord
// of the wall, where -Y keeps TetGen from splitting the envelope's faces; on family mesh 2 within
// 0.1 of the envelope); the worst ones can be made of envelope points alone (12a's at 0.25), so
// the worst angle changes by chance with where TetGen's refinement passes.
// Grading 0.25: mesh 2 730k tets in 8.6 s but 3128 below 15 (0.43%); catalog 15016 below 15,
// 12a 2.4 deg. 0.15: mesh 2 1.14M tets, 11.8 s, 7.2 deg, 991 below 15. 0.35 (an earlier family):
// 11 wing 2.2% below 15.
// The first version placed the shells by the chord (2, 8, 32 chords): on 09, whose chord is its
// length, that first shell sat 21 diameters out and its angles fell to 1.2 deg.
#include "plugins/tetgen_fill/sizing_shells.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/geometry/box_lattice.h"

namespace prismesh {

std::vector<ShellBox> shell_boxes(const Box& wall, double spacing, const Box& envelope,
                                  const Box& farfield, double L, double grading) {
  std::vector<ShellBox> boxes;
  for (double d = 4 * spacing / grading; std::isfinite(d); d *= 4) {
    const double h = std::min(spacing + grading * d, L);
    const Vec3 a = wall.lo - Vec3::Constant(d), b = wall.hi + Vec3::Constant(d);
    if (((a - farfield.lo).array() < 2 * L).any() || ((farfield.hi - b).array() < 2 * L).any())
      break;
    if (((envelope.lo - a).array() < h).any() || ((b - envelope.hi).array() < h).any()) continue;
    ShellBox s{a, b, h, {}};
    for (int k = 0; k < 3; ++k) s.steps[k] = std::max(1.0, std::round((b - a)[k] / h));
    boxes.push_back(s);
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
