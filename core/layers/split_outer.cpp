// prismesh — splitting layer cells with exposed quads, and the envelope.
#include "core/layers/split_outer.h"

#include <algorithm>

#include "core/errors.h"
#include "core/face_index.h"
#include "core/geometry/crossing_triangles.h"
#include "core/layers/builder.h"
#include "core/layers/layer_mesh.h"
#include "core/parallel.h"

namespace prismesh {
namespace {

// The envelope faces: those used by exactly one cell among the faces made only of outer
// points (the last point of each curve), in the order of their vertex sets. The layer region's
// boundary is the wall plus such faces, so only they are indexed, not every face of every layer
// cell, in about as many buckets as there are outer points (per-point arrays over all points
// were most of the index's time).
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
  // The groups on threads, in bucket ranges (each face's cell is a cache miss); the sort below
  // settles the order, and a fault is reported from the first range that has one.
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

// What closing one cell gave: its pieces (or, capped, a pyramid beside the kept cell) and the
// envelope triangles over its exposed quads.
struct Outcome {
  std::vector<Piece> pieces;
  std::vector<std::array<int, 3>> envelope;
  bool capped = false;  // the cell kept, a pyramid on its exposed quad
};

// Closes the exposed quads of the layer cells (Sec. II-F, ALGORITHM.md Sec. 7, 9): one Steiner
// point per cell, numbered in cell order; each cell then closed on its own (on threads, moving
// only its own point), the results gathered in order: the same mesh as one cell after another.
class QuadCloser {
 public:
  QuadCloser(Context& ctx, const std::vector<FaceRec>& exposed) : ctx_(ctx), M_(ctx.mesh), b_(ctx) {
    for (const FaceRec& f : exposed)
      if (f.size() == 4) {
        const auto [t, c] = cell_of(M_, f.owner);
        split_.push_back({static_cast<int>(t), static_cast<int>(c)});
        quads_.push_back(face_key(f.cycle));
      }
    std::sort(split_.begin(), split_.end());
    split_.erase(std::unique(split_.begin(), split_.end()), split_.end());
    std::sort(quads_.begin(), quads_.end());
    steiner_.resize(split_.size());
    centre_.assign(split_.size(), Vec3::Zero());
    for (size_t k = 0; k < split_.size(); ++k) {
      const auto [ct, v] = cell(k);
      for (int j = 0; j < cell_nodes(ct); ++j) centre_[k] += M_.points[v[j]] / cell_nodes(ct);
      steiner_[k] = b_.add_point(centre_[k]);
    }
    outcome_.resize(split_.size());
  }

  void close_all(bool may_cap) {
    parallel_for(split_.size(), [&](size_t k) { close(k, may_cap); });
  }

  // A cap must not cross the envelope beside it (at a saddle or a concave junction its slopes
  // can): such cells are split instead, as the collisions stage would otherwise reduce them.
  void uncap_crossing(const std::vector<std::array<int, 3>>& kept) {
    std::vector<std::array<int, 3>> E = kept;
    std::vector<long> cap_of(E.size(), -1);  // the cell whose cap each triangle is, or -1
    for (size_t k = 0; k < split_.size(); ++k)
      for (const auto& tri : outcome_[k].envelope)
        E.push_back(tri), cap_of.push_back(outcome_[k].capped ? static_cast<long>(k) : -1);
    std::vector<char> uncap(split_.size(), 0);
    for (const auto& pr : crossing_triangles(M_.points, E))
      for (int i : pr)
        if (cap_of[i] >= 0) uncap[cap_of[i]] = 1;
    for (size_t k = 0; k < split_.size(); ++k)
      if (uncap[k]) close(k, false);
  }

