// prismesh — blend emission: every blended edge and corner cavity, by its nodes' templates.
#include "core/layers/emit_blends.h"

#include "core/layers/builder.h"

namespace prismesh {

BlendCounts emit_blends(Context& ctx) {
  SurfaceMesh& m = ctx.surface;
  BlendBuilder b(ctx);
  auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
  const size_t before = ctx.mesh.cell_count();
  auto tmpl = [&](VH v) { return ctx.templates.of(b.node_class(v)); };
  BlendCounts n;
  for (auto e : m.edges()) {
    const EdgeFan& f = b.fan(e);
    if (!f.blended()) continue;
    ++n.edges;
    auto h = m.halfedge_handle(e, 0);
    const VH from = m.from_vertex_handle(h), to = m.to_vertex_handle(h);
    if (f.seq[0].size() == 1)
      tmpl(from)->cusp_elements(b, e);
    else if (f.seq[1].size() == 1)
      tmpl(to)->cusp_elements(b, e);
    else  // the ridge node's stack, not the corner's: its fan is the one the chain shares
      tmpl(set[to].curves.size() < set[from].curves.size() ? to : from)->ridge_elements(b, e);
  }
  for (auto v : m.vertices())
    if (set[v].curves.size() >= 3) {
      ctx.templates.of(b.node_class(v))->node_elements(b, v);
      ++n.corners;
    }
  b.finish();
  n.cells = static_cast<long>(ctx.mesh.cell_count() - before);
  return n;
}

}  // namespace prismesh
