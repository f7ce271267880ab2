// prismesh — what blend templates use to emit elements: curve vertices, Steiner points, cells.
// Every cell is emitted in the orientation its construction implies (never flipped to pass a
// test: a flipped cell would overlap its neighbours); a cell that is not valid that way is kept
// for the heights stage, which scales the layers until it is.
#pragma once
#include <array>
#include <functional>
#include <string>

#include "core/context.h"

namespace prismesh {

// The pieces of a cell (given in its positive order; repeated vertices collapse its faces)
// around an inner Steiner point s: a tet on each triangular face, a pyramid on each quad, or two
// tets on a quad that split(quad) says to split: it returns a vertex of the diagonal to split
// along, or -1 to keep the quad.
struct Piece {
  CellType type;
  std::array<int, 5> nodes;
};
using QuadSplit = std::function<int(const std::array<int, 4>&)>;
std::vector<Piece> pieces_around(CellType t, const int* nodes, int s, const QuadSplit& split);

class BlendBuilder {
 public:
  explicit BlendBuilder(Context& ctx);
  Context& ctx;
  SurfaceMesh& m;
  int layers() const { return ctx.law.n; }
  // Vertex of point i (0 = the wall node) of growth curve c; -1 above a curve stopped short of
  // N layers (ALGORITHM.md Sec. 9), and add() skips a cell with such a vertex, so every
  // template's stacks end where their curves do.
  int vertex(int curve, int i) const {
    return i <= ctx.curves.points[curve] ? static_cast<int>(ctx.curves.vertex(curve, i)) : -1;
  }
  const Vec3& p(int id) const { return ctx.mesh.points[id]; }
  int add_point(const Vec3& x);
  bool valid(CellType t, const int* nodes) const;
  double quality(CellType t, const int* nodes) const;  // min scaled Jacobian
  void add(CellType t, const int* nodes, CellInfo info) {
    for (int k = 0; k < cell_nodes(t); ++k)
      if (nodes[k] < 0) return;
    ctx.mesh.add(t, nodes, info);
  }
  const EdgeFan& fan(EH e) const { return fan_[e]; }
  // Marks the layer-1 wall prism of face f to be split so its side quad on the wall edge
  // (corner, other) faces its neighbour as two triangles through `corner` (cusp stacks).
  void split_wall_prism(FH f, int corner, int other) {
    wall_splits_.push_back({f.idx(), {corner, other}});
  }
  // Carries out the marked splits (Steiner point at each prism's centroid).
  void finish();
  NodeClass node_class(VH v) const { return cls_[v]; }

 private:
  OpenMesh::EProp<EdgeFan> fan_;
  OpenMesh::VProp<NodeClass> cls_;
  std::vector<std::pair<int, std::array<int, 2>>> wall_splits_;
};

}  // namespace prismesh
