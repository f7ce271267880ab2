// prismesh — the fill's size before TetGen.
#include "plugins/tetgen_fill/fill_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "core/errors.h"

namespace prismesh {
namespace {

double volume(const Vec3& lo, const Vec3& hi) {
  const Vec3 e = (hi - lo).cwiseMax(Vec3::Zero());
  return e.x() * e.y() * e.z();
}

// Tets per (volume / target^3) of the boxes' regions and per graded cube next to the envelope,
// fitted to 74 fills (the catalog and the bundled capsule at grading 0, 0.2, 0.5, size_scale
// 0.5, farfield L = 1): the estimate is 0.55-1.94 times the tets TetGen made.
constexpr double tets_per_cube = 7.3, tets_per_graded_cube = 4.9;
// TetGen's interpolation of the targets alone grades about as a shell grading of 0.3.
constexpr double ungraded = 0.3;
// Memory per tet: TetGen's own peak (about 300 bytes, DEPENDENCIES.md) and ours for the cell
// and its check.
constexpr double bytes_per_tet = 400;

}  // namespace

double estimate_fill_tets(const TetgenInput& in, size_t envelope_triangles, const Box& envelope,
                          double envelope_target, const std::vector<ShellBox>& shells,
                          const Box& farfield, double L, double grading) {
  double density = 0;  // the envelope's area / target^2
  for (size_t t = 0; t < envelope_triangles; ++t) {
    const auto& v = in.triangles[t];
    const double h = (in.target[v[0]] + in.target[v[1]] + in.target[v[2]]) / 3;
    density +=
        0.5 * triangle_normal(in.points[v[0]], in.points[v[1]], in.points[v[2]]).norm() / (h * h);
  }
  double cubes = 0, inner_volume = volume(envelope.lo, envelope.hi), inner_target = envelope_target;
  auto region = [&](const Vec3& lo, const Vec3& hi, double target) {
    const double v = volume(lo, hi);
    const double h = std::max(inner_target, target);
    cubes += std::max(0.0, v - inner_volume) / (h * h * h);
    inner_volume = v, inner_target = target;
  };
  for (const ShellBox& s : shells) region(s.lo, s.hi, s.target);
  region(farfield.lo, farfield.hi, L);
  // Shells state the grading only where there are any (the first may lie past the farfield).
  const double graded = density / (grading > 0 && !shells.empty() ? grading : ungraded);
  return tets_per_cube * cubes + tets_per_graded_cube * graded;
}

void refuse_oversized_fill(double tets, double L, double grading) {
  const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
  if (!(memory > 0) || tets * bytes_per_tet <= memory) return;
  char b[320];
  std::snprintf(b, sizeof b,
                "the inviscid fill would need some %.3g tetrahedra (%.3g GB), more than this "
                "machine's %.3g GB: raise farfield.L (now %.4g) or tetgen_fill.grading (now %.4g), "
                "or give a coarser wall",
                tets, tets * bytes_per_tet / 1e9, memory / 1e9, L, grading);
  throw InputError("tetgen_fill", b);
}

}  // namespace prismesh
