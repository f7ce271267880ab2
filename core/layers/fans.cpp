// prismesh — fan construction.
#include "core/layers/fans.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include "core/errors.h"
#include "core/geometry/cell_aspect.h"
#include "core/union_find.h"

namespace prismesh {
EndCurves end_curves(const SurfaceMesh& m, CornerCurves& corner, OpenMesh::EdgeHandle e) {
  auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
  return {{{corner[m.prev_halfedge_handle(h0)], corner[h1]},
           {corner[h0], corner[m.prev_halfedge_handle(h1)]}}};
}

namespace {

using Ends = std::vector<EndCurves>;

VH end_node(const SurfaceMesh& m, EH e, int end) {
  return end == 0 ? m.from_vertex_handle(m.halfedge_handle(e, 0))
                  : m.to_vertex_handle(m.halfedge_handle(e, 0));
}

// Chains: dividing edges joined at two-group nodes (their one fan is shared).
UnionFind chains(const SurfaceMesh& m, const Ends& ends, const std::vector<int>& groups) {
  UnionFind uf(static_cast<int>(m.n_edges()));
  for (auto v : m.vertices()) {
    if (groups[v.idx()] != 2) continue;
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
  return uf;
}

// Fan size per chain (by its root): the most the templates of its dividing ends ask for, at
// most the least cap of their templates, and at most the fewest whose first-layer cells keep
// OpenFOAM's aspect ratio within max_aspect at any of the chain's dividing ends (cell_aspect.h).
std::map<int, int> chain_segments(Context& ctx, const Ends& ends, const std::vector<bool>& blended,
                                  UnionFind& uf, double H, double h1, double max_aspect,
                                  FanSummary& s) {
  SurfaceMesh& m = ctx.surface;
  auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
  auto tmpl = [&](VH v) { return ctx.templates.of(cls[v]); };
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
      const VH v = end_node(m, e, end);
      double len = 0;
      int n = 0;
      for (auto u : m.vv_range(v)) len += (point(m, u) - point(m, v)).norm(), ++n;
      const double turn = ctx.curves.turn(x[0], x[1]);
      seg = std::max(seg, tmpl(v)->fan_segments(turn, H, len / n));
      limit = std::min({limit, tmpl(v)->max_fan_segments(),
                        ridge_segments_within(edge_length / h1, turn, max_aspect)});
    }
  }
  // A ridge lying in a half model's symmetry plane (both ends on it: read_surface refuses any
  // other wall edge that touches it) is cut by the plane along its middle fan curve, which
  // place_points keeps in the plane: an even fan has one, so no blend cell crosses the plane.
  std::set<int> in_plane;
  const SymmetryPlane& P = ctx.symmetry;
  if (P.active())
    for (auto e : m.edges()) {
      const auto h = m.halfedge_handle(e, 0);
      if (blended[e.idx()] && P.holds(point(m, m.from_vertex_handle(h))) &&
          P.holds(point(m, m.to_vertex_handle(h))))
        in_plane.insert(uf.find(e.idx()));
    }
  for (auto& [root, seg] : segments) {
    const int cap = most[root];
    if (seg > cap) seg = cap, ++s.capped_chains;
    if (in_plane.count(root) && seg % 2) seg += seg + 1 <= cap || seg == 1 ? 1 : -1;
  }
  s.chains = static_cast<int>(segments.size());
  for (const auto& [root, seg] : segments) s.chains_by_segments[seg]++;
  return segments;
}

// Fan curves into prop::edge_fan. A two-group node has one fan (from group 0 to group 1) shared
// by its dividing edges; at other nodes each dividing edge has its own.
void add_fans(Context& ctx, const Ends& ends, const std::vector<bool>& blended, UnionFind& uf,
              std::map<int, int>& segments, FanSummary& s) {
  SurfaceMesh& m = ctx.surface;
  auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
  auto fan = OpenMesh::getProperty<OpenMesh::EdgeHandle, EdgeFan>(m, prop::edge_fan);
  GrowthCurves& C = ctx.curves;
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
      const VH v = end_node(m, e, end);
      if (x[0] == x[1]) {
        F.seq[end] = {x[0]};
      } else if (set[v].directions.size() == 2) {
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
}

}  // namespace

FanSummary build_fans(Context& ctx, double H, double h1, double max_aspect) {
  SurfaceMesh& m = ctx.surface;
  auto corner = OpenMesh::getProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
  auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
  auto fan = OpenMesh::getOrMakeProperty<OpenMesh::EdgeHandle, EdgeFan>(m, prop::edge_fan);
  // End curves of each edge: at end k, the curve of face(h0) and of face(h1).
  Ends ends(m.n_edges());
  std::vector<bool> blended(m.n_edges());
  FanSummary s;
  for (auto e : m.edges()) {
    const EndCurves& x = ends[e.idx()] = end_curves(m, corner, e);
    blended[e.idx()] = x[0][0] != x[0][1] || x[1][0] != x[1][1];
    s.blended_edges += blended[e.idx()];
    fan[e] = EdgeFan{};
  }
  if (s.blended_edges == 0) return s;
  std::vector<int> groups(m.n_vertices());
  for (auto v : m.vertices()) groups[v.idx()] = static_cast<int>(set[v].directions.size());
  UnionFind uf = chains(m, ends, groups);
  std::map<int, int> segments = chain_segments(ctx, ends, blended, uf, H, h1, max_aspect, s);
  add_fans(ctx, ends, blended, uf, segments, s);
  return s;
}

}  // namespace prismesh
