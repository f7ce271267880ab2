// prismesh — cutting a half model's layers to the half.
#include "core/layers/halve.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/union_find.h"

namespace prismesh {
namespace {

// Each point's side: +1 on the half model's, -1 on the mirror's, 0 on the plane (moved onto it
// when within round-off).
std::vector<signed char> sides(std::vector<Vec3>& points, const SymmetryPlane& P, double tol) {
  std::vector<signed char> s(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const double h = P.height(points[i]);
    if (std::abs(h) <= tol) {
      points[i][P.axis] = P.value;
      s[i] = 0;
    } else {
      s[i] = h > 0 ? 1 : -1;
    }
  }
  return s;
}

// +1 if nodes lie on the half's side (none beyond the plane, one at least off it), -1 if on the
// mirror's, 0 if they cross the plane (or all lie on it).
int side_of(const std::vector<signed char>& s, const int* v, int n) {
  bool pos = false, neg = false;
  for (int k = 0; k < n; ++k) pos |= s[v[k]] > 0, neg |= s[v[k]] < 0;
  return pos && !neg ? 1 : neg && !pos ? -1 : 0;
}

[[noreturn]] void refuse_crossing(const Context& ctx, CellType t, const int* v, const CellInfo& i) {
  const VolumeMesh& M = ctx.mesh;
  Vec3 c = Vec3::Zero();
  for (int k = 0; k < cell_nodes(t); ++k) c += M.points[v[k]] / cell_nodes(t);
  std::ostringstream e;
  e << "a " << name(i.kind) << " " << name(t) << " in layer " << i.layer;
  if (i.node_class >= 0) e << " (" << name(static_cast<NodeClass>(i.node_class)) << ")";
  e << " near " << to_string(c) << " crosses the symmetry plane " << ctx.symmetry.name()
    << ": this blend is not cut by the plane along its cells' faces (fans of ridges lying in "
       "it and sphere caps of corners on it are; other templates at nodes on it may not be); "
       "mesh the whole body";
  throw GeometryError(e.str());
}

template <class Cells>
void keep_cells(Cells& cells, std::vector<CellInfo>& info, std::vector<char>& kept,
                const std::vector<signed char>& s, const Context& ctx, CellType t) {
  kept.assign(cells.size(), 0);
  size_t n = 0;
  for (size_t c = 0; c < cells.size(); ++c) {
    const int side = side_of(s, cells[c].data(), cell_nodes(t));
    if (side == 0) refuse_crossing(ctx, t, cells[c].data(), info[c]);
    if (side < 0) continue;
    kept[c] = 1;
    cells[n] = cells[c];
    info[n++] = info[c];
  }
  cells.resize(n);
  info.resize(n);
}

template <size_t N>
void keep_faces(std::vector<std::array<int, N>>& faces, std::vector<int>& tags,
                const std::vector<signed char>& s) {
  size_t n = 0;
  for (size_t f = 0; f < faces.size(); ++f)
    if (side_of(s, faces[f].data(), N) > 0) faces[n] = faces[f], tags[n++] = tags[f];
  faces.resize(n);
  tags.resize(n);
}

// The kept cells' faces with every corner on the plane, wound into the domain (their cells'
// outward order reversed).
void list_plane_faces(VolumeMesh& M, const std::vector<signed char>& s, int tag) {
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    for (size_t c = 0; c < M.count(ct); ++c) {
      const int* v = M.cell(ct, c);
      for (const auto& f : faces(ct)) {
        const int n = f[3] < 0 ? 3 : 4;
        bool on = true;
        for (int k = 0; k < n; ++k) on &= s[v[f[k]]] == 0;
        if (!on) continue;
        if (n == 3) {
          M.tris.push_back({v[f[0]], v[f[2]], v[f[1]]});
          M.tri_tags.push_back(tag);
        } else {
          M.quads.push_back({v[f[0]], v[f[3]], v[f[2]], v[f[1]]});
          M.quad_tags.push_back(tag);
        }
      }
    }
  }
}

// Drops the points nothing uses and renumbers what refers to them; returns the new id of each
// old point (-1: dropped).
std::vector<int> compact_points(Context& ctx) {
  VolumeMesh& M = ctx.mesh;
  std::vector<int> id(M.points.size(), -1);
  auto mark = [&](const int* v, int n) {
    for (int k = 0; k < n; ++k) id[v[k]] = 0;
  };
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    for (size_t c = 0; c < M.count(ct); ++c) mark(M.cell(ct, c), cell_nodes(ct));
  }
  for (const auto& f : M.tris) mark(f.data(), 3);
  for (const auto& f : M.quads) mark(f.data(), 4);
  int n = 0;
  long layer_points = 0;
  for (size_t i = 0; i < id.size(); ++i) {
    if (id[i] < 0) continue;
    id[i] = n;
    M.points[n++] = M.points[i];
    layer_points += static_cast<long>(i) < ctx.layer_points;
  }
  M.points.resize(n);
  ctx.layer_points = layer_points;
  auto renumber = [&](int* v, int k) {
    for (int i = 0; i < k; ++i) v[i] = id[v[i]];
  };
  for (auto& c : M.tets) renumber(c.data(), 4);
  for (auto& c : M.pyramids) renumber(c.data(), 5);
  for (auto& c : M.prisms) renumber(c.data(), 6);
  for (auto& c : M.hexes) renumber(c.data(), 8);
  for (auto& f : M.tris) renumber(f.data(), 3);
  for (auto& f : M.quads) renumber(f.data(), 4);
  return id;
}

