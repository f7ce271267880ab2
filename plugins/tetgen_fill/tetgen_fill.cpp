// prismesh — stage tetgen_fill: the inviscid region between the layer envelope and the farfield,
// filled by TetGen with boundary preservation (-Y: no Steiner points on the envelope, so the
// fill conforms to the layers), a quality bound and per-vertex target lengths (-m), TetGen
// interpolating them for grading (paper Sec. II-F, ALGORITHM.md Sec. 7).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <sstream>

#include "core/errors.h"
#include "core/mesh_check.h"
#include "core/parallel.h"
#include "core/stage.h"
#include "plugins/tetgen_fill/tetgen_call.h"

namespace prismesh {
namespace {

// Smallest dihedral angle of a tet, degrees.
double min_dihedral(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 p[4] = {a, b, c, d};
  double best = 180;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      int o[2], n = 0;
      for (int m = 0; m < 4; ++m)
        if (m != i && m != j) o[n++] = m;
      const Vec3 e = (p[j] - p[i]).normalized();
      Vec3 u = p[o[0]] - p[i], v = p[o[1]] - p[i];
      u -= e * e.dot(u);
      v -= e * e.dot(v);
      double cosang = u.dot(v) / (u.norm() * v.norm());
      best = std::min(best, std::acos(std::clamp(cosang, -1.0, 1.0)) * 180 / M_PI);
    }
  return best;
}

class TetgenFill : public Stage {
 public:
  explicit TetgenFill(Params& p) {
    ratio_ = p.number("quality", 1.3, "TetGen radius-edge ratio bound (-q)", Range::above(1.0));
    angle_ = p.number("min_dihedral", 15, "TetGen dihedral angle bound, degrees (-q)",
                      Range{0, 30, false, false});
    size_scale_ = p.number("size_scale", 1.0, "multiplies the target lengths at the envelope",
                           Range::positive());
    save_input_ = p.text("save_input", "",
                         "also write TetGen's input as PATH.node/.poly/.mtr (to inspect a "
                         "failure, or to time TetGen alone: bench/family.sh)");
  }
  std::vector<std::string> needs() const override { return {"envelope", "farfield"}; }
  std::vector<std::string> provides() const override { return {"volume"}; }

  void run(Context& ctx) override {
    VolumeMesh& M = ctx.mesh;
    ctx.target_size.resize(M.points.size(), 0.0);
    // Envelope target: mean length of the incident envelope edges (Sec. II-F).
    std::vector<double> sum(M.points.size(), 0.0);
    std::vector<int> cnt(M.points.size(), 0);
    for (const auto& t : ctx.envelope)
      for (int k = 0; k < 3; ++k) {
        int a = t[k], b = t[(k + 1) % 3];
        double l = (M.points[a] - M.points[b]).norm();
        sum[a] += l, sum[b] += l;
        cnt[a]++, cnt[b]++;
      }
    for (size_t v = 0; v < sum.size(); ++v)
      if (cnt[v]) ctx.target_size[v] = size_scale_ * sum[v] / cnt[v];

    TetgenInput in;
    std::vector<int> local(M.points.size(), -1), global;
    auto use = [&](int v) {
      if (local[v] < 0) {
        local[v] = static_cast<int>(global.size());
        global.push_back(v);
        in.points.push_back(M.points[v]);
        in.target.push_back(ctx.target_size[v]);
      }
      return local[v];
    };
    for (const auto* list : {&ctx.envelope, &ctx.farfield})
      for (const auto& t : *list) in.triangles.push_back({use(t[0]), use(t[1]), use(t[2])});
    in.holes = ctx.holes;
    char sw[64];
    std::snprintf(sw, sizeof sw, "pYq%.4g/%.4gm", ratio_, angle_);
    in.switches = sw;
    ctx.out() << "      TetGen -" << sw << " on " << in.points.size() << " points, "
              << in.triangles.size() << " boundary triangles\n";
    if (!save_input_.empty()) save_tetgen_input(in, save_input_);
    // The cells so far are final and TetGen runs on one core: check them on another meanwhile
    // (write finishes the check). TetGen attaches only at its input points.
    std::vector<char> open(M.points.size(), 0);
    for (int v : global) open[v] = 1;
    auto checking = std::async(std::launch::async, [&M, open = std::move(open)]() mutable {
      SerialScope serial;
      return check_first(M, std::move(open));
    });
    const auto t0 = std::chrono::steady_clock::now();
    TetgenOutput out = run_tetgen(in);
    const double tetgen_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ctx.checked = checking.get();
    const double waited_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - tetgen_s;

    for (const auto& p : out.new_points) {
      global.push_back(static_cast<int>(M.points.size()));
      M.points.push_back(p);
    }
    // Tets in TetGen's order, in fixed chunks (threads), the smallest dihedral angle combined
    // in order.
    const size_t first = M.tets.size(), n = out.tets.size();
    M.tets.resize(first + n);
    M.info[static_cast<int>(CellType::tet)].resize(first + n, CellInfo{0, CellKind::inviscid, -1});
    constexpr size_t chunk = 1 << 15;
    struct Quality {
      double worst = 180;
      long below = 0;
    };
    std::vector<Quality> parts(range_count(n, chunk));
    parallel_ranges(n, chunk, [&](size_t k, size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) {
        const auto& t = out.tets[i];
        std::array<int, 4> g = {global[t[0]], global[t[1]], global[t[2]], global[t[3]]};
        const auto& P = M.points;
        if (orient3d(P[g[0]], P[g[1]], P[g[2]], P[g[3]]) < 0) std::swap(g[2], g[3]);
        M.tets[first + i] = g;
        const double d = min_dihedral(P[g[0]], P[g[1]], P[g[2]], P[g[3]]);
        parts[k].worst = std::min(parts[k].worst, d);
        parts[k].below += d < angle_;
      }
    });
    double worst = 180;
    long below = 0;
    for (const Quality& q : parts) worst = std::min(worst, q.worst), below += q.below;
    Json& r = ctx.report["fill"];
    r["switches"] = std::string(sw);
    r["tetgen_s"] = Json(tetgen_s);      // TetGen's own call, without our conversions
    r["check_wait_s"] = Json(waited_s);  // for the check of the layer cells, after TetGen
    r["inviscid_tets"] = Json(static_cast<long>(out.tets.size()));
    r["steiner_points"] = Json(static_cast<long>(out.new_points.size()));
    r["min_dihedral_deg"] = Json(worst);
    r["tets_below_dihedral_bound"] = Json(below);
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%zu tets, %zu new points, min dihedral %.2f deg (%ld below %.4g)",
                  out.tets.size(), out.new_points.size(), worst, below, angle_);
    ctx.out() << "      " << buf << "\n";
  }

 private:
  double ratio_, angle_, size_scale_;
  std::string save_input_;
};

}  // namespace

PRISMESH_STAGE(TetgenFill, "tetgen_fill",
               "fill between the layer envelope and the farfield with TetGen (-pYqm)");

}  // namespace prismesh
