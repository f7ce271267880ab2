// prismesh — stage layers: the growth law; the fans across blended edges and the curves of
// corner cavities (by the blend templates); points along every growth curve; N prisms on every
// wall triangle (ALGORITHM.md Sec. 3-4, paper Fig. 4 lines 16-17).
#include <cstdio>
#include <sstream>

#include "core/errors.h"
#include "core/stage.h"
#include "plugins/blend/fans.h"
#include "plugins/layers/growth_params.h"
#include "plugins/layers/layer_mesh.h"

namespace prismesh {
namespace {

class Layers : public Stage {
 public:
  explicit Layers(Params& p) {
    q_.h1 = p.number_or_auto("h1", "first layer height; auto = 1e-4 chord", Range::positive());
    q_.r =
        p.number_or_auto("r", "growth ratio; auto = 1.2 (or solved)", Range{0, 100, true, false});
    q_.n = p.integer_or_auto("N", "number of layers; auto = from H", Range{1, 10000});
    q_.H = p.number_or_auto("H", "total layer height; auto = 0.01 chord", Range::positive());
    fan_aspect_ = p.number("fan_aspect", 500,
                           "largest edge length / (h1 x fan angle) of a first-layer blend cell; "
                           "caps fan sizes",
                           Range{1, 1e9});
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
    FanSummary fans = build_fans(ctx, *ridge, law.total(), law.height(1), fan_aspect_);
    auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    for (auto v : m.vertices())
      if (set[v].curves.size() >= 3) ctx.templates.of(cls[v])->cavity_curves(ctx, v);
    place_points(ctx);
    face_prisms(ctx);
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
    fj["chains_capped_for_aspect"] = Json(fans.capped_chains);
    fj["fan_curves"] = Json(fans.fan_curves);
    Json& seg = fj["chains_by_segments"];
    seg = Json::object();
    for (const auto& [k, n] : fans.chains_by_segments) seg[std::to_string(k)] = Json(n);
    ctx.out() << "      " << ctx.mesh.prisms.size() << " prisms, " << C.size() << " curves, "
              << ctx.mesh.points.size() << " vertices; " << fans.blended_edges
              << " blended edges in " << fans.chains << " chains, " << fans.fan_curves
              << " fan curves\n";
  }

 private:
  GrowthRequest q_;
  double fan_aspect_;
};

}  // namespace

PRISMESH_STAGE(Layers, "layers",
               "grow N prism layers from every wall triangle by the geometric growth law");

}  // namespace prismesh
