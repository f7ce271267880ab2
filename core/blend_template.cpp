// prismesh — blend template registry and the node-star helpers templates share.
#include "core/blend_template.h"

#include <sstream>

#include "core/errors.h"
#include "core/geometry/node_normal.h"

namespace prismesh {

TemplateRegistry& template_registry() {
  static TemplateRegistry r("blend template");
  return r;
}

std::string default_template(NodeClass c) {
  std::string found;
  for (const auto* e : template_registry().sorted()) {
    if (e->make.cls != c || !e->make.is_default) continue;
    if (!found.empty())
      throw Error(std::string("two default blend templates for ") + name(c) + ": " + found +
                  " and " + e->name);
    found = e->name;
  }
  return found;
}

TemplateChoice choose_templates(const std::vector<std::pair<std::string, std::string>>& chosen,
                                const std::string& where) {
  TemplateChoice t;
  for (int c = 0; c < node_class_count; ++c)
    t.names[c] = default_template(static_cast<NodeClass>(c));
  for (const auto& [cls, tmpl] : chosen) {
    NodeClass c;
    try {
      c = node_class_from_name(cls);
    } catch (const std::out_of_range&) {
      std::string all;
      for (int i = 0; i < node_class_count; ++i)
        all += (i ? ", " : "") + std::string(name(NodeClass(i)));
      throw InputError(where, "unknown node class '" + cls + "' in templates (valid: " + all + ")");
    }
    if (tmpl == "refuse") {  // the user forbids this class: its nodes are an error
      t.names[static_cast<int>(c)].clear();
      continue;
    }
    const std::string full = cls + "/" + tmpl;
    if (!template_registry().find(full)) {
      std::string list;
      for (const auto* e : template_registry().sorted())
        if (e->make.cls == c) list += (list.empty() ? "" : ", ") + e->name.substr(cls.size() + 1);
      throw InputError(where, "no blend template '" + tmpl + "' for " + cls +
                                  " (valid: " + (list.empty() ? "none yet" : list) + ", refuse)");
    }
    t.names[static_cast<int>(c)] = full;
  }
  for (int c = 0; c < node_class_count; ++c)
    if (!t.names[c].empty()) t.by_class[c] = template_registry().find(t.names[c])->make.make();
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

int BlendTemplate::fan_segments(double, double, double) const { return 1; }
void BlendTemplate::cavity_curves(Context&, VH) const {}
void BlendTemplate::edge_elements(BlendBuilder&, EH) const {
  throw GeometryError("this blend template emits no edge blends");
}
void BlendTemplate::node_elements(BlendBuilder&, VH) const {}

}  // namespace prismesh
