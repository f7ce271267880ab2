// prismesh — the volume mesh: points, flat cell arrays and tagged boundary faces.
// Node orderings are Gmsh's (= AFLR3 UGRID for tet, prism, hex): a positive element has
// det(v1-v0, v2-v0, v3-v0) > 0 (tet, prism) and det(v1-v0, v3-v0, v4-v0) > 0 (pyramid, hex);
// boundary faces are wound so their right-hand normal points into the domain.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/vec.h"

namespace prismesh {

enum class CellType : int { tet = 0, pyramid = 1, prism = 2, hex = 3 };
inline constexpr int cell_type_count = 4;
int cell_nodes(CellType t);
const char* name(CellType t);

// What made a cell, for reports and the VTU cell data (lets a user see blends in ParaView).
enum class CellKind : std::uint8_t {
  layer = 0,     // extruded from a wall triangle
  ridge_blend,   // convex-ridge blend (prism in layer 1, hexes above)
  cusp_blend,    // convex-cusp wedge split (tets, pyramids) and prisms above
  corner_blend,  // corner cap elements
  outer_split,   // pieces of a split exposed outer-layer hex
  inviscid,      // TetGen
};
const char* name(CellKind k);

struct CellInfo {
  std::int16_t layer = 0;  // 1..N in the boundary layer, 0 inviscid
  CellKind kind = CellKind::inviscid;
  std::int8_t node_class = -1;  // NodeClass of the source node of a blend, -1 otherwise
};

// A boundary patch's type; the integer is the VTU boundary file's `patch_kind`. A symmetry
// plane's kind names its axis, as FUN3D's codes do.
enum class BoundaryKind : int {
  wall = 0,
  farfield = 1,
  inlet = 2,
  outlet = 3,
  symmetry_x = 4,
  symmetry_y = 5,
  symmetry_z = 6
};
inline BoundaryKind symmetry_kind(int axis) { return static_cast<BoundaryKind>(4 + axis); }
// The axis of a symmetry kind, -1 for the others.
inline int symmetry_axis(BoundaryKind k) {
  const int i = static_cast<int>(k);
  return i >= 4 && i <= 6 ? i - 4 : -1;
}
// FUN3D's .mapbc code of a kind (4000 viscous wall, 5000 farfield, 6661/6662/6663 x/y/z
// symmetry, 7011 subsonic inflow, 7012 subsonic outflow), and the kind of a code (any other: a
// wall, as AFLR3 reads 4000-4999).
int mapbc_code(BoundaryKind k);
BoundaryKind kind_of_mapbc(long long code);
// The kind a Gmsh physical name stands for: farfield, inlet, outlet, symmetry_x/y/z (the names
// the writers give), else a wall.
BoundaryKind kind_of_name(const std::string& name);
// The name the writers give a kind's patch when it has none of its own (not for walls).
const char* name(BoundaryKind k);

struct BoundaryTag {
  int id = 0;
  std::string name;
  BoundaryKind kind = BoundaryKind::wall;
};

// An allocator that leaves elements made without a value uninitialised: a stage that resizes a
// cell array and then writes every cell (on threads) touches its memory once, not after a zero
// fill on one thread (for the wall prisms, a third of the layers stage's time on large walls).
template <class T>
struct NoInit : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = NoInit<U>;
  };
  NoInit() = default;
  template <class U>
  NoInit(const NoInit<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};
// The nodes of cells of N nodes each; resize leaves new cells unset (NoInit).
template <int N>
using CellArray = std::vector<std::array<int, N>, NoInit<std::array<int, N>>>;

struct VolumeMesh {
  std::vector<Vec3> points;
  CellArray<4> tets;
  CellArray<5> pyramids;
  CellArray<6> prisms;
  CellArray<8> hexes;
  std::array<std::vector<CellInfo>, cell_type_count> info;  // per cell, same order as arrays

  std::vector<std::array<int, 3>> tris;
  std::vector<int> tri_tags;
  std::vector<std::array<int, 4>> quads;
  std::vector<int> quad_tags;
  std::vector<BoundaryTag> tags;  // ascending id

  // Empties the mesh but keeps the arrays' storage (the layer mesh is rebuilt in rounds).
  void clear();
  size_t cell_count() const { return tets.size() + pyramids.size() + prisms.size() + hexes.size(); }
  size_t count(CellType t) const;
  // Nodes of cell i of type t (pointer to the first of cell_nodes(t) ints).
  const int* cell(CellType t, size_t i) const;
  void add(CellType t, const int* nodes, CellInfo info);
};

// Corner tetrahedra of each type: corner k is det(p[c[1]]-p[c[0]], p[c[2]]-p[c[0]],
// p[c[3]]-p[c[0]]).
struct Corner {
  int v, a, b, c;
};
const std::vector<Corner>& corners(CellType t);
// Faces of each type, wound outward (right-hand normal out of the cell); size 3 or 4 (-1 pad).
const std::vector<std::array<int, 4>>& faces(CellType t);

// Smallest scaled corner Jacobian det/(|a||b||c|) of one cell (negative = inverted).
double min_scaled_jacobian(const std::vector<Vec3>& p, CellType t, const int* nodes);
double min_corner_det(const std::vector<Vec3>& p, CellType t, const int* nodes);
// Both at once.
struct CornerQuality {
  double min_det, min_scaled;
};
CornerQuality corner_quality(const std::vector<Vec3>& p, CellType t, const int* nodes);
// Divergence-theorem volume of one cell, quads split at their smallest vertex id (a tet's: its
// corner determinant / 6, the same value).
double cell_volume(const std::vector<Vec3>& p, CellType t, const int* nodes, const Vec3& ref);
// Signed contribution (p0-ref).((p1-ref)x(p2-ref))/6 of a face, quads split at the smallest id.
double face_volume(const std::vector<Vec3>& p, const int* face, int n, const Vec3& ref);

}  // namespace prismesh
