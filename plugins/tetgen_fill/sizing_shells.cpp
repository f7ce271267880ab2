// prismesh — sizing shells.
//
// Why: TetGen interpolates the -m targets inside its tets. Between the envelope (targets of its
// edge lengths) and the farfield box (L) its first tets span the whole gap, so the grading out
// there is whatever that interpolation gives (edge/distance about 0.3 on the family, finer on
// the default capsule), and its refinement wastes most of its work: on the family's mesh 2 it
// aborted 57% of its splits. Shells with their own targets state the grading and cut those
// spans. Measured against none (tets, min dihedral, share below 15 deg, run):
//   grading 0.25: family mesh 0 286k/267k, 6.6/3.3 deg, 0.59/0.87%, 4.6/4.8-5.1 s; mesh 2
//   607k/516k, 6.8/5.2, 0.54/0.94%, 9.5/11.9 s; default capsule 174k/130k, 8.6/3.9, 0.11/0.34%;
//   catalog 09 209k/186k, 6.6/4.1, 0.55/0.69%; 08 sphere 162k/105k, 8.5/5.7, 0.11/0.75%;
//   11 wing 482k/481k, 1.8/2.0, 1.33/1.43%; 12a plate 225k/284k, 2.4/5.1, 0.96/0.68%.
//   grading 0.35: mesh 2 507k, 6.3 deg, 0.92%, 8.3 s; capsule 130k, 8.2, 0.22%; but 11 wing
//   360k, 2.2% below 15 and 12a 164k, 1.6%.
// Better angles and less of TetGen's time on most, worse on the thin plate: so not the default.
// The first version placed the shells by the chord (2, 8, 32 chords): on 09, whose chord is its
// length, that first shell sat 21 diameters out and its angles fell to 1.2 deg.
#include "plugins/tetgen_fill/sizing_shells.h"

#include <algorithm>
#include <cmath>

namespace prismesh {

ShellPoints sizing_shells(const Box& wall, double spacing, const Box& envelope, const Box& farfield,
                          double L, double grading) {
  ShellPoints S;
  for (double d = 4 * spacing / grading;; d *= 4) {
    const double h = std::min(spacing + grading * d, L);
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
