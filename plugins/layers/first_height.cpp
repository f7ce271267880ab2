// prismesh — the least first height for the first cells' aspect ratio.
#include "plugins/layers/first_height.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/cell_aspect.h"
#include "core/layers/fans.h"

namespace prismesh {
namespace {

constexpr double kLeastTurn = 10 * M_PI / 180;

}  // namespace

double aspect_first_height(SurfaceMesh& m, const GrowthCurves& C, double bound) {
  auto corner = OpenMesh::getProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
  double least = 0;
  for (auto f : m.faces()) {
    auto v = m.fv_range(f).begin();
    const Vec3 a = point(m, *v), b = point(m, *++v), c = point(m, *++v);
    least = std::max(least, prism_least_height(a, b, c, bound));
  }
  // A blended edge's first-layer cells at their best angle, up to the larger turn between the
  // two curves at an end. Blends that turn less than kLeastTurn are slivers at any height a
  // layer can have, and do not raise it.
  for (auto e : m.edges()) {
    if (m.is_boundary(e)) continue;
    double turn = 0;
    for (const auto& x : end_curves(m, corner, e))
      if (x[0] != x[1]) turn = std::max(turn, C.turn(x[0], x[1]));
    if (turn >= kLeastTurn)
      least = std::max(least, ridge_least_height(m.calc_edge_length(e), turn, bound));
  }
  return least;
}

}  // namespace prismesh
