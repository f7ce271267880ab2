// prismesh — fan construction.
#include "plugins/blend/fans.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/errors.h"
#include "core/geometry/cell_aspect.h"
#include "core/union_find.h"

namespace prismesh {
EndCurves end_curves(const SurfaceMesh& m, CornerCurves& corner, OpenMesh::EdgeHandle e) {
  auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
  return {{{corner[m.prev_halfedge_handle(h0)], corner[h1]},
           {corner[h0], corner[m.prev_halfedge_handle(h1)]}}};
}

FanSummary build_fans(Context& ctx, const BlendTemplate& ridge, double H, double h1,
                      double max_aspect) {
  SurfaceMesh& m = ctx.surface;
  auto corner = OpenMesh::getProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
  auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
  auto fan = OpenMesh::getOrMakeProperty<OpenMesh::EdgeHandle, EdgeFan>(m, prop::edge_fan);
  GrowthCurves& C = ctx.curves;
  const int ne = static_cast<int>(m.n_edges());
  // End curves of each edge: at end k, the curve of face(h0) and of face(h1).
  std::vector<EndCurves> ends(ne);
  std::vector<bool> blended(ne);
  FanSummary s;
  for (auto e : m.edges()) {
    const EndCurves& x = ends[e.idx()] = end_curves(m, corner, e);
    blended[e.idx()] = x[0][0] != x[0][1] || x[1][0] != x[1][1];
    s.blended_edges += blended[e.idx()];
    fan[e] = EdgeFan{};
  }
  if (s.blended_edges == 0) return s;
  auto groups = [&](VH v) { return static_cast<int>(set[v].directions.size()); };
  // Chains: dividing edges joined at two-group nodes.
  UnionFind uf(ne);
  for (auto v : m.vertices()) {
    if (groups(v) != 2) continue;
    int first = -1;
    for (auto h : m.voh_range(v)) {
      EH e = m.edge_handle(h);
      const int end = m.from_vertex_handle(m.halfedge_handle(e, 0)) == v ? 0 : 1;
      if (ends[e.idx()][end][0] == ends[e.idx()][end][1]) continue;
      if (first < 0)
        first = e.idx();
      else
        uf.join(first, e.idx());
    }
  }
  // Fan size per chain: the largest the ridge template asks for at any dividing end, at most
  // the fewest whose first-layer cells keep OpenFOAM's aspect ratio within max_aspect at any
  // of the chain's dividing ends (cell_aspect.h).
  std::map<int, int> segments;
  std::map<int, int> most;
  for (auto e : m.edges()) {
    if (!blended[e.idx()]) continue;
    const int root = uf.find(e.idx());
    int& seg = segments[root];
    seg = std::max(seg, 1);
    int& limit = most.try_emplace(root, std::numeric_limits<int>::max()).first->second;
    const double edge_length = m.calc_edge_length(e);
    for (int end = 0; end < 2; ++end) {
      const auto& x = ends[e.idx()][end];
      if (x[0] == x[1]) continue;
      VH v = end == 0 ? m.from_vertex_handle(m.halfedge_handle(e, 0))
                      : m.to_vertex_handle(m.halfedge_handle(e, 0));
      double len = 0;
      int n = 0;
      for (auto u : m.vv_range(v)) len += (point(m, u) - point(m, v)).norm(), ++n;
      const double turn = C.turn(x[0], x[1]);
      seg = std::max(seg, ridge.fan_segments(turn, H, len / n));
      limit = std::min(limit, ridge_segments_within(edge_length / h1, turn, max_aspect));
    }
  }
  for (auto& [root, seg] : segments) {
    const int cap = most[root];
    if (seg > cap) seg = cap, ++s.capped_chains;
  }
  s.chains = static_cast<int>(segments.size());
  for (const auto& [root, seg] : segments) s.chains_by_segments[seg]++;

  // Fan curves. A two-group node has one fan (from group 0 to group 1) shared by its dividing
  // edges; at other nodes each dividing edge has its own.
  std::map<int, std::vector<int>> node_fan;
  auto make_fan = [&](VH v, int from, int to, int seg) {
    std::vector<int> f = {from};
    for (int j = 1; j < seg; ++j)
      f.push_back(C.add(v.idx(), slerp(C.direction[from], C.direction[to], double(j) / seg), 0));
    f.push_back(to);
    s.fan_curves += seg - 1;
    return f;
  };
  for (auto e : m.edges()) {
    if (!blended[e.idx()]) continue;
    const int seg = segments[uf.find(e.idx())];
    EdgeFan& F = fan[e];
    for (int end = 0; end < 2; ++end) {
      const auto& x = ends[e.idx()][end];
      VH v = end == 0 ? m.from_vertex_handle(m.halfedge_handle(e, 0))
                      : m.to_vertex_handle(m.halfedge_handle(e, 0));
      if (x[0] == x[1]) {
        F.seq[end] = {x[0]};
      } else if (groups(v) == 2) {
        auto it = node_fan.find(v.idx());
        if (it == node_fan.end())
          it =
              node_fan.emplace(v.idx(), make_fan(v, set[v].curves[0], set[v].curves[1], seg)).first;
        std::vector<int> f = it->second;
        if (static_cast<int>(f.size()) != seg + 1)
          throw GeometryError("fan sizes disagree at node " + std::to_string(v.idx()));
        if (f.front() != x[0]) std::reverse(f.begin(), f.end());
        F.seq[end] = f;
      } else {
        F.seq[end] = make_fan(v, x[0], x[1], seg);
      }
    }
  }
  return s;
}

}  // namespace prismesh
