// prismesh — stage blends: the blend elements between multiple normals (paper Sec. II-B..D,
// ALGORITHM.md Sec. 4). Each blended edge's stack is emitted by the template of its single-curve
// end (cusp procedure) or, with fans at both ends, by the convex-convex ridge template; each
// node with 3+ groups emits its own cavity.
#include <sstream>

#include "core/errors.h"
#include "core/stage.h"
#include "plugins/blend/builder.h"

namespace prismesh {
namespace {

class Blends : public Stage {
 public:
  explicit Blends(Params&) {}
  std::vector<std::string> needs() const override { return {"layers"}; }
  std::vector<std::string> provides() const override { return {"blends"}; }

  void run(Context& ctx) override {
    SurfaceMesh& m = ctx.surface;
    BlendBuilder b(ctx);
    auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
    const size_t before = ctx.mesh.cell_count();
    const BlendTemplate* ridge = ctx.templates.of(NodeClass::convex_convex_ridge);
    long edges = 0, corners = 0;
    for (auto e : m.edges()) {
      const EdgeFan& f = b.fan(e);
      if (!f.blended()) continue;
      ++edges;
      auto h = m.halfedge_handle(e, 0);
      if (f.seq[0].size() == 1)
        ctx.templates.of(b.node_class(m.from_vertex_handle(h)))->edge_elements(b, e);
      else if (f.seq[1].size() == 1)
        ctx.templates.of(b.node_class(m.to_vertex_handle(h)))->edge_elements(b, e);
      else
        ridge->edge_elements(b, e);
    }
    for (auto v : m.vertices())
      if (set[v].curves.size() >= 3) {
        ctx.templates.of(b.node_class(v))->node_elements(b, v);
        ++corners;
      }
    const size_t added = ctx.mesh.cell_count() - before;
    ctx.report["blends"]["edges"] = Json(edges);
    ctx.report["blends"]["corners"] = Json(corners);
    ctx.report["blends"]["cells"] = Json(static_cast<long>(added));
    ctx.out() << "      " << added << " blend cells on " << edges << " edges and " << corners
              << " corners\n";
  }
};

}  // namespace

PRISMESH_STAGE(Blends, "blends",
               "blend elements of ridges, cusps and corners, by the templates of the node classes");

}  // namespace prismesh
