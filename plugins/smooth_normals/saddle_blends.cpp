// prismesh — blend-normal smoothing at saddles.
#include "plugins/smooth_normals/saddle_blends.h"

#include <algorithm>
#include <map>

#include "core/layers/laplacian.h"

namespace prismesh {

SaddleSmoothing smooth_saddle_blends(Context& ctx, int rings, int iterations, double margin) {
  SurfaceMesh& m = ctx.surface;
  auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
  auto kind = OpenMesh::getProperty<OpenMesh::EdgeHandle, EdgeKind>(m, prop::edge_kind);
  auto corner = OpenMesh::getProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
  auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
  // The ridge nodes near a saddle, breadth first along convex ridges.
  std::vector<char> in(m.n_vertices(), 0);
  std::vector<VH> region;
  for (auto v : m.vertices())
    if (ctx.templates.of(cls[v])->smooths_ridges()) in[v.idx()] = 1, region.push_back(v);
  SaddleSmoothing out;
  if (region.empty()) return out;
  for (int r = 0; r < rings; ++r)
    for (size_t i = 0, n = region.size(); i < n; ++i)
      for (auto h : m.voh_range(region[i])) {
        const VH u = m.to_vertex_handle(h);
        if (kind[m.edge_handle(h)] == EdgeKind::convex_ridge && !in[u.idx()] &&
            set[u].curves.size() == 2)
          in[u.idx()] = 1, region.push_back(u);
      }
  // Same-side neighbours along each ridge edge inside the region: the face left of h0 uses
  // corner[prev(h0)] at from(h0) and corner[h0] at to(h0); likewise on the right with h1.
  std::map<int, std::vector<int>> links;
  std::map<int, std::vector<Vec3>> faces;  // unit normals of the faces using each curve
  for (VH v : region)
    for (auto h : m.vih_range(v))
      faces[corner[h]].push_back(face_normal(m, m.face_handle(h)).normalized());
  for (auto e : m.edges()) {
    if (kind[e] != EdgeKind::convex_ridge) continue;
    auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
    if (!in[m.from_vertex_handle(h0).idx()] || !in[m.to_vertex_handle(h0).idx()]) continue;
    for (auto [a, b] : {std::pair{corner[m.prev_halfedge_handle(h0)], corner[h0]},
                        std::pair{corner[h1], corner[m.prev_halfedge_handle(h1)]}}) {
      if (a == b) continue;
      links[a].push_back(b);
      links[b].push_back(a);
    }
  }
  std::vector<Vec3>& d = ctx.curves.direction;
  std::vector<std::pair<int, Vec3>> next;
  for (int it = 0; it < iterations; ++it) {
    next.clear();
    for (const auto& [c, nb] : links) {
      Vec3 sum = d[c];
      for (int b : nb) sum += d[b];
      next.push_back({c, sum.normalized()});
    }
    for (const auto& [c, n] : next) {
      const auto& fn = faces[c];
      if (better_direction(n, d[c], fn, margin)) {
        out.moves += n != d[c];
        d[c] = n;
      }
    }
  }
  // The node sets carry the group directions too.
  for (VH v : region)
    for (size_t k = 0; k < set[v].curves.size(); ++k) set[v].directions[k] = d[set[v].curves[k]];
  out.curves = static_cast<long>(links.size());
  return out;
}

}  // namespace prismesh
