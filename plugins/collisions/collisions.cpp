// prismesh — stage collisions: boundary layers that meet (bodies close together, thin walls,
// narrow gaps, deep concave corners; paper Sec. II-E, ALGORITHM.md Sec. 6). Every growth curve,
// extended beyond its outer point by `gap` outer-layer thicknesses, is tested against the
// envelope and wall triangles not near its own node; candidates come from an alternating
// digital tree of the triangles' boxes. Where a curve crosses, the total height of the curves
// involved is reduced, graded to their neighbours, N layers kept, the layers rebuilt, and the
// test repeated until no curve crosses; so fronts stop about one outer layer apart.
#include <cstdio>
#include <sstream>

#include "core/errors.h"
#include "core/geometry/adt.h"
#include "core/stage.h"
#include "plugins/heights/rebuild.h"

namespace prismesh {
namespace {

class Collisions : public Stage {
 public:
  explicit Collisions(Params& p) {
    gap_ = p.number("gap", 1.0, "clearance kept beyond each curve, in outer-layer thicknesses",
                    Range::non_negative());
    r_ = Reduction::read(p, "colliding curves", 40);
  }
  std::vector<std::string> needs() const override { return {"envelope"}; }
  std::vector<std::string> provides() const override { return {"collisions"}; }

  void run(Context& ctx) override {
    long hits_first = -1;
    auto find = [&] {
      long hits = 0;
      std::vector<int> bad = colliding_nodes(ctx, &hits);
      if (hits_first < 0) hits_first = hits;
      return bad;
    };
    auto where = [&](const std::vector<int>& bad) {
      return "near node " + std::to_string(bad.front()) + " at " +
             to_string(point(ctx.surface, ctx.surface.vertex_handle(bad.front())));
    };
    const int round = reduce_until_clean(ctx, r_, find, where, "layers still collide");
    const std::vector<double> s = node_scales(ctx);
    double smin = 1;
    long scaled = 0;
    for (double x : s) smin = std::min(smin, x), scaled += x < 1;
    Json& r = ctx.report["collisions"];
    r["rounds"] = Json(round);
    r["crossing_curves_first_round"] = Json(hits_first);
    r["nodes_reduced"] = Json(scaled);
    r["min_height_ratio"] = Json(smin);
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%ld crossing curves; %d rounds; %ld nodes reduced (min height ratio %.3g)",
                  hits_first, round, scaled, smin);
    ctx.out() << "      " << buf << "\n";
  }

 private:
  std::vector<int> colliding_nodes(const Context& ctx, long* hits) const {
    const SurfaceMesh& m = ctx.surface;
    const VolumeMesh& M = ctx.mesh;
    const GrowthCurves& C = ctx.curves;
    const std::vector<int> base = point_bases(ctx);
    // Obstacles: the envelope and the wall.
    std::vector<std::array<int, 3>> tris = ctx.envelope;
    tris.insert(tris.end(), M.tris.begin(), M.tris.end());
    std::vector<Box> boxes(tris.size());
    Box all{Vec3::Constant(1e300), Vec3::Constant(-1e300)};
    for (size_t t = 0; t < tris.size(); ++t) {
      boxes[t] = Box::of(M.points[tris[t][0]], M.points[tris[t][1]], M.points[tris[t][2]]);
      all.lo = all.lo.cwiseMin(boxes[t].lo), all.hi = all.hi.cwiseMax(boxes[t].hi);
    }
    AlternatingDigitalTree adt(all);
    for (size_t t = 0; t < tris.size(); ++t) adt.insert(boxes[t], static_cast<int>(t));
    const double outer = ctx.law.height(ctx.law.n) - ctx.law.height(ctx.law.n - 1);
    std::vector<char> mark(m.n_vertices(), 0), near(m.n_vertices(), 0);
    std::vector<int> cand, ring;
    *hits = 0;
    for (int j = 0; j < C.size(); ++j) {
      const Vec3 p0 = M.points[C.base[j]];
      const Vec3 p1 = p0 + C.direction[j] * (C.scale[j] * (ctx.law.total() + gap_ * outer));
      // The node's own two rings touch its curve by construction.
      ring = {C.base[j]};
      for (int r = 0; r < 2; ++r)
        for (size_t i = 0, n = ring.size(); i < n; ++i)
          for (auto u : m.vv_range(m.vertex_handle(ring[i])))
            if (!near[u.idx()]) near[u.idx()] = 1, ring.push_back(u.idx());
      near[C.base[j]] = 1;
      cand.clear();
      adt.query({p0.cwiseMin(p1), p0.cwiseMax(p1)}, cand);
      bool hit = false;
      for (int t : cand) {
        const auto& T = tris[t];
        bool local = false;
        for (int k = 0; k < 3; ++k) local |= base[T[k]] < 0 || near[base[T[k]]];
        if (local) continue;
        if (!segment_crosses_triangle(p0, p1, M.points[T[0]], M.points[T[1]], M.points[T[2]]))
          continue;
        hit = true;
        for (int k = 0; k < 3; ++k)
          if (base[T[k]] >= 0) mark[base[T[k]]] = 1;
      }
      if (hit) mark[C.base[j]] = 1, ++*hits;
      for (int u : ring) near[u] = 0;
    }
    // Envelope triangles that cross each other without any curve crossing them (folds between
    // curves): both sides are reduced too, since TetGen needs a clean envelope.
    for (size_t t = 0; t < ctx.envelope.size(); ++t) {
      const auto& A = ctx.envelope[t];
      cand.clear();
      adt.query(boxes[t], cand);
      for (int u : cand) {
        if (u <= static_cast<int>(t) || u >= static_cast<int>(ctx.envelope.size())) continue;
        const auto& B = ctx.envelope[u];
        int shared = 0;
        for (int a : A)
          for (int b : B) shared += a == b;
        if (shared) continue;
        const std::array<Vec3, 3> PA = {M.points[A[0]], M.points[A[1]], M.points[A[2]]};
        const std::array<Vec3, 3> PB = {M.points[B[0]], M.points[B[1]], M.points[B[2]]};
        if (!triangles_intersect(PA, PB)) continue;
        ++*hits;
        for (int k = 0; k < 3; ++k) {
          if (base[A[k]] >= 0) mark[base[A[k]]] = 1;
          if (base[B[k]] >= 0) mark[base[B[k]]] = 1;
        }
      }
    }
    std::vector<int> out;
    for (size_t v = 0; v < mark.size(); ++v)
      if (mark[v]) out.push_back(static_cast<int>(v));
    return out;
  }

  double gap_;
  Reduction r_;
};

}  // namespace

PRISMESH_STAGE(Collisions, "collisions",
               "find crossing fronts with an alternating digital tree; reduce their local height");

}  // namespace prismesh
