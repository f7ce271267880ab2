// prismesh — blend templates: one registered handler per node class of Table 1 (ALGORITHM.md
// Sec. 5), chosen per class in the pipeline (normals.templates) with a default per class. A
// template decides a node's face groups and growth directions (Sec. 3) and emits the elements
// of the blend cavities it owns (Sec. 4). Adding a handler is one source file with one
// PRISMESH_TEMPLATE line, plus its test.
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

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

class BlendTemplate {
 public:
  virtual ~BlendTemplate() = default;
  // Sec. 3: the face groups at a node and one direction per group.
  virtual NodeGroups groups(const SurfaceMesh& m, const NodeStar& s,
                            const NormalOptions& o) const = 0;
  // Single-normal nodes in concave regions take part in Laplacian smoothing (Sec. 6).
  virtual bool smoothed() const { return false; }
  // Ridge templates: segments of the fan across a convex ridge of the given turn (radians), so
  // outer-layer blend cells match the neighbouring outer prisms (Sec. 3, II-B).
  virtual int fan_segments(double turn, double total_height, double edge_length) const;
  // Nodes with 3+ groups: add the growth curves of the node's cavity (before points exist).
  virtual void cavity_curves(Context& ctx, VH v) const;
  // Elements of the blend stack along edge e (ridge templates: fans at both ends; cusp
  // templates: this node has one curve, the other end a fan).
  virtual void edge_elements(BlendBuilder& b, EH e) const;
  // Elements of the node's own cavity (corners).
  virtual void node_elements(BlendBuilder& b, VH v) const;
};

struct TemplateInfo {
  NodeClass cls;
  bool is_default;
  std::function<std::unique_ptr<BlendTemplate>()> make;
};
using TemplateRegistry = Registry<TemplateInfo>;
// Entries are named "<node class>/<template>", e.g. "convex_convex_ridge/fan".
TemplateRegistry& template_registry();
// The default template name of a class, or "" when no template handles it yet.
std::string default_template(NodeClass c);

// The templates in force, per node class (null: class not supported; nodes of it are an error).
struct TemplateChoice {
  std::array<std::shared_ptr<const BlendTemplate>, node_class_count> by_class;
  std::array<std::string, node_class_count> names;
  const BlendTemplate* of(NodeClass c) const { return by_class[static_cast<int>(c)].get(); }
};
// Defaults overridden by `chosen` (class name -> template name, or "refuse" to make nodes of
// that class an error); throws InputError(where, ...).
TemplateChoice choose_templates(const std::vector<std::pair<std::string, std::string>>& chosen,
                                const std::string& where);

}  // namespace prismesh

#define PRISMESH_CONCAT_(a, b) a##b
#define PRISMESH_CONCAT(a, b) PRISMESH_CONCAT_(a, b)
// One line per (class, template) in the template's source file; a template class may serve
// several classes with one line each.
#define PRISMESH_TEMPLATE(Type, node_class, template_name, description, is_default) \
  static const bool PRISMESH_CONCAT(prismesh_template_registered_, __LINE__) =      \
      ::prismesh::template_registry().add(                                          \
          {std::string(::prismesh::name(node_class)) + "/" + template_name,         \
           description,                                                             \
           __FILE__,                                                                \
           __LINE__,                                                                \
           {node_class, is_default, [] { return std::make_unique<Type>(); }}})