  // Replaces the split cells by their pieces (the others' order kept), adds the caps, and
  // returns the envelope triangles over the exposed quads.
  std::vector<std::array<int, 3>> apply(SplitCounts& counts) {
    std::array<std::vector<char>, cell_type_count> removed;
    for (int t = 0; t < cell_type_count; ++t)
      removed[t].assign(M_.count(static_cast<CellType>(t)), 0);
    std::vector<std::pair<Piece, CellInfo>> pieces;
    std::vector<std::array<int, 3>> envelope;
    for (size_t k = 0; k < split_.size(); ++k) {
      const auto [t, c] = split_[k];
      CellInfo info = M_.info[t][c];
      info.kind = CellKind::outer_split;
      for (const Piece& p : outcome_[k].pieces) pieces.push_back({p, info});
      envelope.insert(envelope.end(), outcome_[k].envelope.begin(), outcome_[k].envelope.end());
      if (outcome_[k].capped)
        ++counts.cells_capped;  // cell kept; its quad is covered by 4 triangles, not 2
      else
        removed[t][c] = 1;
    }
    compact(M_.tets, 0, removed[0]);
    compact(M_.pyramids, 1, removed[1]);
    compact(M_.prisms, 2, removed[2]);
    compact(M_.hexes, 3, removed[3]);
    for (const auto& [p, info] : pieces) b_.add(p.type, p.nodes.data(), info);
    counts.cells_split = static_cast<long>(split_.size()) - counts.cells_capped;
    if (envelope.size() != 2 * quads_.size() + 2 * counts.cells_capped)
      throw GeometryError("the outer split left " + std::to_string(quads_.size()) +
                          " exposed quads incompletely covered");
    return envelope;
  }

 private:
  std::pair<CellType, const int*> cell(size_t k) const {
    const CellType ct = static_cast<CellType>(split_[k].first);
    return {ct, M_.cell(ct, split_[k].second)};
  }
  bool exposed(const std::array<int, 4>& q) const {
    return std::binary_search(quads_.begin(), quads_.end(), face_key(q));
  }
  // The exposed quads among a cell's faces.
  std::vector<std::array<int, 4>> exposed_quads_of(CellType ct, const int* v) const {
    std::vector<std::array<int, 4>> out;
    for (const auto& f : faces(ct)) {
      if (f[3] < 0) continue;
      std::array<int, 4> q = {v[f[0]], v[f[1]], v[f[2]], v[f[3]]};
      if (exposed(q)) out.push_back(q);
    }
    return out;
  }

  void close(size_t k, bool may_cap) {
    const auto [ct, v] = cell(k);
    Outcome& o = outcome_[k];
    o = Outcome{};
    const auto quads = exposed_quads_of(ct, v);
    // The cap first, and low (half the quad's shortest side: a fan hex's outer quad is long
    // along the ridge and narrow across it, and a taller cap reaches into the fronts beside it).
    // Splitting a thin outer cell at its centroid makes flat pyramids, whose shared faces were
    // most of the faces checkMesh finds severely non-orthogonal on real CAD.
    if (may_cap && quads.size() == 1 && cap(k, quads[0], true)) return;
    const double best = split_cell(k, quads);
    // A cell too twisted to split: the cap after all, as tall as the quad is wide on average.
    if (best <= 0 && quads.size() == 1) {
      const Vec3 at = M_.points[steiner_[k]];
      if (cap(k, quads[0], false)) return;
      M_.points[steiner_[k]] = at;
    }
    // A tet on half an exposed quad: its base, the other way round, faces the fill.
    for (const Piece& p : o.pieces) {
      if (p.type != CellType::tet) continue;
      for (const auto& q : quads)
        if (std::count(q.begin(), q.end(), p.nodes[0]) &&
            std::count(q.begin(), q.end(), p.nodes[1]) &&
            std::count(q.begin(), q.end(), p.nodes[2]))
          o.envelope.push_back({p.nodes[0], p.nodes[2], p.nodes[1]});
    }
  }

  // A pyramid standing on the exposed quad q (paper Sec. II-F): the cell stays whole and four
  // triangles shield its quad. Its apex `rise` times the quad's shortest (or mean) side above
  // it; false if no such pyramid is valid.
  bool cap(size_t k, const std::array<int, 4>& q, bool shortest) {
    const int s = steiner_[k];
    Outcome& o = outcome_[k];
    Vec3 qc = Vec3::Zero();
    double len = shortest ? 1e300 : 0;
    for (int j = 0; j < 4; ++j) {
      const double side = (M_.points[q[j]] - M_.points[q[(j + 1) % 4]]).norm();
      qc += M_.points[q[j]] / 4, len = shortest ? std::min(len, side) : len + side / 4;
    }
    const Vec3 normal =
        (M_.points[q[2]] - M_.points[q[0]]).cross(M_.points[q[3]] - M_.points[q[1]]).normalized();
    for (double rise : {0.5, 1.0, 0.25, 2.0, 4.0}) {
      M_.points[s] = qc + rise * len * normal;
      const int pyr[5] = {q[0], q[1], q[2], q[3], s};
      if (b_.valid(CellType::pyramid, pyr)) {
        o.pieces = {{CellType::pyramid, {q[0], q[1], q[2], q[3], s}}};
        o.envelope.clear();
        for (int j = 0; j < 4; ++j) o.envelope.push_back({q[j], q[(j + 1) % 4], s});
        o.capped = true;
        return true;
      }
    }
    return false;
  }

