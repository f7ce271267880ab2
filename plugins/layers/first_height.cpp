// prismesh — the least first height for the first cells' aspect ratio.
#include "plugins/layers/first_height.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/geometry/cell_aspect.h"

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
  // A blended edge's first-layer cell at its best angle: ridge_cell_aspect(L / h, phi) = bound,
  // phi up to the larger turn between the two curves at an end. Blends that turn less than
  // kLeastTurn are slivers at any height a layer can have, and do not raise it.
  for (auto e : m.edges()) {
    if (m.is_boundary(e)) continue;
    auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
    double turn = 0;
    for (const auto& [x, y] : {std::pair{corner[m.prev_halfedge_handle(h0)], corner[h1]},
                               std::pair{corner[h0], corner[m.prev_halfedge_handle(h1)]}})
      if (x != y)
        turn = std::max(turn, std::acos(std::clamp(C.direction[x].dot(C.direction[y]), -1.0, 1.0)));
    if (turn < kLeastTurn) continue;
    const double phi = std::min(turn, kBestRidgeSegment);
    least = std::max(least, m.calc_edge_length(e) * ridge_cell_aspect(1, phi) / bound);
  }
  return least;
}

}  // namespace prismesh
