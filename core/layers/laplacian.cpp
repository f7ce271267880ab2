// prismesh — Laplacian smoothing of growth directions.
#include "core/layers/laplacian.h"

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
                           const std::vector<VH>& region, int rings) {
  std::vector<char> in(m.n_vertices(), 0);
  std::vector<int> ring;
  for (VH v : region)
    if (!in[v.idx()]) in[v.idx()] = 1, ring.push_back(v.idx());
  grow_rings(m, ring, rings, [&](int u) {
    if (in[u] || !single[u]) return false;
    in[u] = 1;
    return true;
  });
  std::sort(ring.begin(), ring.end());
  std::vector<VH> out;
  for (int v : ring) out.push_back(m.vertex_handle(v));
  return out;
}

bool better_direction(const Vec3& next, const Vec3& current, const std::vector<Vec3>& faces,
                      double margin) {
  return visibility(next, faces) > std::max(margin, std::min(0.5, visibility(current, faces)));
}

long smooth_directions(Context& ctx, const std::vector<VH>& region, int iterations, double margin) {
  SurfaceMesh& m = ctx.surface;
  auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
  auto corner = OpenMesh::getProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
  long moved = 0;
  std::vector<Vec3> next(region.size());
  std::vector<Vec3> fn;
  for (int it = 0; it < iterations; ++it) {
    for (size_t i = 0; i < region.size(); ++i) {
      const VH v = region[i];
      Vec3 sum = ctx.curves.direction[set[v].curves[0]];
      // A neighbour with several groups counts with the directions it grows on the two faces
      // beside the edge (corner[h] is to(h)'s curve in face(h)): the prisms v shares with it
      // stand on those, and leaving them out lets v turn against a ridge's side.
      for (auto h : m.voh_range(v)) {
        const VH u = m.to_vertex_handle(h);
        if (set[u].curves.size() == 1) {
          sum += ctx.curves.direction[set[u].curves[0]];
          continue;
        }
        const HH o = m.opposite_halfedge_handle(h);
        Vec3 d = Vec3::Zero();
        if (!m.is_boundary(h)) d += ctx.curves.direction[corner[h]];
        if (!m.is_boundary(o)) d += ctx.curves.direction[corner[m.prev_halfedge_handle(o)]];
        if (d.squaredNorm() > 0) sum += d.normalized();
      }
      next[i] = sum.normalized();
    }
    for (size_t i = 0; i < region.size(); ++i) {
      const VH v = region[i];
      fn.clear();
      for (auto f : m.vf_range(v)) fn.push_back(face_normal(m, f).normalized());
      const int c = set[v].curves[0];
      if (better_direction(next[i], ctx.curves.direction[c], fn, margin)) {
        moved += next[i] != ctx.curves.direction[c];
        ctx.curves.direction[c] = next[i];
        set[v].directions[0] = next[i];
      }
    }
  }
  return moved;
}

}  // namespace prismesh