  // The split (two exposed quads, or no valid cap): the centroid (Sec. II-F) and the shorter
  // diagonal of each exposed quad, unless a twisted outer cell needs the other diagonal or the
  // point moved away from the exposed face: of these candidates the one whose worst piece is
  // best is taken, into outcome k. Returns that piece's quality (<= 0: none valid).
  double split_cell(size_t k, const std::vector<std::array<int, 4>>& quads) {
    const auto [ct, v] = cell(k);
    const int s = steiner_[k];
    const Vec3 mid = centre_[k];
    Vec3 outer = Vec3::Zero();
    int n_outer = 0;
    for (const auto& q : quads)
      for (int w : q) outer += M_.points[w], ++n_outer;
    outer /= std::max(n_outer, 1);
    std::vector<Piece> best_pieces;
    double best = -1e300;
    Vec3 best_s = mid;
    for (int longer = 0; longer < 2; ++longer) {
      auto diagonal_from = [&](const std::array<int, 4>& q) {
        if (!exposed(q)) return -1;
        const bool d02 = (M_.points[q[0]] - M_.points[q[2]]).norm() <=
                         (M_.points[q[1]] - M_.points[q[3]]).norm();
        return d02 != (longer == 1) ? q[0] : q[1];
      };
      for (double f : {0.0, 0.3, 0.6}) {
        M_.points[s] = mid + f * (mid - outer);
        auto ps = pieces_around(ct, v, s, diagonal_from);
        double q = 1e300;
        for (const Piece& p : ps)
          q = std::min(
              q, b_.valid(p.type, p.nodes.data()) ? b_.quality(p.type, p.nodes.data()) : -1.0);
        if (q > best + 1e-12) best = q, best_pieces = ps, best_s = M_.points[s];
      }
    }
    M_.points[s] = best_s;
    outcome_[k].pieces = best_pieces;
    return best;
  }

  // Drops the removed cells of type t, keeping the others' order.
  template <class Cells>
  void compact(Cells& cells, int t, const std::vector<char>& removed) {
    size_t w = static_cast<size_t>(std::find(removed.begin(), removed.end(), 1) - removed.begin());
    for (size_t i = w; i < cells.size(); ++i)
      if (!removed[i]) cells[w] = cells[i], M_.info[t][w] = M_.info[t][i], ++w;
    cells.resize(w);
    M_.info[t].resize(w);
  }

  Context& ctx_;
  VolumeMesh& M_;
  BlendBuilder b_;
  std::vector<std::pair<int, int>> split_;  // (type, cell) of each cell with an exposed quad
  std::vector<std::array<int, 4>> quads_;   // the exposed quads' keys, sorted
  std::vector<int> steiner_;
  std::vector<Vec3> centre_;
  std::vector<Outcome> outcome_;
};

// The envelope but the closed quads: the exposed triangles and the wall triangles whose layers
// the last resort stopped at none (wound as the wall, into the fluid).
std::vector<std::array<int, 3>> kept_envelope(const Context& ctx,
                                              const std::vector<FaceRec>& exposed) {
  std::vector<std::array<int, 3>> kept;
  for (const FaceRec& f : exposed)
    if (f.size() == 3) kept.push_back({f.cycle[0], f.cycle[1], f.cycle[2]});
  for (size_t f = 0; f + 1 < ctx.face_prisms.size(); ++f)
    if (ctx.face_prisms[f + 1] == ctx.face_prisms[f]) kept.push_back(ctx.mesh.tris[f]);
  return kept;
}

}  // namespace

SplitCounts split_outer(Context& ctx) {
  SplitCounts counts;
  ctx.holes = hole_points(ctx);
  const std::vector<FaceRec> exposed = exposed_faces(ctx);
  QuadCloser closer(ctx, exposed);
  closer.close_all(ctx.cap_outer);
  std::vector<std::array<int, 3>> kept = kept_envelope(ctx, exposed);
  if (ctx.cap_outer) closer.uncap_crossing(kept);
  const std::vector<std::array<int, 3>> closed = closer.apply(counts);
  ctx.envelope = std::move(kept);
  ctx.envelope.insert(ctx.envelope.end(), closed.begin(), closed.end());
  counts.envelope = static_cast<long>(ctx.envelope.size());
  return counts;
}

}  // namespace prismesh
