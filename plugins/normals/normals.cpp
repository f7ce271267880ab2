// prismesh — stage normals: the blend template of each node's class groups its faces and gives
// one growth direction per group (ALGORITHM.md Sec. 3, paper Fig. 4 lines 9-14); each direction
// becomes a growth curve. Classes without a template yet are refused with a clear error naming
// the class and node, never meshed badly.
#include <exception>
#include <map>
#include <sstream>

#include "core/errors.h"
#include "core/parallel.h"
#include "core/stage.h"

namespace prismesh {
namespace {

class Normals : public Stage {
 public:
  explicit Normals(Params& p) {
    opt_.visibility = p.number("visibility", 0.1,
                               "smallest dot product of a growth direction with its faces' normals",
                               Range{0, 1, true, true});
    opt_.improve_below = p.number("improve_below", 0.5,
                                  "move toward the most visible direction below this visibility",
                                  Range{0, 1, false, false});
    choice_ = choose_templates(
        p.words("templates",
                "blend template per node class, e.g. {convex_convex_ridge: single_hex}"),
        p.where("templates"));
  }
  std::vector<std::string> needs() const override { return {"classification"}; }
  std::vector<std::string> provides() const override { return {"normals"}; }

  void run(Context& ctx) override {
    SurfaceMesh& m = ctx.surface;
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    auto set = OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
    auto corner = OpenMesh::getOrMakeProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
    ctx.templates = choice_;

    std::map<int, long> unsupported;
    std::string first;
    for (auto v : m.vertices())
      if (!choice_.of(cls[v]) && unsupported[static_cast<int>(cls[v])]++ == 0 && first.empty())
        first = "node " + std::to_string(v.idx()) + " at " + to_string(point(m, v));
    if (!unsupported.empty()) {
      std::ostringstream s;
      s << "no blend template for";
      for (const auto& [c, n] : unsupported)
        s << " " << name(static_cast<NodeClass>(c)) << " (" << n << " nodes)";
      s << "; first: " << first;
      throw GeometryError(s.str());
    }

    // Each node's star and groups on threads (they read the surface only); a template's
    // failure is reported for the first node in order that has one, as on one thread. The
    // curves are numbered after, in node order.
    const size_t nv = m.n_vertices();
    std::vector<NodeStar> stars(nv);
    std::vector<NodeGroups> groups(nv);
    constexpr size_t chunk = 1024;
    std::vector<std::exception_ptr> failed(range_count(nv, chunk));
    parallel_ranges(nv, chunk, [&](size_t k, size_t b, size_t e) {
      try {
        for (size_t i = b; i < e; ++i) {
          const auto v = m.vertex_handle(static_cast<int>(i));
          stars[i] = node_star(m, v);
          groups[i] = choice_.of(cls[v])->groups(m, stars[i], opt_);
        }
      } catch (...) {
        failed[k] = std::current_exception();
      }
    });
    for (const auto& f : failed)
      if (f) std::rethrow_exception(f);
    ctx.curves = GrowthCurves();
    std::map<int, long> by_groups;
    for (auto v : m.vertices()) {
      const NodeStar& star = stars[v.idx()];
      const NodeGroups& g = groups[v.idx()];
      NormalSet ns;
      for (const Vec3& d : g.direction) {
        ns.directions.push_back(d.normalized());
        ns.curves.push_back(ctx.curves.add(v.idx(), d, 0));
      }
      for (size_t k = 0; k < star.size(); ++k) corner[star.in[k]] = ns.curves[g.face_group[k]];
      by_groups[static_cast<int>(ns.curves.size())]++;
      set[v] = ns;
    }
    Json& r = ctx.report["normals"];
    r["curves"] = Json(ctx.curves.size());
    Json& t = r["templates"];
    t = Json::object();
    for (int c = 0; c < node_class_count; ++c)
      if (!choice_.names[c].empty()) t[name(static_cast<NodeClass>(c))] = choice_.names[c];
    Json& gj = r["nodes_by_group_count"];
    gj = Json::object();
    ctx.out() << "      " << ctx.curves.size() << " group directions;";
    for (const auto& [n, count] : by_groups) {
      gj[std::to_string(n)] = Json(count);
      ctx.out() << " " << count << " nodes with " << n;
    }
    ctx.out() << "\n";
  }

 private:
  NormalOptions opt_;
  TemplateChoice choice_;
};

}  // namespace

PRISMESH_STAGE(Normals, "normals",
               "face groups and growth directions per node, by the blend template of its class");

}  // namespace prismesh
