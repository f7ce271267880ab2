// prismesh — the mending rounds.
#include "core/layers/mend.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/errors.h"
#include "core/face_index.h"
#include "core/layers/laplacian.h"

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

// What one round does at each node.
struct Plan {
  std::vector<char> smooth, reduce;
  std::vector<int> stop;  // a node's new layer count, where it stops (N + 1: it does not)
};

// The state of the rounds: each node's height scale, smoothing tries and the layers it may keep
// (N until the last resort stops it, ALGORITHM.md Sec. 9).
class Mender {
 public:
  Mender(Context& ctx, const MendOptions& o)
      : ctx_(ctx),
        m_(ctx.surface),
        o_(o),
        nodes_(static_cast<int>(m_.n_vertices())),
        s_(node_scales(ctx)),
        tries_(nodes_, 0),
        stamp_(nodes_, 0),
        keep_(nodes_, ctx.law.n),
        single_(single_curve_nodes(ctx)) {}

  // Each fault's mend (Sec. II-E): past the rounds (`exhausted`), every node of it keeps no
  // layers: each such round leaves one more node bare, and a wall with no layers has no fault.
  Plan plan(const Faults& f, bool exhausted) {
    Plan p{std::vector<char>(nodes_, 0), std::vector<char>(nodes_, 0),
           std::vector<int>(nodes_, ctx_.law.n + 1)};
    for (const auto* list : {&f.crossings, &f.folds, &f.invalid})
      for (const Fault& x : *list) {
        if (exhausted) {
          for (const auto* side : {&x.a, &x.b})
            for (int v : *side) p.stop[v] = 0;
        } else if (!smooth(x, p)) {
          reduce_or_stop(x, list == &f.crossings, p);
        }
      }
    return p;
  }

  // Whether the plan stops some node's layers short.
  bool stops(const Plan& p) const {
    for (int v = 0; v < nodes_; ++v)
      if (p.stop[v] < keep_[v]) return true;
    return false;
  }

  // Carries a plan out and rebuilds the layers.
  void apply(Plan& p) {
    // A stretched curve at fault loses its stretch before any height (least damage).
    unstretch(ctx_.curves, p.reduce);
    std::vector<VH> seeds;
    bool reduced = false, stopped = false;
    for (int v = 0; v < nodes_; ++v) {
      if (p.smooth[v]) seeds.push_back(m_.vertex_handle(v)), ++tries_[v];
      if (p.stop[v] < keep_[v]) keep_[v] = p.stop[v], stopped = true;
      if (!p.reduce[v]) continue;
      // Down to the smallest scale and no further (by factor alone 0.7^11 = 0.0198 stepped past
      // 0.02); a node still at fault there is stopped instead.
      s_[v] = std::max(s_[v] * o_.reduction.factor, o_.reduction.min_scale), reduced = true;
    }
    if (!seeds.empty())
      moves_ += smooth_directions(ctx_, with_rings(m_, single_, seeds, o_.rings), o_.iterations,
                                  o_.visibility);
    if (reduced) apply_scales(ctx_, s_, o_.reduction.grade);
    if (stopped) {
      GrowthCurves& C = ctx_.curves;
      for (int j = 0; j < C.size(); ++j) C.limit[j] = std::min(C.limit[j], keep_[C.base[j]]);
    }
    rebuild_layers(ctx_);
  }

  // The counts of what the rounds did.
  void summarize(MendResult& out) const {
    out.moves = moves_;
    for (int t : tries_) out.nodes_smoothed += t > 0;
    for (double x : node_scales(ctx_))
      out.min_scale = std::min(out.min_scale, x), out.nodes_reduced += x < 1;
    const GrowthCurves& C = ctx_.curves;
    std::vector<char> short_node(nodes_, 0);
    for (int j = 0; j < C.size(); ++j)
      if (C.points[j] < ctx_.law.n)
        out.layers_removed += ctx_.law.n - C.points[j], short_node[C.base[j]] = 1;
    for (char c : short_node) out.nodes_stopped += c;
  }

 private:
  // Smoothing first, while some of the fault's directions may move: the single-curve ones with
  // tries left (a ridge's group directions stay), if the fault is contiguous. On real CAD most
  // invalid prisms join a convex ridge node to a concave one across a narrow face, so waiting
  // for all of a fault's nodes to be movable reduced them all.
  bool smooth(const Fault& x, Plan& p) {
    bool movable = false;
    for (const auto* side : {&x.a, &x.b})
      for (int v : *side) movable |= single_[v] && tries_[v] < o_.smooth_tries;
    if (!movable || !contiguous(m_, x, o_.contiguous_rings, stamp_, stamp_id_)) return false;
    for (const auto* side : {&x.a, &x.b})
      for (int v : *side) p.smooth[v] |= single_[v] && tries_[v] < o_.smooth_tries;
    return true;
  }

  // Otherwise each node's height is reduced (a crossing's own curve only, not the other front's),
  // or, at the smallest scale and still at fault, the node keeps fewer layers: an invalid cell's
  // nodes stop just below it, a crossing's or a fold's (whose layer is not known) at 0.6 of
  // theirs a round.
  void reduce_or_stop(const Fault& x, bool crossing, Plan& p) const {
    const int below = x.cell >= 0 ? layer_of(ctx_.mesh, x.cell) - 1 : -1;
    for (const auto* side : {&x.a, &x.b}) {
      if (side == &x.b && crossing) continue;
      for (int v : *side) {
        if (s_[v] > o_.reduction.min_scale) {
          p.reduce[v] = 1;
          continue;
        }
        const int k = below >= 0 ? below : keep_[v] * 3 / 5;
        if (keep_[v] > 0) p.stop[v] = std::min(p.stop[v], std::clamp(k, 0, keep_[v] - 1));
      }
    }
  }

  Context& ctx_;
  const SurfaceMesh& m_;
  const MendOptions& o_;
  const int nodes_;
  std::vector<double> s_;
  std::vector<int> tries_, stamp_, keep_;
  int stamp_id_ = 0;
  const std::vector<char> single_;
  long moves_ = 0;
};

}  // namespace

MendResult mend_layers(Context& ctx, const MendOptions& o, const std::function<Faults()>& find) {
  Mender mender(ctx, o);
  MendResult out;
  for (;; ++out.rounds) {
    const Faults f = find();
    if (out.rounds == 0)
      out.crossings = static_cast<long>(f.crossings.size()),
      out.folds = static_cast<long>(f.folds.size()),
      out.invalid = static_cast<long>(f.invalid.size());
    if (f.empty()) break;
    char phase[160];
    std::snprintf(phase, sizeof phase,
                  "round %d: mending %zu crossing curves, %zu envelope folds, %zu invalid cells",
                  out.rounds + 1, f.crossings.size(), f.folds.size(), f.invalid.size());
    ctx.phase(phase);
    const bool exhausted = out.rounds >= o.reduction.rounds;
    Plan p = mender.plan(f, exhausted);
    if (exhausted && !mender.stops(p))  // every node of the faults is bare already: cannot be
      throw GeometryError(where(ctx, f) + " with no layers left there");
    mender.apply(p);
  }
  mender.summarize(out);
  return out;
}

std::string stopped_summary(const MendResult& m) {
  return "last resort: layers stopped short at " + std::to_string(m.nodes_stopped) + " nodes (" +
         std::to_string(m.layers_removed) +
         " curve layers fewer; the report's layers.area_stopped gives the wall's share)";
}

}  // namespace prismesh
