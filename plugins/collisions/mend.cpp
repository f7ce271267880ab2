// prismesh — the mending rounds.
#include "plugins/collisions/mend.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/errors.h"
#include "core/face_index.h"
#include "plugins/smooth_normals/laplacian.h"

namespace prismesh {
namespace {

Vec3 wall_normal(const SurfaceMesh& m, int v) {
  Vec3 n = Vec3::Zero();
  for (auto f : m.vf_range(m.vertex_handle(v))) n += face_normal(m, f);
  return n.normalized();
}

// The sides of x are within `rings` rings of each other and face the same way.
bool contiguous(const SurfaceMesh& m, const Fault& x, int rings, std::vector<int>& stamp, int& id) {
  if (x.b.empty()) return true;
  for (int a : x.a) {
    std::vector<int> ring = {a};
    stamp[a] = ++id;
    grow_rings(m, ring, rings, [&](int u) {
      if (stamp[u] == id) return false;
      stamp[u] = id;
      return true;
    });
    const Vec3 na = wall_normal(m, a);
    for (int b : x.b)
      if (stamp[b] == id && na.dot(wall_normal(m, b)) > 0) return true;
  }
  return false;
}

std::string where(const Context& ctx, const Faults& f) {
  const std::vector<Fault>& l =
      !f.crossings.empty() ? f.crossings : (!f.folds.empty() ? f.folds : f.invalid);
  const int v = l.front().a.front();
  std::ostringstream o;
  o << "near node " << v << " at " << to_string(point(ctx.surface, ctx.surface.vertex_handle(v)))
    << ": layers still collide (" << f.crossings.size() << " crossing curves, " << f.folds.size()
    << " envelope folds, " << f.invalid.size() << " invalid cells";
  if (l.front().cell >= 0) {
    const auto [t, c] = cell_of(ctx.mesh, l.front().cell);
    const CellInfo& i = ctx.mesh.info[static_cast<int>(t)][c];
    o << "; first: " << name(i.kind) << " " << name(t) << " in layer " << i.layer;
    if (i.node_class >= 0) o << " of a " << name(static_cast<NodeClass>(i.node_class));
  }
  o << ")";
  return o.str();
}

int layer_of(const VolumeMesh& M, long cell) {
  const auto [t, c] = cell_of(M, cell);
  return M.info[static_cast<int>(t)][c].layer;
}

// Takes the stretch off the curves of the nodes to reduce that have one, and drops those nodes
// from this round's reduction.
void unstretch(GrowthCurves& C, std::vector<char>& reduce) {
  std::vector<char> taken(reduce.size(), 0);
  for (int j = 0; j < C.size(); ++j)
    if (reduce[C.base[j]] && !C.unstretched[j] && C.stretch[j] > 1)
      C.unstretched[j] = 1, taken[C.base[j]] = 1;
  for (size_t v = 0; v < reduce.size(); ++v)
    if (taken[v]) reduce[v] = 0;
}

}  // namespace

MendResult mend_layers(Context& ctx, const MendOptions& o, const std::function<Faults()>& find) {
  const SurfaceMesh& m = ctx.surface;
  const int nodes = static_cast<int>(m.n_vertices());
  const Reduction& r = o.reduction;
  std::vector<double> s = node_scales(ctx);
  std::vector<int> tries(nodes, 0), stamp(nodes, 0);
  // The layers each node may keep: N until the last resort stops it (ALGORITHM.md Sec. 9).
  std::vector<int> keep(nodes, ctx.law.n);
  int stamp_id = 0;
  const std::vector<char> single = single_curve_nodes(ctx);
  MendResult out;
  for (;; ++out.rounds) {
    const Faults f = find();
    if (out.rounds == 0)
      out.crossings = static_cast<long>(f.crossings.size()),
      out.folds = static_cast<long>(f.folds.size()),
      out.invalid = static_cast<long>(f.invalid.size());
    if (f.empty()) break;
    // Past the rounds, every node of every fault keeps no layers: each such round leaves one
    // more node bare, and a wall with no layers has no fault (it is a valid surface).
    const bool exhausted = out.rounds >= r.rounds;
    std::vector<char> smooth(nodes, 0), reduce(nodes, 0);
    std::vector<int> stop(nodes, ctx.law.n + 1);  // a node's new layer count, where it stops
    for (const auto* list : {&f.crossings, &f.folds, &f.invalid})
      for (const Fault& x : *list) {
        if (exhausted) {
          for (const auto* side : {&x.a, &x.b})
            for (int v : *side) stop[v] = 0;
          continue;
        }
        // Smoothing first, while some of the fault's directions may move: the single-curve ones
        // with tries left (a ridge's group directions stay). On real CAD most invalid prisms
        // join a convex ridge node to a concave one across a narrow face, so waiting for all of
        // a fault's nodes to be movable reduced them all.
        bool movable = false;
        for (const auto* side : {&x.a, &x.b})
          for (int v : *side) movable |= single[v] && tries[v] < o.smooth_tries;
        if (movable && contiguous(m, x, o.contiguous_rings, stamp, stamp_id)) {
          for (const auto* side : {&x.a, &x.b})
            for (int v : *side) smooth[v] |= single[v] && tries[v] < o.smooth_tries;
          continue;
        }
        // An invalid cell's nodes that cannot be reduced further stop just below it.
        const int below = x.cell >= 0 ? layer_of(ctx.mesh, x.cell) - 1 : -1;
        for (const auto* side : {&x.a, &x.b}) {
          if (side == &x.b && list == &f.crossings) continue;
          for (int v : *side) {
            if (s[v] > r.min_scale) {
              reduce[v] = 1;
              continue;
            }
            // At the smallest scale and still at fault: fewer layers, the most that may mend
            // it (0.6 of them a round for a crossing or a fold, whose layer is not known).
            const int k = below >= 0 ? below : keep[v] * 3 / 5;
            if (keep[v] > 0) stop[v] = std::min(stop[v], std::clamp(k, 0, keep[v] - 1));
          }
        }
      }
    // A stretched curve at fault loses its stretch before any height (least damage).
    unstretch(ctx.curves, reduce);
    std::vector<VH> seeds;
    bool reduced = false, stopped = false;
    for (int v = 0; v < nodes; ++v) {
      if (smooth[v]) seeds.push_back(m.vertex_handle(v)), ++tries[v];
      if (stop[v] < keep[v]) keep[v] = stop[v], stopped = true;
      if (!reduce[v]) continue;
      // Down to the smallest scale and no further (by factor alone 0.7^11 = 0.0198 stepped past
      // 0.02); a node still at fault there is stopped instead.
      s[v] = std::max(s[v] * r.factor, r.min_scale), reduced = true;
    }
    if (exhausted && !stopped)  // every node of the faults is bare already: cannot happen
      throw GeometryError(where(ctx, f) + " with no layers left there");
    if (!seeds.empty())
      out.moves +=
          smooth_directions(ctx, with_rings(m, single, seeds, o.rings), o.iterations, o.visibility);
    if (reduced) apply_scales(ctx, s, r.grade);
    if (stopped) {
      GrowthCurves& C = ctx.curves;
      for (int j = 0; j < C.size(); ++j) C.limit[j] = std::min(C.limit[j], keep[C.base[j]]);
    }
    rebuild_layers(ctx);
  }
  for (int t : tries) out.nodes_smoothed += t > 0;
  for (double x : node_scales(ctx))
    out.min_scale = std::min(out.min_scale, x), out.nodes_reduced += x < 1;
  const GrowthCurves& C = ctx.curves;
  std::vector<char> short_node(nodes, 0);
  for (int j = 0; j < C.size(); ++j)
    if (C.points[j] < ctx.law.n)
      out.layers_removed += ctx.law.n - C.points[j], short_node[C.base[j]] = 1;
  for (char c : short_node) out.nodes_stopped += c;
  return out;
}

std::string stopped_summary(const MendResult& m) {
  return "last resort: layers stopped short at " + std::to_string(m.nodes_stopped) + " nodes (" +
         std::to_string(m.layers_removed) +
         " curve layers fewer; the report's layers.area_stopped gives the wall's share)";
}

}  // namespace prismesh
