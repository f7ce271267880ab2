// prismesh — layer points and wall prisms.
#include "plugins/layers/layer_mesh.h"

namespace prismesh {

void place_points(Context& ctx) {
  SurfaceMesh& m = ctx.surface;
  GrowthCurves& C = ctx.curves;
  const GrowthLaw& law = ctx.law;
  for (int j = 0; j < C.size(); ++j) C.points[j] = law.n;
  const long nv = C.assign_vertex_ids(static_cast<long>(m.n_vertices()));
  VolumeMesh& M = ctx.mesh;
  M.clear();
  M.points.resize(nv);
  ctx.layer_points = nv;
  for (auto v : m.vertices()) M.points[v.idx()] = point(m, v);
  std::vector<double> h(law.n + 1);
  for (int i = 0; i <= law.n; ++i) h[i] = law.height(i);
  for (int j = 0; j < C.size(); ++j) {
    const Vec3 base = M.points[C.base[j]];
    for (int i = 1; i <= C.points[j]; ++i)
      M.points[C.vertex(j, i)] = base + C.direction[j] * (h[i] * C.scale[j]);
  }
}

void face_prisms(Context& ctx) {
  SurfaceMesh& m = ctx.surface;
  const GrowthCurves& C = ctx.curves;
  VolumeMesh& M = ctx.mesh;
  const int n = ctx.law.n;
  auto corner = OpenMesh::getProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
  auto patch = OpenMesh::getProperty<OpenMesh::FaceHandle, int>(m, prop::patch);
  M.prisms.reserve(m.n_faces() * n);
  for (auto f : m.faces()) {
    int c[3], k = 0;
    for (auto hh : m.fh_range(f)) c[k++] = corner[hh];  // curve at each halfedge's target
    for (int i = 1; i <= n; ++i) {
      int v[6];
      for (int a = 0; a < 3; ++a) {
        v[a] = static_cast<int>(C.vertex(c[a], i - 1));
        v[a + 3] = static_cast<int>(C.vertex(c[a], i));
      }
      M.add(CellType::prism, v, CellInfo{static_cast<std::int16_t>(i), CellKind::layer, -1});
    }
    M.tris.push_back({static_cast<int>(C.vertex(c[0], 0)), static_cast<int>(C.vertex(c[1], 0)),
                      static_cast<int>(C.vertex(c[2], 0))});
    M.tri_tags.push_back(patch[f] + 1);
  }
  M.tags.clear();
  for (size_t p = 0; p < ctx.patch_names.size(); ++p)
    M.tags.push_back({static_cast<int>(p) + 1, ctx.patch_names[p], BoundaryKind::wall});
}

}  // namespace prismesh
