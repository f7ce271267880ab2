// prismesh — blend templates: registered handlers for the node classes of Table 1 (ALGORITHM.md
// Sec. 5), chosen per class in the pipeline (normals.templates) with a default per class. A
// template decides a node's face groups and growth directions (Sec. 3), its fans, smoothing and
// cavity curves, and emits the elements of the blend cavities it owns (Sec. 4). Adding one is a
// source file under plugins/blend/ with a PRISMESH_TEMPLATE line, plus its test (CONTRIBUTING.md).
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/params.h"
#include "core/registry.h"
#include "core/surface_mesh.h"

namespace prismesh {

struct Context;
using VH = SurfaceMesh::VertexHandle;
using HH = SurfaceMesh::HalfedgeHandle;
using EH = SurfaceMesh::EdgeHandle;
using FH = SurfaceMesh::FaceHandle;

struct NormalOptions {
  double visibility = 0.1;     // smallest dot product of a direction with its group's faces
  double improve_below = 0.5;  // move toward the most visible direction below this
};

// The faces around a node in cyclic order: face k = face(in[k]); the edge between face k and
// face k+1 is edge(after[k]) (after[k] = next(in[k]), outgoing from the node).
struct NodeStar {
  VH v;
  std::vector<HH> in;
  std::vector<HH> after;
  size_t size() const { return in.size(); }
};
NodeStar node_star(const SurfaceMesh& m, VH v);

// Which star faces share a growth direction (group ids 0..n-1, contiguous in cyclic order).
struct NodeGroups {
  std::vector<int> face_group;
  std::vector<Vec3> direction;
};

// Groups split at the given star edges (dividing[k] true: the edge after face k divides).
std::vector<int> split_at(const NodeStar& s, const std::vector<bool>& dividing, int* count);
// One direction for a set of faces: unique average, improved toward the most visible one;
// throws GeometryError naming the node when no direction is visible with the margin.
Vec3 group_direction(const SurfaceMesh& m, const std::vector<FH>& faces, const NormalOptions& o,
                     VH node);
// Star edges that are convex ridges.
std::vector<bool> convex_ridges(const SurfaceMesh& m, const NodeStar& s);

class BlendBuilder;

// A template owns every decision about the nodes of the classes it is chosen for; the stages ask
// the template of a node's class and never test the class themselves.
class BlendTemplate {
 public:
  virtual ~BlendTemplate() = default;
  // Sec. 3: the face groups at a node and one direction per group.
  virtual NodeGroups groups(const SurfaceMesh& m, const NodeStar& s,
                            const NormalOptions& o) const = 0;
  // Sec. 6: a single-normal node in a concave region takes part in Laplacian smoothing.
  virtual bool smoothed() const { return false; }
  // Sec. II-D-3, Fig. 13: the blend directions along the convex ridges through the node are
  // smoothed (saddles, where the fans of both ridges must turn the same way).
  virtual bool smooths_ridges() const { return false; }
  // Sec. 3, II-B: the fan segments this node asks for across a dividing edge turning `turn`
  // radians, with layers `total_height` high and wall edges about `edge_length` long. A chain of
  // dividing edges gets the most any of its ends asks for, at most the least max_fan_segments of
  // its nodes. Default: outer-layer blend cells about as wide as the neighbouring outer prisms
  // (outer_matched_segments).
  virtual int fan_segments(double turn, double total_height, double edge_length) const;
  virtual int max_fan_segments() const;
  // Nodes with 3+ groups: add the growth curves of the node's cavity (before points exist).
  virtual void cavity_curves(Context& ctx, VH v) const;
  // The blend stack along edge e where this node keeps one curve and the other end has a fan
  // (Sec. II-C; default: edge_stacks.h's cusp stack).
  virtual void cusp_elements(BlendBuilder& b, EH e) const;
  // The blend stack along edge e with fans at both ends, asked of the end with fewer curves (a
  // ridge node before a corner; Sec. II-B; default: edge_stacks.h's ridge stack).
  virtual void ridge_elements(BlendBuilder& b, EH e) const;
  // Elements of the node's own cavity (corners).
  virtual void node_elements(BlendBuilder& b, VH v) const;
};

// ceil(turn H / (width L)) within [1, most]: the angle step that makes the outer layer's blend
// cells `width` times as wide as the outer prisms next to them (paper Sec. II-B).
int outer_matched_segments(double turn, double total_height, double edge_length, double width,
                           int most);

// A template's factory reads the template's own parameters (normals.templates.<class>), like a
// stage's constructor; templates without parameters have a default constructor.
struct TemplateInfo {
  NodeClass cls;
  std::function<std::unique_ptr<BlendTemplate>(Params&)> make;
};
using TemplateRegistry = Registry<TemplateInfo>;
// Entries are named "<node class>/<template>", e.g. "convex_convex_ridge/fan".
TemplateRegistry& template_registry();
// The default template name of a class ("<class>/<template>"), from the one table of defaults in
// blend_template.cpp, or "" when the class has none.
std::string default_template(NodeClass c);

template <class T>
std::unique_ptr<BlendTemplate> make_template(Params& p) {
  if constexpr (std::is_constructible_v<T, Params&>)
    return std::make_unique<T>(p);
  else
    return std::make_unique<T>();
}

// The templates in force, per node class (null: class not supported; nodes of it are an error).
struct TemplateChoice {
  std::array<std::shared_ptr<const BlendTemplate>, node_class_count> by_class;
  std::array<std::string, node_class_count> names;
  const BlendTemplate* of(NodeClass c) const { return by_class[static_cast<int>(c)].get(); }
};
// The default of every class, overridden by the blocks of `chosen` (class name -> its block:
// `template` names the template, or "refuse" to make nodes of the class an error; the other keys
// are the template's). Throws InputError naming the file and line.
TemplateChoice choose_templates(std::vector<std::pair<std::string, Params>>& chosen);

}  // namespace prismesh

#define PRISMESH_CONCAT_(a, b) a##b
#define PRISMESH_CONCAT(a, b) PRISMESH_CONCAT_(a, b)
// One line per (class, template) in the template's source file; a template class may serve
// several classes with one line each.
#define PRISMESH_TEMPLATE(Type, node_class, template_name, description)        \
  static const bool PRISMESH_CONCAT(prismesh_template_registered_, __LINE__) = \
      ::prismesh::template_registry().add(                                     \
          {std::string(::prismesh::name(node_class)) + "/" + template_name,    \
           description,                                                        \
           __FILE__,                                                           \
           __LINE__,                                                           \
           {node_class,                                                        \
            [](::prismesh::Params& p) { return ::prismesh::make_template<Type>(p); }}})
