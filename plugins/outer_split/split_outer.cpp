// prismesh — splitting layer cells with exposed quads, and the envelope.
#include "plugins/outer_split/split_outer.h"

#include <algorithm>

#include "core/errors.h"
#include "core/face_index.h"
#include "core/geometry/crossing_triangles.h"
#include "core/parallel.h"
#include "plugins/blend/builder.h"
#include "plugins/layers/layer_mesh.h"

namespace prismesh {
namespace {

// The envelope faces: those used by exactly one cell among the faces made only of outer
// points (the last point of each curve), in the order of their vertex sets. The layer region's
// boundary is the wall plus such faces, so only they are indexed, not every face of every layer
// cell, in about as many buckets as there are outer points (per-point arrays over all points
// were most of the index's time: 0.05-0.09 of 0.09-0.14 s on mesh 2).
// Where the last resort stopped curves short (ALGORITHM.md Sec. 9), the columns end at different
// layers and their tops and the sides of the taller ones are exposed too: every point of the
// curves at the stopped nodes and their neighbours is a candidate then.
std::vector<FaceRec> exposed_faces(const Context& ctx) {
  const VolumeMesh& M = ctx.mesh;
  const GrowthCurves& C = ctx.curves;
  std::vector<char> outer(M.points.size(), 0);
  for (int j = 0; j < C.size(); ++j) outer[C.vertex(j, C.points[j])] = 1;
  if (layers_stopped(ctx)) {
    const SurfaceMesh& m = ctx.surface;
    std::vector<char> near(m.n_vertices(), 0);
    for (int j = 0; j < C.size(); ++j)
      if (C.points[j] < ctx.law.n) {
        near[C.base[j]] = 1;
        for (auto u : m.vv_range(m.vertex_handle(C.base[j]))) near[u.idx()] = 1;
      }
    for (int j = 0; j < C.size(); ++j)
      if (near[C.base[j]])
        for (int i = 0; i <= C.points[j]; ++i) outer[C.vertex(j, i)] = 1;
  }
  FaceSelection sel;
  sel.listed = false;
  sel.only = &outer;
  sel.buckets = static_cast<size_t>(C.size());
  struct Part {
    std::vector<std::pair<std::array<int, 4>, FaceRec>> found;
    int shared = 0;  // the cells of the range's first face used by more than two (0: none)
  };
  const FaceIndex index(M, sel);
  // The wall's own triangles are exposed too (the layer-1 prisms' bottoms) where wall nodes are
  // candidates; they bound the layers on the wall's side, not the fill's.
  const int wall_nodes = static_cast<int>(ctx.surface.n_vertices());
  auto on_wall = [&](const std::array<int, 4>& c) {
    return c[3] < 0 && c[0] < wall_nodes && c[1] < wall_nodes && c[2] < wall_nodes;
  };
  // The groups on threads, in bucket ranges (each face's cell is a cache miss: family mesh 2's
  // 80k outer faces took 0.02-0.04 s on one); the sort below settles the order, and a fault is
  // reported from the first range that has one.
  const std::vector<size_t> ranges = index.bucket_ranges(1 << 13);
  std::vector<Part> parts(ranges.size() - 1);
  parallel_for(parts.size(), [&](size_t c) {
    Part& P = parts[c];
    index.for_each_group(
        [&](const FaceRec* f, int n) {
          if (n == 1 && !on_wall(f[0].cycle))
            P.found.push_back({face_key(f[0].cycle), f[0]});
          else if (n > 2 && !P.shared)
            P.shared = n;
        },
        ranges[c], ranges[c + 1]);
  });
  std::vector<std::pair<std::array<int, 4>, FaceRec>> found;
  for (const Part& P : parts) {
    if (P.shared)
      throw GeometryError("a layer face is shared by " + std::to_string(P.shared) + " cells");
    found.insert(found.end(), P.found.begin(), P.found.end());
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<FaceRec> out;
  out.reserve(found.size());
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

// One hole point per shell, inside its envelope: the centroid of a first-layer wall prism; where
// a shell has none left (the last resort stopped all its layers), a point just inside its
// largest wall triangle.
std::vector<Vec3> hole_points(Context& ctx) {
  SurfaceMesh& m = ctx.surface;
  const VolumeMesh& M = ctx.mesh;
  auto shell = OpenMesh::getProperty<OpenMesh::FaceHandle, int>(m, prop::shell);
  std::vector<int> with_prism(ctx.shell_count, -1), largest(ctx.shell_count, -1);
  std::vector<double> area(ctx.shell_count, -1);
  for (auto f : m.faces()) {
    const int s = shell[f];
    const size_t i = static_cast<size_t>(f.idx());
    if (with_prism[s] < 0 && ctx.face_prisms[i + 1] > ctx.face_prisms[i]) with_prism[s] = f.idx();
    const auto& t = M.tris[i];
    const double a = triangle_normal(M.points[t[0]], M.points[t[1]], M.points[t[2]]).norm();
    if (a > area[s]) area[s] = a, largest[s] = f.idx();
  }
  std::vector<Vec3> holes;
  for (int s = 0; s < ctx.shell_count; ++s) {
    Vec3 c = Vec3::Zero();
    if (with_prism[s] >= 0) {
      for (int v : M.prisms[ctx.face_prisms[with_prism[s]]]) c += M.points[v];
      holes.push_back(c / 6);
      continue;
    }
    const auto& t = M.tris[largest[s]];
    const Vec3 a = M.points[t[0]], b = M.points[t[1]], d = M.points[t[2]];
    const double shortest = std::min({(b - a).norm(), (d - b).norm(), (a - d).norm()});
    holes.push_back((a + b + d) / 3 - 1e-3 * shortest * triangle_normal(a, b, d).normalized());
  }
  return holes;
}

}  // namespace

SplitCounts split_outer(Context& ctx) {
  VolumeMesh& M = ctx.mesh;
  SplitCounts counts;
  ctx.holes = hole_points(ctx);
  auto exposed = exposed_faces(ctx);
  // Cells with an exposed quad.
  std::vector<std::pair<int, int>> split;  // (type, cell)
  for (const FaceRec& f : exposed)
    if (f.size() == 4) {
      const auto [t, c] = cell_of(M, f.owner);
      split.push_back({static_cast<int>(t), static_cast<int>(c)});
    }
  std::sort(split.begin(), split.end());
  split.erase(std::unique(split.begin(), split.end()), split.end());
  std::vector<std::array<int, 4>> exposed_quads;
  for (const FaceRec& f : exposed)
    if (f.size() == 4) exposed_quads.push_back(face_key(f.cycle));
  std::sort(exposed_quads.begin(), exposed_quads.end());

  BlendBuilder b(ctx);
  std::array<std::vector<char>, cell_type_count> removed;
  for (int t = 0; t < cell_type_count; ++t) removed[t].assign(M.count(static_cast<CellType>(t)), 0);
  // The exposed quads among a cell's faces.
  auto exposed_quads_of = [&](CellType ct, const int* v) {
    std::vector<std::array<int, 4>> out;
    for (const auto& f : faces(ct)) {
      if (f[3] < 0) continue;
      std::array<int, 4> q = {v[f[0]], v[f[1]], v[f[2]], v[f[3]]};
      if (std::binary_search(exposed_quads.begin(), exposed_quads.end(), face_key(q)))
        out.push_back(q);
    }
    return out;
  };
  // Each cell's Steiner point is numbered first, in order; then the cells are split on threads,
  // each moving only its own point (its pieces use no other cell's), and their pieces and
  // envelope triangles are gathered in order: the same mesh as one cell after the other.
  std::vector<int> steiner(split.size());
  std::vector<Vec3> centre(split.size(), Vec3::Zero());
  for (size_t k = 0; k < split.size(); ++k) {
    const auto [t, c] = split[k];
    const CellType ct = static_cast<CellType>(t);
    const int* v = M.cell(ct, c);
    for (int j = 0; j < cell_nodes(ct); ++j) centre[k] += M.points[v[j]] / cell_nodes(ct);
    steiner[k] = b.add_point(centre[k]);
  }
  struct Outcome {
    std::vector<Piece> pieces;
    std::vector<std::array<int, 3>> envelope;
    bool capped = false;  // the cell kept, a pyramid on its exposed quad
  };
  std::vector<Outcome> outcome(split.size());
  auto close = [&](size_t k, bool may_cap) {
    const auto [t, c] = split[k];
    const CellType ct = static_cast<CellType>(t);
    const int* v = M.cell(ct, c);
    const int s = steiner[k];
    Outcome& o = outcome[k];
    o = Outcome{};
    const Vec3 mid = centre[k];
    const auto outer_quads = exposed_quads_of(ct, v);
    // A pyramid standing on the exposed quad (paper Sec. II-F): the cell stays whole and four
    // triangles shield its quad. Its apex `rise` times the quad's shortest (or mean) side above
    // it; false if no such pyramid is valid.
    auto cap = [&](bool shortest) {
      const auto& q = outer_quads[0];
      Vec3 qc = Vec3::Zero();
      double len = shortest ? 1e300 : 0;
      for (int j = 0; j < 4; ++j) {
        const double side = (M.points[q[j]] - M.points[q[(j + 1) % 4]]).norm();
        qc += M.points[q[j]] / 4, len = shortest ? std::min(len, side) : len + side / 4;
      }
      const Vec3 normal =
          (M.points[q[2]] - M.points[q[0]]).cross(M.points[q[3]] - M.points[q[1]]).normalized();
      for (double rise : {0.5, 1.0, 0.25, 2.0, 4.0}) {
        M.points[s] = qc + rise * len * normal;
        const int pyr[5] = {q[0], q[1], q[2], q[3], s};
        if (b.valid(CellType::pyramid, pyr)) {
          o.pieces.push_back({CellType::pyramid, {q[0], q[1], q[2], q[3], s}});
          for (int j = 0; j < 4; ++j) o.envelope.push_back({q[j], q[(j + 1) % 4], s});
          o.capped = true;
          return true;
        }
      }
      return false;
    };
    // The cap first, and low (half the quad's shortest side: a fan hex's outer quad is long
    // along the ridge and narrow across it, and a taller cap reaches into the fronts beside it).
    // Splitting a thin outer cell at its centroid makes flat pyramids, whose shared faces were
    // most of the faces checkMesh finds severely non-orthogonal on real CAD.
    if (may_cap && outer_quads.size() == 1 && cap(true)) return;
    // Otherwise (two exposed quads, or no valid cap) the cell is split: the centroid (Sec. II-F)
    // and the shorter diagonal of the exposed quad, unless a twisted outer cell needs the other
    // diagonal or the point moved away from the exposed face: of these candidates the one whose
    // worst piece is best is taken.
    Vec3 outer = Vec3::Zero();
    int n_outer = 0;
    for (const auto& q : outer_quads)
      for (int w : q) outer += M.points[w], ++n_outer;
    outer /= std::max(n_outer, 1);
    std::vector<Piece> best_pieces;
    double best = -1e300;
    Vec3 best_s = mid;
    for (int longer = 0; longer < 2; ++longer) {
      auto exposed_quad = [&](const std::array<int, 4>& q) {
        if (!std::binary_search(exposed_quads.begin(), exposed_quads.end(), face_key(q))) return -1;
        const bool d02 =
            (M.points[q[0]] - M.points[q[2]]).norm() <= (M.points[q[1]] - M.points[q[3]]).norm();
        return d02 != (longer == 1) ? q[0] : q[1];
      };
      for (double f : {0.0, 0.3, 0.6}) {
        M.points[s] = mid + f * (mid - outer);
        auto ps = pieces_around(ct, v, s, exposed_quad);
        double q = 1e300;
        for (const Piece& p : ps)
          q = std::min(q,
                       b.valid(p.type, p.nodes.data()) ? b.quality(p.type, p.nodes.data()) : -1.0);
        if (q > best + 1e-12) best = q, best_pieces = ps, best_s = M.points[s];
      }
    }
    // A cell too twisted to split: the cap after all, as tall as the quad is wide on average.
    if (best <= 0 && outer_quads.size() == 1 && cap(false)) return;
    M.points[s] = best_s;
    o.pieces = best_pieces;
    // A tet on half an exposed quad: its base, the other way round, faces the fill.
    for (const Piece& p : best_pieces) {
      if (p.type != CellType::tet) continue;
      for (const auto& q : outer_quads)
        if (std::count(q.begin(), q.end(), p.nodes[0]) &&
            std::count(q.begin(), q.end(), p.nodes[1]) &&
            std::count(q.begin(), q.end(), p.nodes[2]))
          o.envelope.push_back({p.nodes[0], p.nodes[2], p.nodes[1]});
    }
  };
  parallel_for(split.size(), [&](size_t k) { close(k, ctx.cap_outer); });
  // The envelope but the cells' pieces: the exposed triangles and the wall triangles whose
  // layers the last resort stopped at none (wound as the wall, into the fluid).
  std::vector<std::array<int, 3>> kept;
  for (const FaceRec& f : exposed)
    if (f.size() == 3) kept.push_back({f.cycle[0], f.cycle[1], f.cycle[2]});
  for (size_t f = 0; f + 1 < ctx.face_prisms.size(); ++f)
    if (ctx.face_prisms[f + 1] == ctx.face_prisms[f]) kept.push_back(M.tris[f]);
  // A cap must not cross the envelope beside it (at a saddle or a concave junction its slopes
  // can): such cells are split instead, as the collisions stage would otherwise reduce them.
  if (ctx.cap_outer) {
    std::vector<std::array<int, 3>> E = kept;
    std::vector<long> cap_of(E.size(), -1);  // the cell whose cap each triangle is, or -1
    for (size_t k = 0; k < split.size(); ++k)
      for (const auto& tri : outcome[k].envelope)
        E.push_back(tri), cap_of.push_back(outcome[k].capped ? static_cast<long>(k) : -1);
    std::vector<char> uncap(split.size(), 0);
    for (const auto& pr : crossing_triangles(M.points, E))
      for (int i : pr)
        if (cap_of[i] >= 0) uncap[cap_of[i]] = 1;
    for (size_t k = 0; k < split.size(); ++k)
      if (uncap[k]) close(k, false);
  }
  std::vector<std::pair<CellType, std::vector<int>>> pieces;
  std::vector<CellInfo> piece_info;
  std::vector<std::array<int, 3>> new_envelope;
  long capped = 0;
  for (size_t k = 0; k < split.size(); ++k) {
    const auto [t, c] = split[k];
    CellInfo info = M.info[t][c];
    info.kind = CellKind::outer_split;
    for (const Piece& p : outcome[k].pieces) {
      pieces.push_back(
          {p.type, std::vector<int>(p.nodes.begin(), p.nodes.begin() + cell_nodes(p.type))});
      piece_info.push_back(info);
    }
    new_envelope.insert(new_envelope.end(), outcome[k].envelope.begin(), outcome[k].envelope.end());
    if (outcome[k].capped)
      ++capped;  // cell kept; its quad is covered by 4 triangles, not 2
    else
      removed[t][c] = 1;
  }
  // Drop the split cells (order kept), then add their pieces.
  auto compact = [&](auto& cells, int t) {
    const auto& r = removed[t];
    size_t w = static_cast<size_t>(std::find(r.begin(), r.end(), 1) - r.begin());
    for (size_t i = w; i < cells.size(); ++i)
      if (!removed[t][i]) cells[w] = cells[i], M.info[t][w] = M.info[t][i], ++w;
    cells.resize(w);
    M.info[t].resize(w);
  };
  compact(M.tets, 0);
  compact(M.pyramids, 1);
  compact(M.prisms, 2);
  compact(M.hexes, 3);
  for (size_t i = 0; i < pieces.size(); ++i)
    b.add(pieces[i].first, pieces[i].second.data(), piece_info[i]);

  ctx.envelope = std::move(kept);
  if (new_envelope.size() != 2 * exposed_quads.size() + 2 * capped)
    throw GeometryError("the outer split left " + std::to_string(exposed_quads.size()) +
                        " exposed quads incompletely covered");
  ctx.envelope.insert(ctx.envelope.end(), new_envelope.begin(), new_envelope.end());
  counts.cells_capped = capped;
  counts.cells_split = static_cast<long>(split.size()) - capped;
  counts.envelope = static_cast<long>(ctx.envelope.size());
  return counts;
}

}  // namespace prismesh
