// prismesh — layer points and wall prisms.
#include "core/layers/layer_mesh.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/wall_distance.h"
#include "core/parallel.h"

namespace prismesh {
namespace {

// The stretch of every curve: 1, but for a node's only curve where the wall closes round it.
void set_stretch(const SurfaceMesh& m, GrowthCurves& C) {
  C.stretch.assign(C.size(), 1.0);
  C.stretch_depth.assign(C.size(), 0.0);
  if (C.max_stretch <= 1) return;
  std::vector<int> curves(m.n_vertices(), 0);
  for (int b : C.base) ++curves[b];
  parallel_ranges(C.size(), 4096, [&](size_t, size_t begin, size_t end) {
    std::vector<Triangle> star;
    for (int j = static_cast<int>(begin); j < static_cast<int>(end); ++j) {
      if (curves[C.base[j]] != 1 || C.unstretched[j]) continue;
      const auto v = m.vertex_handle(C.base[j]);
      star.clear();
      for (auto h : m.voh_range(v)) {
        if (m.is_boundary(h)) continue;
        const auto a = m.to_vertex_handle(h);
        const auto b = m.to_vertex_handle(m.next_halfedge_handle(h));
        star.push_back({point(m, a), point(m, b), face_normal(m, m.face_handle(h)).normalized()});
      }
      C.stretch[j] = offset_stretch(point(m, v), star, C.direction[j], C.max_stretch);
      C.stretch_depth[j] = star_reach(point(m, v), star);
    }
  });
}

// A half model's wall is the whole body mirrored, so a node on the plane has a star symmetric
// about it, and a curve there within a few degrees of the plane is put into it: its points are
// then exactly on the plane (the symmetry patch must be planar). The normals' solver leaves such
// curves up to 0.15 deg off (a half sphere); the projection keeps them visible, the visible cone
// of a symmetric star being symmetric and convex. A curve leaving the plane (a corner's cap
// there) is left as it is: the cut to the half refuses its cells.
void keep_in_plane(const SurfaceMesh& m, const SymmetryPlane& P, GrowthCurves& C) {
  if (!P.active()) return;
  constexpr double near_plane = 0.1;  // sin of the angle off it
  for (int j = 0; j < C.size(); ++j) {
    Vec3& d = C.direction[j];
    if (!P.holds(point(m, m.vertex_handle(C.base[j]))) || d[P.axis] == 0 ||
        std::abs(d[P.axis]) > near_plane)
      continue;
    d[P.axis] = 0;
    d.normalize();
  }
}

}  // namespace

void place_points(Context& ctx) {
  SurfaceMesh& m = ctx.surface;
  GrowthCurves& C = ctx.curves;
  const GrowthLaw& law = ctx.law;
  keep_in_plane(m, ctx.symmetry, C);
  for (int j = 0; j < C.size(); ++j) C.points[j] = std::min(law.n, C.limit[j]);
  set_stretch(m, C);
  const long nv = C.assign_vertex_ids(static_cast<long>(m.n_vertices()));
  VolumeMesh& M = ctx.mesh;
  M.clear();
  // Room for the blends' and the outer split's points, so adding a few does not move them all.
  M.points.reserve(nv + nv / 8 + 1024);
  M.points.resize(nv);
  ctx.layer_points = nv;
  for (auto v : m.vertices()) M.points[v.idx()] = point(m, v);
  std::vector<double> h(law.n + 1);
  for (int i = 0; i <= law.n; ++i) h[i] = law.height(i);
  // Each curve writes only its own points (ids by prefix sum, ALGORITHM.md Sec. 3): threads
  // over ranges of curves.
  parallel_ranges(C.size(), 4096, [&](size_t, size_t begin, size_t end) {
    for (int j = static_cast<int>(begin); j < static_cast<int>(end); ++j) {
      const Vec3 base = M.points[C.base[j]];
      const Vec3 d = C.direction[j];
      if (C.scale[j] >= 1) {
        for (int i = 1; i <= C.points[j]; ++i) M.points[C.vertex(j, i)] = base + d * C.arc(j, h[i]);
        continue;
      }
      const GrowthLaw g = law.reduced(C.scale[j]);
      for (int i = 1; i <= C.points[j]; ++i)
        M.points[C.vertex(j, i)] = base + d * C.arc(j, g.height(i));
    }
  });
}

void face_prisms(Context& ctx) {
  SurfaceMesh& m = ctx.surface;
  const GrowthCurves& C = ctx.curves;
  VolumeMesh& M = ctx.mesh;
  const int n = ctx.law.n;
  auto corner = OpenMesh::getProperty<OpenMesh::HalfedgeHandle, int>(m, prop::corner_curve);
  auto patch = OpenMesh::getProperty<OpenMesh::FaceHandle, int>(m, prop::patch);
  // Face f owns prisms face_prisms[f] .. face_prisms[f + 1] - 1 (f n .. f n + n - 1 when no curve
  // is stopped) and wall triangle f (after those already there): threads over ranges of faces.
  const size_t nf = m.n_faces();
  const int P = static_cast<int>(CellType::prism);
  const size_t p0 = M.prisms.size(), t0 = M.tris.size();
  std::vector<size_t>& first = ctx.face_prisms;
  first.assign(nf + 1, p0);
  for (size_t fi = 0; fi < nf; ++fi) {
    int k = n;
    for (auto hh : m.fh_range(m.face_handle(static_cast<int>(fi))))
      k = std::min(k, C.points[corner[hh]]);
    first[fi + 1] = first[fi] + static_cast<size_t>(k);
  }
  const size_t np = first[nf] - p0;
  // Room for the blend prisms likewise.
  M.prisms.reserve(p0 + np + np / 16 + 1024);
  M.info[P].reserve(M.prisms.capacity());
  M.prisms.resize(p0 + np);
  M.info[P].resize(p0 + np);
  M.tris.resize(t0 + nf);
  M.tri_tags.resize(t0 + nf);
  parallel_ranges(nf, 4096, [&](size_t, size_t begin, size_t end) {
    for (size_t fi = begin; fi < end; ++fi) {
      const auto f = m.face_handle(static_cast<int>(fi));
      int c[3], k = 0;
      for (auto hh : m.fh_range(f)) c[k++] = corner[hh];  // curve at each halfedge's target
      const int layers = static_cast<int>(first[fi + 1] - first[fi]);
      for (int i = 1; i <= layers; ++i) {
        auto& v = M.prisms[first[fi] + i - 1];
        for (int a = 0; a < 3; ++a) {
          v[a] = static_cast<int>(C.vertex(c[a], i - 1));
          v[a + 3] = static_cast<int>(C.vertex(c[a], i));
        }
        M.info[P][first[fi] + i - 1] = CellInfo{static_cast<std::int16_t>(i), CellKind::layer, -1};
      }
      M.tris[t0 + fi] = {static_cast<int>(C.vertex(c[0], 0)), static_cast<int>(C.vertex(c[1], 0)),
                         static_cast<int>(C.vertex(c[2], 0))};
      M.tri_tags[t0 + fi] = patch[f] + 1;
    }
  });
  M.tags.clear();
  for (size_t p = 0; p < ctx.patch_names.size(); ++p)
    M.tags.push_back({static_cast<int>(p) + 1, ctx.patch_names[p], BoundaryKind::wall});
}

bool trim_unused_layers(Context& ctx) {
  GrowthCurves& C = ctx.curves;
  const VolumeMesh& M = ctx.mesh;
  std::vector<int> owner(static_cast<size_t>(ctx.layer_points), -1), layer(owner.size(), 0);
  for (int j = 0; j < C.size(); ++j)
    for (int i = 1; i <= C.points[j]; ++i) owner[C.vertex(j, i)] = j, layer[C.vertex(j, i)] = i;
  std::vector<int> used(C.size(), 0);
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    for (size_t c = 0; c < M.count(ct); ++c) {
      const int* v = M.cell(ct, c);
      for (int k = 0; k < cell_nodes(ct); ++k)
        if (v[k] < ctx.layer_points && owner[v[k]] >= 0)
          used[owner[v[k]]] = std::max(used[owner[v[k]]], layer[v[k]]);
    }
  }
  bool changed = false;
  for (int j = 0; j < C.size(); ++j)
    if (used[j] < C.points[j]) C.limit[j] = used[j], changed = true;
  return changed;
}

bool layers_stopped(const Context& ctx) {
  for (int l : ctx.curves.limit)
    if (l < ctx.law.n) return true;
  return false;
}

}  // namespace prismesh