// A curve keeps the points the half kept (a mirror node's: none), from its first on.
void renumber_curves(GrowthCurves& C, const std::vector<int>& id) {
  for (int j = 0; j < C.size(); ++j) {
    int kept = 0;
    while (kept < C.points[j] && id[C.first_vertex[j] + kept] >= 0) ++kept;
    if (kept > 0) C.first_vertex[j] = id[C.first_vertex[j]];
    C.points[j] = kept;
  }
}

}  // namespace

bool mirror_face(const Context& ctx, SurfaceMesh::FaceHandle f) {
  if (!ctx.symmetry.active()) return false;
  double h = 0;
  for (auto v : ctx.surface.fv_range(f)) h += ctx.symmetry.height(point(ctx.surface, v));
  return h < 0;
}

std::vector<std::array<Vec3, 3>> wall_triangles(const Context& ctx) {
  std::vector<std::array<Vec3, 3>> all = face_triangles(ctx.surface);
  if (!ctx.symmetry.active()) return all;
  std::vector<std::array<Vec3, 3>> half;
  for (auto f : ctx.surface.faces())
    if (!mirror_face(ctx, f)) half.push_back(all[f.idx()]);
  return half;
}

int symmetry_tag(const VolumeMesh& M) {
  for (const auto& t : M.tags)
    if (symmetry_axis(t.kind) >= 0) return t.id;
  return 0;
}

void halve_layers(Context& ctx) {
  if (!ctx.symmetry.active() || ctx.halved) return;
  const SymmetryPlane& P = ctx.symmetry;
  VolumeMesh& M = ctx.mesh;
  const double tol = 1e-10 * (ctx.bbox_hi - ctx.bbox_lo).norm();
  const std::vector<signed char> s = sides(M.points, P, tol);
  std::vector<char> kept_prisms, kept;
  keep_cells(M.tets, M.info[0], kept, s, ctx, CellType::tet);
  keep_cells(M.pyramids, M.info[1], kept, s, ctx, CellType::pyramid);
  keep_cells(M.prisms, M.info[2], kept_prisms, s, ctx, CellType::prism);
  keep_cells(M.hexes, M.info[3], kept, s, ctx, CellType::hex);
  // A face's wall prisms are all kept or all dropped, in order: its range counts the kept before.
  std::vector<size_t> before(kept_prisms.size() + 1, 0);
  for (size_t c = 0; c < kept_prisms.size(); ++c) before[c + 1] = before[c] + kept_prisms[c];
  for (size_t& f : ctx.face_prisms) f = before[std::min(f, kept_prisms.size())];
  keep_faces(M.tris, M.tri_tags, s);
  keep_faces(M.quads, M.quad_tags, s);
  int tag = 0;
  for (const auto& t : M.tags) tag = std::max(tag, t.id);
  M.tags.push_back({++tag, name(P.kind()), P.kind()});
  list_plane_faces(M, s, tag);
  // The envelope's half; a face of it on the plane would lie in the plane's facet.
  std::vector<std::array<int, 3>> envelope;
  for (const auto& t : ctx.envelope) {
    const int side = side_of(s, t.data(), 3);
    bool flat = true;
    for (int v : t) flat &= s[v] == 0;
    if (flat)
      throw GeometryError("the layer envelope has a face in the symmetry plane " + P.name() +
                          " near " + to_string(M.points[t[0]]) +
                          ": the layers there do not end on the plane");
    if (side > 0) envelope.push_back(t);
  }
  // Hole points inside a shell the plane cuts need not be kept (the fill's facet on the plane
  // leaves that shell's inside open to the outside, which TetGen removes); a mirror shell's goes
  // with it (a shell off the plane has its own, from its first face, an input one).
  std::vector<Vec3> holes;
  for (const Vec3& h : ctx.holes) {
    const double d = P.height(h);
    if (d > tol) holes.push_back(h);
  }
  ctx.holes = holes;
  const std::vector<int> id = compact_points(ctx);
  for (auto& t : envelope)
    for (int& v : t) v = id[v];
  ctx.envelope = std::move(envelope);
  renumber_curves(ctx.curves, id);
  ctx.halved = true;
}

void add_plane_faces(VolumeMesh& M, size_t first, const SymmetryPlane& P, int tag) {
  const auto& F = faces(CellType::tet);
  for (size_t c = first; c < M.tets.size(); ++c) {
    const auto& v = M.tets[c];
    for (const auto& f : F) {
      bool on = true;
      for (int k = 0; k < 3; ++k) on &= P.holds(M.points[v[f[k]]]);
      if (!on) continue;
      M.tris.push_back({v[f[0]], v[f[2]], v[f[1]]});
      M.tri_tags.push_back(tag);
    }
  }
}

std::vector<Vec3> footprint_points(const VolumeMesh& M, int tag) {
  UnionFind uf(static_cast<int>(M.points.size()));
  auto join = [&](const int* v, int n) {
    for (int k = 1; k < n; ++k) uf.join(v[0], v[k]);
  };
  for (size_t f = 0; f < M.tris.size(); ++f)
    if (M.tri_tags[f] == tag) join(M.tris[f].data(), 3);
  for (size_t f = 0; f < M.quads.size(); ++f)
    if (M.quad_tags[f] == tag) join(M.quads[f].data(), 4);
  std::vector<char> seen(M.points.size(), 0);
  std::vector<Vec3> out;
  auto take = [&](const int* v, int n) {
    char& s = seen[uf.find(v[0])];
    if (s) return;
    s = 1;
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < n; ++k) c += M.points[v[k]] / n;
    out.push_back(c);
  };
  for (size_t f = 0; f < M.tris.size(); ++f)
    if (M.tri_tags[f] == tag) take(M.tris[f].data(), 3);
  for (size_t f = 0; f < M.quads.size(); ++f)
    if (M.quad_tags[f] == tag) take(M.quads[f].data(), 4);
  return out;
}

}  // namespace prismesh
