// prismesh — layer coverage of the wall.
#include "plugins/report/coverage.h"

#include <algorithm>

#include "core/layers/halve.h"
#include "plugins/report/true_gaps.h"

namespace prismesh {

std::vector<Coverage> layer_coverage(Context& ctx) {
  SurfaceMesh& m = ctx.surface;
  const GrowthCurves& C = ctx.curves;
  const GrowthLaw& law = ctx.law;
  auto corner = OpenMesh::getProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
  auto patch = OpenMesh::getProperty<OpenMesh::FaceHandle, int>(m, prop::patch);
  std::vector<Coverage> out(1 + ctx.patch_names.size());
  for (size_t p = 0; p < ctx.patch_names.size(); ++p) out[1 + p].patch = ctx.patch_names[p];
  std::vector<long> faces(out.size(), 0), full(out.size(), 0);
  const double total = law.total();
  const std::vector<char> gap =
      faces_in_true_gaps(m, 2 * total + (law.n > 0 ? total - law.height(law.n - 1) : 0));
  for (auto f : m.faces()) {
    if (mirror_face(ctx, f)) continue;  // a half model's mirror image (core/layers/halve.h)
    bool at_full = true, stopped = false;
    double ratio = 0, least = 1;
    for (auto h : m.fh_range(f)) {
      const int c = corner[h];
      at_full &= C.points[c] == law.n && C.scale[c] == 1.0;
      stopped |= C.points[c] < law.n;
      const double r = total > 0 ? law.reduced(C.scale[c]).height(C.points[c]) / total : 1;
      ratio += r / 3, least = std::min(least, r);
    }
    auto v = m.fv_range(f).begin();
    const Vec3 a = point(m, *v), b = point(m, *++v), c = point(m, *++v);
    const double area = 0.5 * triangle_normal(a, b, c).norm();
    for (const size_t k : {size_t{0}, static_cast<size_t>(1 + patch[f])}) {
      Coverage& s = out[k];
      s.area += area;
      s.area_full += at_full ? area : 0;
      s.area_stopped += stopped ? area : 0;
      s.area_gap += gap[f.idx()] ? area : 0;
      s.mean_ratio += ratio * area;
      s.min_ratio = std::min(s.min_ratio, least);
      ++faces[k];
      full[k] += at_full;
    }
  }
  for (size_t k = 0; k < out.size(); ++k) {
    Coverage& s = out[k];
    if (s.area > 0)
      s.area_full /= s.area, s.area_stopped /= s.area, s.mean_ratio /= s.area, s.area_gap /= s.area;
    s.faces_full = faces[k] ? static_cast<double>(full[k]) / faces[k] : 0;
  }
  return out;
}

}  // namespace prismesh
