// prismesh — first layer heights.
#include "plugins/report/first_heights.h"

#include <algorithm>

namespace prismesh {

FirstHeights first_heights(const Context& ctx) {
  const GrowthCurves& C = ctx.curves;
  const std::vector<Vec3>& P = ctx.mesh.points;
  FirstHeights h;
  double sum = 0;
  for (int j = 0; j < C.size(); ++j) {
    if (C.points[j] < 1) continue;
    const double d = (P[C.vertex(j, 1)] - P[C.vertex(j, 0)]).norm();
    h.min = h.curves ? std::min(h.min, d) : d;
    h.max = h.curves ? std::max(h.max, d) : d;
    sum += d, ++h.curves;
  }
  if (h.curves) h.mean = sum / h.curves;
  return h;
}

}  // namespace prismesh
