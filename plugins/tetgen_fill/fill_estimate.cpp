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

constexpr double ungraded = ungraded_fill_grading;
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

double estimate_region_tets(const std::vector<SizingRegion>& regions, const Box& farfield,
                            double grading) {
  double tets = 0;
  const double reach = (farfield.hi - farfield.lo).norm();
  for (SizingRegion r : regions) {
    if (r.kind == RegionKind::box) {
      const Vec3 lo = r.o.cwiseMax(farfield.lo),
                 hi = (r.o + Vec3(r.a, r.b, r.length)).cwiseMin(farfield.hi);
      const Vec3 e = (hi - lo).cwiseMax(Vec3::Zero());
      r.a = e.x(), r.b = e.y(), r.length = e.z();
    }
    r.length = std::min(r.length, reach);
    if (!(r.volume() > 0)) continue;
    const double cross = r.volume() / r.length, end = r.target(r.length);
    // The integral of the cross-section over target^3 along the length.
    const double cubes = r.growth > 0
                             ? cross / (2 * r.growth) * (1 / (r.size * r.size) - 1 / (end * end))
                             : r.volume() / (r.size * r.size * r.size);
    const double graded = r.area() / (r.size * r.size) / (grading > 0 ? grading : ungraded);
    tets += tets_per_cube * cubes + tets_per_graded_cube * graded;
  }
  return tets;
}

void refuse_oversized_fill(double tets, double L, double grading, double region_tets) {
  const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
  if (!(memory > 0) || tets * bytes_per_tet <= memory) return;
  char b[400];
  if (region_tets > 0.5 * tets) {
    std::snprintf(b, sizeof b,
                  "the inviscid fill would need some %.3g tetrahedra (%.3g GB), more than this "
                  "machine's %.3g GB, %.3g of them for the sizing regions: raise their size or "
                  "make them smaller",
                  tets, tets * bytes_per_tet / 1e9, memory / 1e9, region_tets);
    throw InputError("tetgen_fill.regions", b);
  }
  std::snprintf(b, sizeof b,
                "the inviscid fill would need some %.3g tetrahedra (%.3g GB), more than this "
                "machine's %.3g GB: raise farfield.L (now %.4g) or tetgen_fill.grading (now %.4g), "
                "or give a coarser wall",
                tets, tets * bytes_per_tet / 1e9, memory / 1e9, L, grading);
  throw InputError("tetgen_fill", b);
}

}  // namespace prismesh
