// prismesh — stage smooth_normals: Laplacian smoothing of the single growth directions over the
// concave regions (nodes whose template asks for it: concave ridges, cusps and corners) and a
// few rings of neighbours, keeping every direction visible from its faces (ALGORITHM.md Sec. 6,
// paper Sec. II-B, Fig. 7).
#include "core/layers/laplacian.h"
#include "core/stage.h"
#include "plugins/smooth_normals/saddle_blends.h"

namespace prismesh {
namespace {

class SmoothNormals : public Stage {
 public:
  explicit SmoothNormals(Params& p) {
    rings_ = p.integer("rings", 2, "neighbour rings around the concave nodes that are smoothed",
                       Range{0, 20});
    iterations_ = p.integer("iterations", 10, "Laplacian iterations", Range{0, 1000});
    saddle_rings_ = p.integer("saddle_rings", 3,
                              "ridge nodes from a non-Lipschitz node whose blend normals are "
                              "smoothed (0: none)",
                              Range{0, 100});
    margin_ = p.number("visibility", 0.1, "smallest dot product kept with every face",
                       Range{0, 1, true, true});
  }
  std::vector<std::string> needs() const override { return {"normals"}; }
  std::vector<std::string> provides() const override { return {"smoothed"}; }

  void run(Context& ctx) override {
    SurfaceMesh& m = ctx.surface;
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    const std::vector<char> single = single_curve_nodes(ctx);
    std::vector<VH> seeds;
    for (auto v : m.vertices())
      if (single[v.idx()] && ctx.templates.of(cls[v])->smoothed()) seeds.push_back(v);
    const std::vector<VH> region = with_rings(m, single, seeds, rings_);
    const long moved = smooth_directions(ctx, region, iterations_, margin_);
    const SaddleSmoothing saddle = smooth_saddle_blends(ctx, saddle_rings_, iterations_, margin_);
    ctx.report["smoothing"]["nodes"] = Json(static_cast<long>(region.size()));
    ctx.report["smoothing"]["moves"] = Json(moved);
    ctx.report["smoothing"]["saddle_blend_curves"] = Json(saddle.curves);
    ctx.report["smoothing"]["saddle_blend_moves"] = Json(saddle.moves);
    ctx.out() << "      " << region.size() << " nodes in concave regions smoothed (" << moved
              << " moves); " << saddle.curves << " blend normals near saddles (" << saddle.moves
              << " moves)\n";
  }

 private:
  int rings_, iterations_, saddle_rings_;
  double margin_;
};

}  // namespace

PRISMESH_STAGE(SmoothNormals, "smooth_normals",
               "Laplacian smoothing of single normals over concave regions, visibility kept (Sec. "
               "II-B, Fig. 7), and of the blend normals along ridges through saddles (Fig. 13)");

}  // namespace prismesh
