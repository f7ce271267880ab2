// prismesh — the wall surface: an OpenMesh triangle mesh with double points, and the names of
// the OpenMesh properties that stages hand on to each other (one place for all of them).
#pragma once
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Utils/PropertyManager.hh>
#include <array>
#include <vector>

#include "core/node_class.h"
#include "core/vec.h"

namespace prismesh {

struct SurfaceTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using SurfaceMesh = OpenMesh::TriMesh_ArrayKernelT<SurfaceTraits>;

// Property names (persistent OpenMesh properties, written by the stage named in the comment).
namespace prop {
inline constexpr const char* patch = "prismesh:patch";                // face int, read_surface
inline constexpr const char* shell = "prismesh:shell";                // face int, read_surface
inline constexpr const char* edge_kind = "prismesh:edge_kind";        // edge EdgeKind, classify
inline constexpr const char* edge_turn = "prismesh:edge_turn";        // edge double (rad), classify
inline constexpr const char* node_class = "prismesh:node_class";      // vertex NodeClass, classify
inline constexpr const char* normal_set = "prismesh:normal_set";      // vertex NormalSet, normals
inline constexpr const char* corner_curve = "prismesh:corner_curve";  // halfedge int, normals:
// the growth curve that the face of a halfedge uses at the halfedge's target vertex.
inline constexpr const char* edge_fan = "prismesh:edge_fan";  // edge EdgeFan, layers
inline constexpr const char* cap = "prismesh:cap";            // vertex Cap, corner templates
}  // namespace prop

// The curves across an edge at each end, from the side of face(halfedge 0) to the side of
// face(halfedge 1): seq[0] at from_vertex(halfedge 0), seq[1] at its to_vertex. One curve at
// an end means the faces share it there; more are a fan (Sec. 3). An edge with one curve at both
// ends needs no blend.
struct EdgeFan {
  std::array<std::vector<int>, 2> seq;
  bool blended() const { return seq[0].size() > 1 || seq[1].size() > 1; }
};

// A corner cavity's outer topology: triangles of growth curves (Sec. 4, Fig. 9).
struct Cap {
  std::vector<std::array<int, 3>> triangles;
};

// The normals (growth directions) of one wall node: one per face group (ALGORITHM.md Sec. 3).
struct NormalSet {
  std::vector<Vec3> directions;
  std::vector<int> curves;  // growth-curve id of each direction
};

inline Vec3 point(const SurfaceMesh& m, SurfaceMesh::VertexHandle v) {
  const auto& p = m.point(v);
  return Vec3(p[0], p[1], p[2]);
}

// The corners of every face, in face order (the wall the validator compares the mesh with).
inline std::vector<std::array<Vec3, 3>> face_triangles(const SurfaceMesh& m) {
  std::vector<std::array<Vec3, 3>> out;
  out.reserve(m.n_faces());
  for (auto f : m.faces()) {
    std::array<Vec3, 3> t;
    int k = 0;
    for (auto v : m.fv_range(f)) t[k++] = point(m, v);
    out.push_back(t);
  }
  return out;
}

// Unnormalised face normal (twice the area), pointing into the fluid.
inline Vec3 face_normal(const SurfaceMesh& m, SurfaceMesh::FaceHandle f) {
  auto h = m.halfedge_handle(f);
  Vec3 a = point(m, m.from_vertex_handle(h));
  Vec3 b = point(m, m.to_vertex_handle(h));
  Vec3 c = point(m, m.to_vertex_handle(m.next_halfedge_handle(h)));
  return triangle_normal(a, b, c);
}

// Grows `ring` (nodes already taken) breadth first by `rings` rings of neighbours; take(u)
// decides and records whether node u joins (false if already taken or not wanted).
template <class Take>
void grow_rings(const SurfaceMesh& m, std::vector<int>& ring, int rings, Take take) {
  for (int r = 0; r < rings; ++r)
    for (size_t i = 0, n = ring.size(); i < n; ++i)
      for (auto u : m.vv_range(m.vertex_handle(ring[i])))
        if (take(u.idx())) ring.push_back(u.idx());
}

}  // namespace prismesh
