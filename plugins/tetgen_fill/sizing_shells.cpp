// prismesh — sizing shells.
//
// Why: TetGen interpolates the -m targets inside its tets. Between the envelope (targets of its
// edge lengths) and the farfield box (L) its first tets span the whole gap, so the grading out
// there is whatever that interpolation gives (edge/distance about 0.3 on the family, finer on
// the default capsule), and its refinement wastes most of its work: on the family's mesh 2 it
// aborted 57% of its splits. Shells with their own targets make the grading a stated one and cut
// those spans. Grading 0.25 against none: family mesh 0 377k tets against 267k in 3.8 s against
// 4.8-5.1 s, min dihedral 7.4 against 3.3 deg, 0.22% of tets below 15 deg against 0.87%; mesh 2
// 710k against 516k in 9.4 s against 11.9, 7.5 against 5.2 deg, 0.32% against 0.94%; the
// default capsule 122k against 130k, 6.9 against 3.9 deg, 0.37% against 0.34%. At 0.35 the
// family keeps its count (271k, 3.1-3.7 s) but the capsule loses 41% of its tets and has 1.05%
// below 15 deg. On the catalog at 0.25, most surfaces lose 3-30% of their tets at about the same
// angles, the sphere gains 31% with better ones, but the long bodies get worse ones near the
// wall, where the bad tets are (09 hemisphere-cylinder min 4.1 -> 1.2 deg, 0.69% -> 1.20% below
// 15; 11 wing 2.0 -> 1.3, 1.43% -> 1.71%; 12a plate 5.1 -> 3.5, 0.68% -> 1.35%; at 0.35, 09 has
// 104k tets against 186k, min 0.95 deg, 2.0% below 15): so it is not the default. The family
// gives its chord as the diameter, 09 as the length (10.5 diameters): its first shell, 21
// diameters out at 7.4, makes TetGen's interpolated targets near the thin body rise too fast.
// Shells placed by the envelope's own scale rather than the chord may be the fix (untried).
#include "plugins/tetgen_fill/sizing_shells.h"

#include <algorithm>
#include <cmath>

namespace prismesh {

ShellPoints sizing_shells(const Box& wall, double chord, const Box& envelope, const Box& farfield,
                          double L, double grading) {
  ShellPoints S;
  for (double d = 2 * chord;; d *= 4) {
    const double h = std::min(grading * d, L);
    const Vec3 a = wall.lo - Vec3::Constant(d), b = wall.hi + Vec3::Constant(d);
    if (((a - farfield.lo).array() < 2 * L).any() || ((farfield.hi - b).array() < 2 * L).any())
      break;
    if (((envelope.lo - a).array() < h).any() || ((b - envelope.hi).array() < h).any()) continue;
    int n[3];
    for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::lround((b - a)[k] / h)));
    for (int i = 0; i <= n[0]; ++i)
      for (int j = 0; j <= n[1]; ++j)
        for (int k = 0; k <= n[2]; ++k) {
          if (i != 0 && i != n[0] && j != 0 && j != n[1] && k != 0 && k != n[2]) continue;
          S.points.emplace_back(a.x() + (b.x() - a.x()) * i / n[0],
                                a.y() + (b.y() - a.y()) * j / n[1],
                                a.z() + (b.z() - a.z()) * k / n[2]);
          S.target.push_back(h);
        }
  }
  return S;
}

}  // namespace prismesh
