// prismesh — stage layers: the growth law; the fans across blended edges and the curves of
// corner cavities (by the blend templates); points along every growth curve; N prisms on every
// wall triangle (ALGORITHM.md Sec. 3-4, paper Fig. 4 lines 16-17); one hole point per shell.
#include <cstdio>
#include <sstream>

#include "core/errors.h"
#include "core/stage.h"
#include "plugins/blend/fans.h"
#include "plugins/layers/growth_params.h"

namespace prismesh {
namespace {

class Layers : public Stage {
 public:
  explicit Layers(Params& p) {
    q_.h1 = p.number_or_auto("h1", "first layer height; auto = 1e-4 chord", Range::positive());
    q_.r = p.number_or_auto("r", "growth ratio; auto = 1.2 (or solved)", Range{0, 100, true, false});
    q_.n = p.integer_or_auto("N", "number of layers; auto = from H", Range{1, 10000});
    q_.H = p.number_or_auto("H", "total layer height; auto = ~0.02 chord", Range::positive());
  }
  std::vector<std::string> needs() const override { return {"normals"}; }
  std::vector<std::string> provides() const override { return {"layers"}; }

  void run(Context& ctx) override {
    ResolvedGrowth g = resolve_growth(q_, ctx.chord);
    ctx.law = g.law;
    const GrowthLaw& law = ctx.law;
    {
      char buf[256];
      std::snprintf(buf, sizeof buf, "h1 = %.6g, r = %.6g, N = %d, H = %.6g", law.h1, law.r, law.n,
                    law.total());
      ctx.out() << "      growth: " << buf << (g.derived.empty() ? "" : " (" + g.derived + ")")
                << "\n";
    }
    SurfaceMesh& m = ctx.surface;
    GrowthCurves& C = ctx.curves;
    const BlendTemplate* ridge = ctx.templates.of(NodeClass::convex_convex_ridge);
    if (!ridge) throw GeometryError("no blend template for convex_convex_ridge decides fan sizes");
    FanSummary fans = build_fans(ctx, *ridge, law.total());
    auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    for (auto v : m.vertices())
      if (set[v].curves.size() >= 3) ctx.templates.of(cls[v])->cavity_curves(ctx, v);
    for (int j = 0; j < C.size(); ++j) C.points[j] = law.n;
    const long nv = C.assign_vertex_ids(static_cast<long>(m.n_vertices()));
    VolumeMesh& M = ctx.mesh;
    M = VolumeMesh();
    M.points.resize(nv);
    for (auto v : m.vertices()) M.points[v.idx()] = point(m, v);
    std::vector<double> h(law.n + 1);
    for (int i = 0; i <= law.n; ++i) h[i] = law.height(i);
    for (int j = 0; j < C.size(); ++j) {
      const Vec3 base = M.points[C.base[j]];
      for (int i = 1; i <= C.points[j]; ++i)
        M.points[C.vertex(j, i)] = base + C.direction[j] * (h[i] * C.scale[j]);
    }

    auto corner = OpenMesh::getProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
    auto patch = OpenMesh::getProperty<OpenMesh::FaceHandle, int>(m, prop::patch);
    auto shell = OpenMesh::getProperty<OpenMesh::FaceHandle, int>(m, prop::shell);
    M.prisms.reserve(m.n_faces() * law.n);
    std::vector<int> hole_face(ctx.shell_count, -1);
    for (auto f : m.faces()) {
      int c[3], k = 0;
      for (auto hh : m.fh_range(f)) c[k++] = corner[hh];  // curve at each halfedge's target
      for (int i = 1; i <= law.n; ++i) {
        int v[6];
        for (int a = 0; a < 3; ++a) {
          v[a] = static_cast<int>(C.vertex(c[a], i - 1));
          v[a + 3] = static_cast<int>(C.vertex(c[a], i));
        }
        if (!(min_corner_det(M.points, CellType::prism, v) > 0)) {
          std::ostringstream s;
          s << "layer-" << i << " prism on wall triangle " << f.idx() << " near "
            << to_string(M.points[v[0]]) << " is inverted (growth directions not visible)";
          throw GeometryError(s.str());
        }
        M.add(CellType::prism, v, CellInfo{static_cast<std::int16_t>(i), CellKind::layer, -1});
      }
      M.tris.push_back({static_cast<int>(C.vertex(c[0], 0)), static_cast<int>(C.vertex(c[1], 0)),
                        static_cast<int>(C.vertex(c[2], 0))});
      M.tri_tags.push_back(patch[f] + 1);
      if (hole_face[shell[f]] < 0) hole_face[shell[f]] = static_cast<int>(M.prisms.size() - law.n);
    }
    M.tags.clear();
    for (size_t p = 0; p < ctx.patch_names.size(); ++p)
      M.tags.push_back({static_cast<int>(p) + 1, ctx.patch_names[p], BoundaryKind::wall});
    // One hole point per shell: the centroid of a first-layer prism lies inside its envelope.
    ctx.holes.clear();
    for (int pi : hole_face) {
      Vec3 c = Vec3::Zero();
      for (int v : M.prisms[pi]) c += M.points[v];
      ctx.holes.push_back(c / 6);
    }
    Json& r = ctx.report["layers"];
    r["h1"] = Json(law.h1);
    r["r"] = Json(law.r);
    r["N"] = Json(law.n);
    r["H"] = Json(law.total());
    r["derived"] = g.derived;
    r["coverage"] = Json(1.0);
    Json& fj = r["fans"];
    fj["blended_edges"] = Json(fans.blended_edges);
    fj["chains"] = Json(fans.chains);
    fj["fan_curves"] = Json(fans.fan_curves);
    Json& seg = fj["chains_by_segments"];
    seg = Json::object();
    for (const auto& [k, n] : fans.chains_by_segments) seg[std::to_string(k)] = Json(n);
    ctx.out() << "      " << M.prisms.size() << " prisms, " << C.size() << " curves, " << nv
              << " vertices; " << fans.blended_edges << " blended edges in " << fans.chains
              << " chains, " << fans.fan_curves << " fan curves\n";
  }

 private:
  GrowthRequest q_;
};

}  // namespace

PRISMESH_STAGE(Layers, "layers",
               "grow N prism layers from every wall triangle by the geometric growth law");

}  // namespace prismesh
