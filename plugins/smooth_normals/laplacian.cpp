// prismesh — Laplacian smoothing of growth directions.
#include "plugins/smooth_normals/laplacian.h"

#include <algorithm>

#include "core/geometry/node_normal.h"

namespace prismesh {

std::vector<char> single_curve_nodes(Context& ctx) {
  auto set =
      OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(ctx.surface, prop::normal_set);
  std::vector<char> single(ctx.surface.n_vertices());
  for (auto v : ctx.surface.vertices()) single[v.idx()] = set[v].curves.size() == 1;
  return single;
}

std::vector<VH> with_rings(const SurfaceMesh& m, const std::vector<char>& single,
                           std::vector<VH> region, int rings) {
  std::vector<char> in(m.n_vertices(), 0);
  std::vector<VH> kept;
  for (VH v : region)
    if (!in[v.idx()]) in[v.idx()] = 1, kept.push_back(v);
  region.swap(kept);
  for (int r = 0; r < rings; ++r) {
    const size_t n = region.size();
    for (size_t i = 0; i < n; ++i)
      for (auto u : m.vv_range(region[i]))
        if (!in[u.idx()] && single[u.idx()]) in[u.idx()] = 1, region.push_back(u);
  }
  std::sort(region.begin(), region.end(), [](VH a, VH b) { return a.idx() < b.idx(); });
  return region;
}

long smooth_directions(Context& ctx, const std::vector<VH>& region, int iterations, double margin) {
  SurfaceMesh& m = ctx.surface;
  auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
  long moved = 0;
  std::vector<Vec3> next(region.size());
  std::vector<Vec3> fn;
  for (int it = 0; it < iterations; ++it) {
    for (size_t i = 0; i < region.size(); ++i) {
      const VH v = region[i];
      Vec3 sum = ctx.curves.direction[set[v].curves[0]];
      for (auto u : m.vv_range(v))
        if (set[u].curves.size() == 1) sum += ctx.curves.direction[set[u].curves[0]];
      next[i] = sum.normalized();
    }
    for (size_t i = 0; i < region.size(); ++i) {
      const VH v = region[i];
      fn.clear();
      for (auto f : m.vf_range(v)) fn.push_back(face_normal(m, f).normalized());
      const int c = set[v].curves[0];
      if (visibility(next[i], fn) >
          std::max(margin, std::min(0.5, visibility(ctx.curves.direction[c], fn)))) {
        moved += next[i] != ctx.curves.direction[c];
        ctx.curves.direction[c] = next[i];
        set[v].directions[0] = next[i];
      }
    }
  }
  return moved;
}

}  // namespace prismesh
