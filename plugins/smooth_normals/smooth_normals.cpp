// prismesh — stage smooth_normals: Laplacian smoothing of the single growth directions over the
// concave regions (nodes whose template asks for it: concave ridges, cusps and corners) and a
// few rings of neighbours, keeping every direction visible from its faces (ALGORITHM.md Sec. 6,
// paper Sec. II-B, Fig. 7).
#include <algorithm>

#include "core/geometry/node_normal.h"
#include "core/stage.h"

namespace prismesh {
namespace {

class SmoothNormals : public Stage {
 public:
  explicit SmoothNormals(Params& p) {
    rings_ = p.integer("rings", 2, "neighbour rings around the concave nodes that are smoothed",
                       Range{0, 20});
    iterations_ = p.integer("iterations", 10, "Laplacian iterations", Range{0, 1000});
    margin_ = p.number("visibility", 0.1, "smallest dot product kept with every face",
                       Range{0, 1, true, true});
  }
  std::vector<std::string> needs() const override { return {"normals"}; }
  std::vector<std::string> provides() const override { return {"smoothed"}; }

  void run(Context& ctx) override {
    SurfaceMesh& m = ctx.surface;
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
    auto single = [&](VH v) { return set[v].curves.size() == 1; };
    std::vector<char> in(m.n_vertices(), 0);
    std::vector<VH> region;
    for (auto v : m.vertices())
      if (single(v) && ctx.templates.of(cls[v])->smoothed()) in[v.idx()] = 1, region.push_back(v);
    for (int r = 0; r < rings_; ++r) {
      const size_t n = region.size();
      for (size_t i = 0; i < n; ++i)
        for (auto u : m.vv_range(region[i]))
          if (!in[u.idx()] && single(u)) in[u.idx()] = 1, region.push_back(u);
    }
    std::sort(region.begin(), region.end(), [](VH a, VH b) { return a.idx() < b.idx(); });
    long moved = 0;
    std::vector<Vec3> next(region.size());
    std::vector<Vec3> fn;
    for (int it = 0; it < iterations_; ++it) {
      for (size_t i = 0; i < region.size(); ++i) {
        VH v = region[i];
        Vec3 sum = ctx.curves.direction[set[v].curves[0]];
        for (auto u : m.vv_range(v))
          if (single(u)) sum += ctx.curves.direction[set[u].curves[0]];
        next[i] = sum.normalized();
      }
      for (size_t i = 0; i < region.size(); ++i) {
        VH v = region[i];
        fn.clear();
        for (auto f : m.vf_range(v)) fn.push_back(face_normal(m, f).normalized());
        const int c = set[v].curves[0];
        if (visibility(next[i], fn) >
            std::max(margin_, std::min(0.5, visibility(ctx.curves.direction[c], fn)))) {
          moved += next[i] != ctx.curves.direction[c];
          ctx.curves.direction[c] = next[i];
          set[v].directions[0] = next[i];
        }
      }
    }
    ctx.report["smoothing"]["nodes"] = Json(static_cast<long>(region.size()));
    ctx.report["smoothing"]["moves"] = Json(moved);
    ctx.out() << "      " << region.size() << " nodes in concave regions smoothed (" << moved
              << " moves)\n";
  }

 private:
  int rings_, iterations_;
  double margin_;
};

}  // namespace

PRISMESH_STAGE(SmoothNormals, "smooth_normals",
               "Laplacian smoothing of single normals over concave regions, keeping visibility");

}  // namespace prismesh
