// prismesh — stage heights: every layer cell must be valid. Where one is not (layers thicker
// than the local geometry allows: sharp tips, concave corners, fronts folding), the total height
// of the curves of its nodes is reduced and graded into the neighbourhood, keeping N layers, and
// the layer mesh is rebuilt, until all cells are valid (ALGORITHM.md Sec. 6 local height
// reduction, Sec. 9). Fails with an error naming the region if a node would drop below the
// minimum scale.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/errors.h"
#include "core/stage.h"
#include "plugins/heights/rebuild.h"

namespace prismesh {
namespace {

class Heights : public Stage {
 public:
  explicit Heights(Params& p) : r_(Reduction::read(p, "the nodes of an invalid cell", 60)) {}
  std::vector<std::string> needs() const override { return {"envelope"}; }
  std::vector<std::string> provides() const override { return {"heights"}; }

  void run(Context& ctx) override {
    const int round = reduce_until_clean(
        ctx, r_, [&] { return invalid_nodes(ctx); },
        [&](const auto& bad) { return where(ctx, bad); }, "layer cells stay invalid");
    const std::vector<double> s = node_scales(ctx);
    double smin = 1;
    long scaled = 0;
    for (double x : s) smin = std::min(smin, x), scaled += x < 1;
    Json& r = ctx.report["heights"];
    r["rounds"] = Json(round);
    r["nodes_scaled"] = Json(scaled);
    r["min_scale"] = Json(smin);
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%d reduction rounds; %ld nodes with reduced height (min scale %.3g)", round,
                  scaled, smin);
    ctx.out() << "      " << buf << "\n";
  }

 private:
  // Wall nodes under the layer cells that are not valid; `first` describes one such cell.
  static std::vector<int> invalid_nodes(const Context& ctx, std::string* first = nullptr) {
    const VolumeMesh& M = ctx.mesh;
    const std::vector<int> base = point_bases(ctx);
    std::vector<char> mark(ctx.surface.n_vertices(), 0);
    for (int t = 0; t < cell_type_count; ++t) {
      const CellType ct = static_cast<CellType>(t);
      for (size_t c = 0; c < M.count(ct); ++c) {
        const int* v = M.cell(ct, c);
        if (min_corner_det(M.points, ct, v) > 0) continue;
        if (first && first->empty()) {
          const CellInfo& i = M.info[t][c];
          *first = std::string("first: ") + name(i.kind) + " " + name(ct) + " in layer " +
                   std::to_string(i.layer) +
                   (i.node_class >= 0
                        ? std::string(" of a ") + name(static_cast<NodeClass>(i.node_class))
                        : "");
        }
        for (int k = 0; k < cell_nodes(ct); ++k)
          if (base[v[k]] >= 0) mark[base[v[k]]] = 1;
      }
    }
    std::vector<int> out;
    for (size_t v = 0; v < mark.size(); ++v)
      if (mark[v]) out.push_back(static_cast<int>(v));
    return out;
  }

  static std::string where(const Context& ctx, const std::vector<int>& bad) {
    std::ostringstream o;
    std::string first;
    invalid_nodes(ctx, &first);
    o << "near node " << bad.front() << " at "
      << to_string(point(ctx.surface, ctx.surface.vertex_handle(bad.front()))) << " (" << bad.size()
      << " nodes; " << first << ")";
    return o.str();
  }

  Reduction r_;
};

}  // namespace

PRISMESH_STAGE(Heights, "heights",
               "reduce and grade the local layer height until every layer cell is valid (N kept)");

}  // namespace prismesh
