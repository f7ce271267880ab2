// prismesh — stage collisions: boundary layers that meet (bodies close together, thin walls,
// narrow gaps, deep concave corners; paper Sec. II-E, ALGORITHM.md Sec. 6). Each round finds the
// faults of the layer mesh (curves crossing elements of another part of the front, envelope
// folds, invalid cells) and fixes them by their kind:
// - contiguous (one front folding on itself: the two sides are within a few rings on the wall
//   and face the same way): Laplacian smoothing of the growth directions over the region and a
//   ring of neighbours, visibility kept;
// - non-contiguous (two fronts), or contiguous where smoothing has had its tries: the total
//   height of the curves involved is reduced, graded to their neighbours, N layers kept.
// The layers are rebuilt and everything re-checked until nothing is wrong, so the stage ends
// with a valid layer mesh whose fronts stop `gap` outer layers apart, or fails naming the place.
#include <cstdio>
#include <sstream>

#include "core/errors.h"
#include "core/stage.h"
#include "plugins/collisions/crossings.h"
#include "plugins/heights/rebuild.h"
#include "plugins/smooth_normals/laplacian.h"

namespace prismesh {
namespace {

std::string format_g(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

class Collisions : public Stage {
 public:
  explicit Collisions(Params& p) {
    gap_ = p.number("gap", 1.0, "clearance kept beyond each curve, in outer-layer thicknesses",
                    Range::non_negative());
    r_ = Reduction::read(p, "colliding curves", 60);
    tries_ = p.integer("smooth_tries", 3,
                       "smoothing rounds a node of a folding front gets before its height is "
                       "reduced instead (0: reduce only)",
                       Range{0, 100});
    contiguous_rings_ =
        p.integer("contiguous_rings", 4,
                  "a fault is contiguous if its sides are within this many rings", Range{0, 100});
    rings_ = p.integer("rings", 1, "neighbour rings smoothed around a fold", Range{0, 20});
    iterations_ =
        p.integer("iterations", 10, "Laplacian iterations per smoothing round", Range{1, 1000});
    margin_ = p.number("visibility", 0.1, "smallest dot product kept with every face",
                       Range{0, 1, true, true});
  }
  std::vector<std::string> needs() const override { return {"envelope"}; }
  std::vector<std::string> provides() const override { return {"collisions"}; }

  void run(Context& ctx) override {
    const SurfaceMesh& m = ctx.surface;
    const int nodes = static_cast<int>(m.n_vertices());
    std::vector<double> s = node_scales(ctx);
    std::vector<int> tries(nodes, 0);
    const std::vector<char> single = single_curve_nodes(ctx);
    stamp_.assign(nodes, 0);
    long first[3] = {-1, -1, -1}, moves = 0;
    int round = 0;
    for (;; ++round) {
      const Faults f = find_faults(ctx, gap_);
      if (round == 0)
        first[0] = static_cast<long>(f.crossings.size()),
        first[1] = static_cast<long>(f.folds.size()),
        first[2] = static_cast<long>(f.invalid.size());
      if (f.empty()) break;
      if (round == r_.rounds)
        throw GeometryError(where(ctx, f) + " after " + std::to_string(r_.rounds) + " rounds");
      std::vector<char> smooth(nodes, 0), reduce(nodes, 0);
      for (const auto* list : {&f.crossings, &f.folds, &f.invalid})
        for (const Fault& x : *list) {
          // Smoothing can only unfold a front whose directions may all move.
          bool movable = true;
          for (const auto* side : {&x.a, &x.b})
            for (int v : *side) movable &= single[v] && tries[v] < tries_;
          if (movable && contiguous(ctx, x)) {
            for (const auto* side : {&x.a, &x.b})
              for (int v : *side) smooth[v] = 1;
            continue;
          }
          // A crossing curve is shortened itself; the other front's curves are shortened
          // where they cross in turn, so a curve already short is not cut again by its
          // neighbours' crossings.
          for (int v : x.a) reduce[v] = 1;
          if (list != &f.crossings)
            for (int v : x.b) reduce[v] = 1;
        }
      std::vector<VH> seeds;
      bool reduced = false;
      for (int v = 0; v < nodes; ++v) {
        if (smooth[v]) seeds.push_back(m.vertex_handle(v)), ++tries[v];
        if (reduce[v] && (reduced = true, s[v] *= r_.factor) < r_.min_scale)
          throw GeometryError(where(ctx, f) + " even at " + format_g(r_.min_scale) +
                              " of the layer height");
      }
      if (!seeds.empty())
        moves += smooth_directions(ctx, with_rings(m, single, seeds, rings_), iterations_, margin_);
      if (reduced) apply_scales(ctx, s, r_.grade);
      rebuild_layers(ctx);
    }
    report(ctx, round, first, tries, moves);
  }

 private:
  // The sides of x are within contiguous_rings_ rings of each other and face the same way.
  bool contiguous(const Context& ctx, const Fault& x) {
    if (x.b.empty()) return true;
    const SurfaceMesh& m = ctx.surface;
    for (int a : x.a) {
      ++stamp_id_;
      std::vector<int> ring = {a};
      stamp_[a] = stamp_id_;
      for (int r = 0; r < contiguous_rings_; ++r)
        for (size_t i = 0, n = ring.size(); i < n; ++i)
          for (auto u : m.vv_range(m.vertex_handle(ring[i])))
            if (stamp_[u.idx()] != stamp_id_) stamp_[u.idx()] = stamp_id_, ring.push_back(u.idx());
      const Vec3 na = wall_normal(m, a);
      for (int b : x.b)
        if (stamp_[b] == stamp_id_ && na.dot(wall_normal(m, b)) > 0) return true;
    }
    return false;
  }

  static Vec3 wall_normal(const SurfaceMesh& m, int v) {
    Vec3 n = Vec3::Zero();
    for (auto f : m.vf_range(m.vertex_handle(v))) n += face_normal(m, f);
    return n.normalized();
  }

  static std::string where(const Context& ctx, const Faults& f) {
    const std::vector<Fault>& l =
        !f.crossings.empty() ? f.crossings : (!f.folds.empty() ? f.folds : f.invalid);
    const int v = l.front().a.front();
    std::ostringstream o;
    o << "near node " << v << " at " << to_string(point(ctx.surface, ctx.surface.vertex_handle(v)))
      << ": layers still collide (" << f.crossings.size() << " crossing curves, " << f.folds.size()
      << " envelope folds, " << f.invalid.size() << " invalid cells)";
    return o.str();
  }

  void report(Context& ctx, int round, const long first[3], const std::vector<int>& tries,
              long moves) const {
    const std::vector<double> s = node_scales(ctx);
    double smin = 1;
    long scaled = 0, smoothed = 0;
    for (double x : s) smin = std::min(smin, x), scaled += x < 1;
    for (int t : tries) smoothed += t > 0;
    Json& r = ctx.report["collisions"];
    r["rounds"] = Json(round);
    r["crossing_curves_first_round"] = Json(first[0]);
    r["envelope_folds_first_round"] = Json(first[1]);
    r["invalid_cells_first_round"] = Json(first[2]);
    r["nodes_smoothed"] = Json(smoothed);
    r["smoothing_moves"] = Json(moves);
    r["nodes_reduced"] = Json(scaled);
    r["min_height_ratio"] = Json(smin);
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "%ld crossing curves, %ld envelope folds, %ld invalid cells; %d rounds; %ld "
                  "nodes smoothed, %ld reduced (min height ratio %.3g)",
                  first[0], first[1], first[2], round, smoothed, scaled, smin);
    ctx.out() << "      " << buf << "\n";
  }

  double gap_, margin_;
  Reduction r_;
  int tries_, contiguous_rings_, rings_, iterations_;
  std::vector<int> stamp_;
  int stamp_id_ = 0;
};

}  // namespace

PRISMESH_STAGE(Collisions, "collisions",
               "find crossing fronts (alternating digital tree) and invalid cells; smooth folds, "
               "reduce the local height where fronts meet");

}  // namespace prismesh
