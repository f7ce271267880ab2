// prismesh — blend template registry and the node-star helpers templates share.
#include "core/blend_template.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "core/geometry/node_normal.h"
#include "core/layers/edge_stacks.h"

namespace prismesh {

TemplateRegistry& template_registry() {
  static TemplateRegistry r("blend template");
  return r;
}

namespace {

// The default template of each node class: the paper's choice (ALGORITHM.md Sec. 5). A class
// missing here has no default; its nodes are refused unless a pipeline chooses a template.
constexpr std::pair<NodeClass, const char*> defaults[] = {
    {NodeClass::normal, "single_normal"},
    {NodeClass::convex_convex_ridge, "fan"},
    {NodeClass::convex_cusp, "wedge"},
    {NodeClass::concave_cusp, "single_normal"},
    {NodeClass::concave_concave_ridge, "single_normal"},
    {NodeClass::convex_concave_ridge, "wedge"},
    {NodeClass::pure_convex_corner, "sphere_cap"},
    {NodeClass::pure_concave_corner, "single_normal"},
    {NodeClass::mostly_concave_corner, "wedge"},
    {NodeClass::dual_convex_corner, "shared_fan"},
    {NodeClass::complex_corner, "ridge_pairs"},
    {NodeClass::non_lipschitz, "shared_fan"},
};

std::string class_names() {
  std::string all;
  for (int i = 0; i < node_class_count; ++i)
    all += (i ? ", " : "") + std::string(name(NodeClass(i)));
  return all;
}

// The templates registered for class c, without the class prefix.
std::string templates_of(NodeClass c) {
  std::string list;
  const std::string prefix = std::string(name(c)) + "/";
  for (const auto* e : template_registry().sorted())
    if (e->make.cls == c) list += (list.empty() ? "" : ", ") + e->name.substr(prefix.size());
  return list;
}

}  // namespace

std::string default_template(NodeClass c) {
  for (const auto& [cls, tmpl] : defaults)
    if (cls == c) return std::string(name(c)) + "/" + tmpl;
  return "";
}

TemplateChoice choose_templates(std::vector<std::pair<std::string, Params>>& chosen) {
  TemplateChoice t;
  std::array<Params*, node_class_count> block{};
  for (int c = 0; c < node_class_count; ++c)
    t.names[c] = default_template(static_cast<NodeClass>(c));
  for (auto& [cls, p] : chosen) {
    NodeClass c;
    try {
      c = node_class_from_name(cls);
    } catch (const std::out_of_range&) {
      throw InputError(p.where(""), "unknown node class '" + cls +
                                        "' in normals.templates (valid: " + class_names() + ")");
    }
    const std::string tmpl =
        p.text("template", "", "the template's name (prismesh list), or refuse");
    block[static_cast<int>(c)] = &p;
    if (tmpl == "refuse") {  // the user forbids this class: its nodes are an error
      t.names[static_cast<int>(c)].clear();
      continue;
    }
    if (tmpl.empty()) continue;  // the default, with parameters
    if (!template_registry().find(cls + "/" + tmpl)) {
      const std::string list = templates_of(c);
      throw InputError(p.where("template"), "no blend template '" + tmpl + "' for " + cls +
                                                " (valid: " + (list.empty() ? "none yet" : list) +
                                                ", refuse)");
    }
    t.names[static_cast<int>(c)] = cls + "/" + tmpl;
  }
  for (int c = 0; c < node_class_count; ++c) {
    Params none(YAML::Node(), std::string("normals.templates.") + name(NodeClass(c)), "default");
    Params& p = block[c] ? *block[c] : none;
    if (!t.names[c].empty()) {
      const auto* e = template_registry().find(t.names[c]);
      if (!e) throw Error("default blend template " + t.names[c] + " is not registered");
      t.by_class[c] = e->make.make(p);
    }
    p.done();
  }
  return t;
}

NodeStar node_star(const SurfaceMesh& m, VH v) {
  NodeStar s;
  s.v = v;
  HH start = m.opposite_halfedge_handle(m.halfedge_handle(v));  // incoming
  HH h = start;
  do {
    s.in.push_back(h);
    s.after.push_back(m.next_halfedge_handle(h));
    h = m.opposite_halfedge_handle(m.next_halfedge_handle(h));
  } while (h != start && s.in.size() <= 100000);
  return s;
}

std::vector<int> split_at(const NodeStar& s, const std::vector<bool>& dividing, int* count) {
  const size_t n = s.size();
  std::vector<int> g(n, 0);
  size_t first = n;
  for (size_t k = 0; k < n; ++k)
    if (dividing[k]) {
      first = k;
      break;
    }
  if (first == n) {
    *count = 1;
    return g;
  }
  // Start just after a dividing edge so each group is one contiguous run.
  int id = 0;
  for (size_t i = 1; i <= n; ++i) {
    size_t k = (first + i) % n;
    g[k] = id;
    if (dividing[k] && i < n) ++id;
  }
  *count = id + 1;
  return g;
}

std::vector<bool> convex_ridges(const SurfaceMesh& m, const NodeStar& s) {
  auto kind = OpenMesh::getProperty<OpenMesh::EdgeHandle, EdgeKind>(const_cast<SurfaceMesh&>(m),
                                                                    prop::edge_kind);
  std::vector<bool> d(s.size());
  for (size_t k = 0; k < s.size(); ++k)
    d[k] = kind[m.edge_handle(s.after[k])] == EdgeKind::convex_ridge;
  return d;
}

Vec3 group_direction(const SurfaceMesh& m, const std::vector<FH>& faces, const NormalOptions& o,
                     VH node) {
  std::vector<Vec3> n;
  for (FH f : faces) n.push_back(face_normal(m, f).normalized());
  Vec3 d = unique_average(n);
  if (visibility(d, n) < o.improve_below) d = most_visible(n, d, o.improve_below);
  const double vis = visibility(d, n);
  if (!(vis > o.visibility)) {
    std::ostringstream s;
    s << "no growth direction is visible from every face of a group at node " << node.idx()
      << " at " << to_string(point(m, node)) << " (best dot product " << vis << ", need > "
      << o.visibility << ")";
    throw GeometryError(s.str());
  }
  return d;
}

int outer_matched_segments(double turn, double H, double edge_length, double width, int most) {
  return std::clamp(static_cast<int>(std::ceil(turn * H / (width * edge_length) - 1e-9)), 1, most);
}

int BlendTemplate::fan_segments(double turn, double H, double edge_length) const {
  return outer_matched_segments(turn, H, edge_length, 1, 64);
}
int BlendTemplate::max_fan_segments() const { return std::numeric_limits<int>::max(); }
void BlendTemplate::cavity_curves(Context&, VH) const {}
void BlendTemplate::cusp_elements(BlendBuilder& b, EH e) const { cusp_stack(b, e); }
void BlendTemplate::ridge_elements(BlendBuilder& b, EH e) const { ridge_stack(b, e); }
void BlendTemplate::node_elements(BlendBuilder&, VH) const {}

}  // namespace prismesh
