// prismesh — what blend templates use to emit elements: curve vertices, Steiner points, and
// cells added with their orientation fixed (a cell valid only when reversed is reversed) or
// refused with an error naming where.
#pragma once
#include <array>
#include <string>

#include "core/context.h"

namespace prismesh {

class BlendBuilder {
 public:
  explicit BlendBuilder(Context& ctx);
  Context& ctx;
  SurfaceMesh& m;
  int layers() const { return ctx.law.n; }
  // Vertex of point i (0 = the wall node) of growth curve c.
  int vertex(int curve, int i) const { return static_cast<int>(ctx.curves.vertex(curve, i)); }
  const Vec3& p(int id) const { return ctx.mesh.points[id]; }
  int add_point(const Vec3& x);
  // True when the cell, or its mirror, has all corner volumes positive; `nodes` is put in the
  // positive order.
  bool orient(CellType t, int* nodes) const;
  double quality(CellType t, const int* nodes) const;  // min scaled Jacobian
  void add(CellType t, int* nodes, CellInfo info, const std::string& where);
  const EdgeFan& fan(EH e) const { return fan_[e]; }
  NodeClass node_class(VH v) const { return cls_[v]; }

 private:
  OpenMesh::EProp<EdgeFan> fan_;
  OpenMesh::VProp<NodeClass> cls_;
};

}  // namespace prismesh
