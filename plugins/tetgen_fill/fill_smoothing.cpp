// prismesh — the fill's worst tets mended by moving free corners (fill_smoothing.h).
#include "plugins/tetgen_fill/fill_smoothing.h"

#include <algorithm>
#include <cmath>

namespace prismesh {

// The interior angle at the edge between the faces opposite corners k and l has cosine
// -n_k . n_l for their outward unit normals, which here are n_0 = bc x bd, n_1 = ad x ac,
// n_2 = ab x ad, n_3 = ac x ab. Cosines only: this runs for every tet after TetGen.
double smallest_dihedral_cos(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 ab = b - a, ac = c - a, ad = d - a, bc = c - b, bd = d - b;
  const Vec3 n[4] = {bc.cross(bd), ad.cross(ac), ab.cross(ad), ac.cross(ab)};
  double inv[4];
  for (int k = 0; k < 4; ++k) {
    const double l2 = n[k].squaredNorm();
    if (!(l2 > 0)) return 1;  // a face of no area: angle 0
    inv[k] = 1 / std::sqrt(l2);
  }
  double worst = -1;
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l) worst = std::max(worst, -n[k].dot(n[l]) * inv[k] * inv[l]);
  return std::min(worst, 1.0);
}

namespace {

// The normal of tet t's face opposite its corner v, on v's side, `length` long (zero for a face
// of no area).
Vec3 off_the_face(const std::vector<Vec3>& P, const std::array<int, 4>& t, int v, double length) {
  std::array<int, 3> face{};
  int m = 0;
  for (int w : t)
    if (w != v) face[m++] = w;
  Vec3 n = (P[face[1]] - P[face[0]]).cross(P[face[2]] - P[face[0]]);
  if (n.dot(P[v] - P[face[0]]) < 0) n = -n;
  const double size = n.norm();
  return size > 0 ? Vec3(n / size * length) : Vec3::Zero();
}

}  // namespace

size_t smooth_fill(std::vector<Vec3>& P, const std::array<int, 4>* tets, size_t n_tets,
                   int first_free, double bound_cos, int passes) {
  auto quality = [&](const std::array<int, 4>& t) {
    return smallest_dihedral_cos(P[t[0]], P[t[1]], P[t[2]], P[t[3]]);
  };
  std::vector<int> moving;
  for (size_t i = 0; i < n_tets; ++i)
    if (quality(tets[i]) > bound_cos)
      for (int v : tets[i])
        if (v >= first_free) moving.push_back(v);
  std::sort(moving.begin(), moving.end());
  moving.erase(std::unique(moving.begin(), moving.end()), moving.end());
  if (moving.empty()) return 0;
  // Each moving point's tets.
  std::vector<int> slot(P.size(), -1);
  for (size_t k = 0; k < moving.size(); ++k) slot[moving[k]] = static_cast<int>(k);
  std::vector<std::vector<int>> round(moving.size());
  for (size_t i = 0; i < n_tets; ++i)
    for (int v : tets[i])
      if (slot[v] >= 0) round[slot[v]].push_back(static_cast<int>(i));
  std::vector<char> moved(moving.size(), 0);
  // The largest cosine over the point's tets with it at x; 2 where one would turn over.
  auto worst_at = [&](size_t k, const Vec3& x) {
    const int v = moving[k];
    const Vec3 old = P[v];
    P[v] = x;
    double now = -1;
    for (int i : round[k]) {
      const auto& t = tets[i];
      if (!(orient3d(P[t[0]], P[t[1]], P[t[2]], P[t[3]]) > 0)) {
        now = 2;
        break;
      }
      now = std::max(now, quality(t));
    }
    P[v] = old;
    return now;
  };
  for (int pass = 0; pass < passes; ++pass)
    for (size_t k = 0; k < moving.size(); ++k) {
      const int v = moving[k];
      double worst = -1, reach = 0;
      int worst_tet = -1;
      Vec3 mean = Vec3::Zero();
      int n = 0;
      for (int i : round[k]) {
        const double q = quality(tets[i]);
        if (q > worst) worst = q, worst_tet = i;
        for (int w : tets[i])
          if (w != v) mean += P[w], reach += (P[w] - P[v]).norm(), ++n;
      }
      if (worst <= bound_cos) continue;
      const Vec3 old = P[v];
      // Toward the neighbours' mean, and off the plane of the worst tet's face opposite the
      // point by a mean edge: a sliver's four corners lie near one plane, and the mean may too.
      const Vec3 toward = mean / n - old, lift = off_the_face(P, tets[worst_tet], v, reach / n);
      Vec3 best = old;
      double best_worst = worst;
      for (const Vec3& d : {toward, lift})
        for (double step : {1.0, 0.5, 0.25, 0.125}) {
          const Vec3 x = old + step * d;
          const double now = worst_at(k, x);
          if (now < best_worst) best_worst = now, best = x;
        }
      if (best_worst < worst) P[v] = best, moved[k] = 1;
    }
  return static_cast<size_t>(std::count(moved.begin(), moved.end(), 1));
}

}  // namespace prismesh
