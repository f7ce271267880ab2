// prismesh — stage normals: one growth curve per wall node where one normal is visible from all
// its faces (paper Sec. II-A). Nodes on sharp convex features need several normals and blend
// templates, which are not implemented yet: they are refused with a clear error, never meshed
// badly.
#include <sstream>

#include "core/errors.h"
#include "core/stage.h"
#include "plugins/normals/node_normal.h"

namespace prismesh {
namespace {

class Normals : public Stage {
 public:
  explicit Normals(Params& p) {
    margin_ = p.number("visibility", 0.1,
                       "smallest allowed dot product of a growth direction with its faces' normals",
                       Range{0, 1, true, true});
    improve_ = p.number("improve_below", 0.5,
                        "move toward the most visible direction when the visibility is below this",
                        Range{0, 1, false, false});
  }
  std::vector<std::string> needs() const override { return {"classification"}; }
  std::vector<std::string> provides() const override { return {"normals"}; }

  void run(Context& ctx) override {
    SurfaceMesh& m = ctx.surface;
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    auto set = OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
    auto corner = OpenMesh::getOrMakeProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
    auto kind = OpenMesh::getProperty<OpenMesh::EdgeHandle, EdgeKind>(m, prop::edge_kind);

    long sharp = 0;
    std::string first_sharp;
    for (auto v : m.vertices()) {
      int cx = 0;
      for (auto e : m.ve_range(v)) cx += kind[e] == EdgeKind::convex_ridge;
      if (cx > 0 && sharp++ == 0)
        first_sharp = "node " + std::to_string(v.idx()) + " at " + to_string(point(m, v)) + ", " +
                      name(cls[v]);
    }
    if (sharp > 0)
      throw GeometryError("sharp convex feature at " + std::to_string(sharp) +
                          " nodes, not yet supported (first: " + first_sharp +
                          "); needs the convex ridge blend templates");

    ctx.curves = GrowthCurves();
    double worst = 1;
    long improved = 0;
    std::vector<Vec3> fn;
    for (auto v : m.vertices()) {
      fn.clear();
      for (auto f : m.vf_range(v)) fn.push_back(face_normal(m, f).normalized());
      Vec3 d = unique_average(fn);
      if (visibility(d, fn) < improve_) {
        d = most_visible(fn, d, improve_);
        ++improved;
      }
      const double vis = visibility(d, fn);
      if (!(vis > margin_)) {
        std::ostringstream s;
        s << "no growth direction is visible from every face at node " << v.idx() << " at "
          << to_string(point(m, v)) << " (best dot product " << vis << ", need > " << margin_
          << ")";
        throw GeometryError(s.str());
      }
      worst = std::min(worst, vis);
      const int c = ctx.curves.add(v.idx(), d, 0);
      set[v] = NormalSet{{d}, {c}};
      for (auto h : m.vih_range(v))
        if (!m.is_boundary(h)) corner[h] = c;
    }
    ctx.report["normals"]["curves"] = Json(ctx.curves.size());
    ctx.report["normals"]["min_visibility"] = Json(worst);
    ctx.report["normals"]["improved_toward_most_visible"] = Json(improved);
    ctx.out() << "      " << ctx.curves.size() << " growth curves, min visibility " << worst
              << ", " << improved << " moved toward the most visible direction\n";
  }

 private:
  double margin_, improve_;
};

}  // namespace

PRISMESH_STAGE(Normals, "normals",
               "one growth direction per wall node (average of unique face normals, most visible)");

}  // namespace prismesh
