// prismesh — layer rebuild and height scales.
#include "core/layers/rebuild.h"

#include <deque>

#include "core/errors.h"
#include "core/layers/emit_blends.h"
#include "core/layers/layer_mesh.h"
#include "core/layers/split_outer.h"

namespace prismesh {

void rebuild_layers(Context& ctx) {
  const bool blends = ctx.has.count("blends"), split = ctx.has.count("envelope");
  do {
    place_points(ctx);
    face_prisms(ctx);
    if (blends) emit_blends(ctx);
  } while (layers_stopped(ctx) && trim_unused_layers(ctx));
  if (split) split_outer(ctx);
}

std::vector<double> node_scales(const Context& ctx) {
  const GrowthCurves& C = ctx.curves;
  std::vector<double> s(ctx.surface.n_vertices(), 1.0);
  for (int j = 0; j < C.size(); ++j) s[C.base[j]] = std::min(s[C.base[j]], C.scale[j]);
  return s;
}

void apply_scales(Context& ctx, std::vector<double>& s, double grade) {
  const SurfaceMesh& m = ctx.surface;
  std::deque<int> q;
  for (size_t v = 0; v < s.size(); ++v)
    if (s[v] < 1) q.push_back(static_cast<int>(v));
  while (!q.empty()) {
    const int v = q.front();
    q.pop_front();
    for (auto u : m.vv_range(m.vertex_handle(v)))
      if (s[u.idx()] > s[v] + grade + 1e-12) {
        s[u.idx()] = s[v] + grade;
        q.push_back(u.idx());
      }
  }
  GrowthCurves& C = ctx.curves;
  for (int j = 0; j < C.size(); ++j) C.scale[j] = s[C.base[j]];
}

Reduction Reduction::read(Params& p, const std::string& what) {
  Reduction r;
  r.factor = p.number("factor", r.factor, "height scale applied to " + what + " per round",
                      Range{0, 1, true, true});
  r.grade = p.number("grade", r.grade, "largest scale increase from a node to its neighbour",
                     Range{0, 1, true, false});
  r.min_scale = p.number("min_scale", r.min_scale,
                         "smallest height scale; a node still at fault there keeps fewer layers",
                         Range{0, 1, true, true});
  r.rounds = p.integer("rounds", r.rounds,
                       "rounds of mending, after which every node at fault keeps no layers",
                       Range{1, 1000});
  return r;
}

std::vector<int> point_bases(const Context& ctx) {
  const GrowthCurves& C = ctx.curves;
  std::vector<int> base(ctx.mesh.points.size(), -1);
  for (int v = 0; v < static_cast<int>(ctx.surface.n_vertices()); ++v) base[v] = v;
  for (int j = 0; j < C.size(); ++j)
    for (int i = 1; i <= C.points[j]; ++i) base[C.vertex(j, i)] = C.base[j];
  return base;
}

}  // namespace prismesh
