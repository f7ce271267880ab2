// prismesh — stage normals: the blend template of each node's class groups its faces and gives
// one growth direction per group (ALGORITHM.md Sec. 3, paper Fig. 4 lines 9-14); each direction
// becomes a growth curve. A template that finds no configuration for a node falls back to one
// normal there (fallback_groups), counted in the report by class and reason. Classes without a
// template (a pipeline's `refuse`) are refused with a clear error naming the class and node.
#include <exception>
#include <map>
#include <sstream>

#include "core/errors.h"
#include "core/parallel.h"
#include "core/stage.h"

namespace prismesh {
namespace {

// Where a node's template finds no configuration (no second dividing edge, a group seen from no
// direction), the node falls back to one group, as a cusp does where one direction sees every
// face: the most visible direction at the visibility margin, else at any visibility, else the
// faces' mean normal, whose invalid cells the collisions stage reduces or stops (ALGORITHM.md
// Sec. 9). One bad node never stops the run; `reason` gets what the template said.
NodeGroups fallback_groups(const SurfaceMesh& m, const NodeStar& s, const NormalOptions& o) {
  NodeGroups g;
  g.face_group.assign(s.size(), 0);
  std::vector<FH> faces;
  for (const HH h : s.in) faces.push_back(m.face_handle(h));
  for (const NormalOptions& margin : {o, NormalOptions{1e-9, 1.0}}) try {
      g.direction = {group_direction(m, faces, margin, s.v)};
      return g;
    } catch (const GeometryError&) {
    }
  Vec3 mean = Vec3::Zero();
  for (FH f : faces) mean += face_normal(m, f);  // area-weighted
  g.direction = {mean.normalized()};
  return g;
}

// A template's message without the node it names, for counting fallbacks by reason.
std::string reason_of(const std::string& what) { return what.substr(0, what.find(" at node")); }

class Normals : public Stage {
 public:
  explicit Normals(Params& p) {
    opt_.visibility = p.number("visibility", opt_.visibility,
                               "smallest dot product of a growth direction with its faces' normals",
                               Range{0, 1, true, true});
    opt_.improve_below = p.number("improve_below", opt_.improve_below,
                                  "move toward the most visible direction below this visibility",
                                  Range{0, 1, false, false});
    auto blocks = p.blocks("templates", "template",
                           "blend template per node class: a name, or {template: name, its "
                           "keys}, e.g. {convex_convex_ridge: single_hex}");
    choice_ = choose_templates(blocks);
  }
  std::vector<std::string> needs() const override { return {"classification"}; }
  std::vector<std::string> provides() const override { return {"normals"}; }

  void run(Context& ctx) override {
    SurfaceMesh& m = ctx.surface;
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    ctx.templates = choice_;
    refuse_unsupported(m);
    std::vector<NodeStar> stars;
    std::vector<NodeGroups> groups;
    std::vector<std::string> fell_back;  // the template's reason, where it fell back
    node_groups(m, stars, groups, fell_back);
    const std::map<int, long> by_groups = add_curves(ctx, stars, groups);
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
    std::map<std::string, std::map<std::string, long>> fallbacks;  // class -> reason -> nodes
    for (auto v : m.vertices())
      if (!fell_back[v.idx()].empty()) ++fallbacks[name(cls[v])][fell_back[v.idx()]];
    Json& fj = r["fallbacks"];
    fj = Json::object();
    for (const auto& [c, reasons] : fallbacks) {
      Json& cj = fj[c];
      cj = Json::object();
      for (const auto& [why, n] : reasons) {
        cj[why] = Json(n);
        ctx.out() << "      fallback to one normal at " << n << " " << c << " nodes: " << why
                  << "\n";
      }
    }
  }

 private:
  // Classes without a template (a pipeline's `refuse`): a clear error naming them and a node.
  void refuse_unsupported(SurfaceMesh& m) const {
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    std::map<int, long> unsupported;
    std::string first;
    for (auto v : m.vertices())
      if (!choice_.of(cls[v]) && unsupported[static_cast<int>(cls[v])]++ == 0 && first.empty())
        first = "node " + std::to_string(v.idx()) + " at " + to_string(point(m, v));
    if (unsupported.empty()) return;
    std::ostringstream s;
    s << "no blend template for";
    for (const auto& [c, n] : unsupported)
      s << " " << name(static_cast<NodeClass>(c)) << " (" << n << " nodes)";
    s << "; first: " << first;
    throw GeometryError(s.str());
  }

  // Each node's star and groups on threads (they read the surface only); a template's failure
  // is reported for the first node in order that has one, as on one thread.
  void node_groups(SurfaceMesh& m, std::vector<NodeStar>& stars, std::vector<NodeGroups>& groups,
                   std::vector<std::string>& fell_back) const {
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    const size_t nv = m.n_vertices();
    stars.assign(nv, {});
    groups.assign(nv, {});
    fell_back.assign(nv, {});
    constexpr size_t chunk = 1024;
    std::vector<std::exception_ptr> failed(range_count(nv, chunk));
    parallel_ranges(nv, chunk, [&](size_t k, size_t b, size_t e) {
      try {
        for (size_t i = b; i < e; ++i) {
          const auto v = m.vertex_handle(static_cast<int>(i));
          stars[i] = node_star(m, v);
          try {
            groups[i] = choice_.of(cls[v])->groups(m, stars[i], opt_);
          } catch (const GeometryError& x) {
            groups[i] = fallback_groups(m, stars[i], opt_);
            fell_back[i] = reason_of(x.what());
          }
        }
      } catch (...) {
        failed[k] = std::current_exception();
      }
    });
    for (const auto& f : failed)
      if (f) std::rethrow_exception(f);
  }

  // The curves of the group directions, numbered in node order, with prop::normal_set and
  // prop::corner_curve; returns the nodes by number of groups.
  static std::map<int, long> add_curves(Context& ctx, const std::vector<NodeStar>& stars,
                                        const std::vector<NodeGroups>& groups) {
    SurfaceMesh& m = ctx.surface;
    auto set = OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
    auto corner = OpenMesh::getOrMakeProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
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
    return by_groups;
  }

  NormalOptions opt_;
  TemplateChoice choice_;
};

}  // namespace

PRISMESH_STAGE(
    Normals, "normals",
    "face groups and one growth direction per group, by the blend template of each node's class "
    "(Sec. II-A); where a template finds no configuration, one normal (counted in the report)");

}  // namespace prismesh
