// prismesh — blend emission.
#include "plugins/blends/emit_blends.h"

#include "plugins/blend/builder.h"

namespace prismesh {

BlendCounts emit_blends(Context& ctx) {
  SurfaceMesh& m = ctx.surface;
  BlendBuilder b(ctx);
  auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
  const size_t before = ctx.mesh.cell_count();
  const BlendTemplate* ridge = ctx.templates.of(NodeClass::convex_convex_ridge);
  BlendCounts n;
  for (auto e : m.edges()) {
    const EdgeFan& f = b.fan(e);
    if (!f.blended()) continue;
    ++n.edges;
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
      ++n.corners;
    }
  b.finish();
  n.cells = static_cast<long>(ctx.mesh.cell_count() - before);
  return n;
}

}  // namespace prismesh
