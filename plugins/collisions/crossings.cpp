// prismesh — curve/element crossings, envelope folds and invalid cells of the layer mesh.
#include "plugins/collisions/crossings.h"

#include <algorithm>
#include <atomic>
#include <cstdint>

#include "core/geometry/adt.h"
#include "core/geometry/intersect.h"
#include "core/parallel.h"
#include "plugins/heights/rebuild.h"

namespace prismesh {
namespace {

constexpr int type_shift = 30;  // cell reference: type in the top bits, index below

Box empty_box() { return {Vec3::Constant(1e300), Vec3::Constant(-1e300)}; }

void extend(Box& b, const Vec3& p) { b.lo = b.lo.cwiseMin(p), b.hi = b.hi.cwiseMax(p); }

// The layer cells grouped by their smallest wall node (CSR), with each group's extent. Built on
// threads: the order of cells within a group varies, which nothing downstream depends on (a
// curve's hits are sorted).
struct CellGroups {
  std::vector<int> start;
  std::vector<std::uint32_t> cells;
  std::vector<Box> box;

  CellGroups(const VolumeMesh& M, const std::vector<int>& base, int nodes)
      : start(nodes + 1, 0), box(nodes, empty_box()) {
    auto group = [&](CellType t, const int* v) {
      int g = nodes;
      for (int k = 0; k < cell_nodes(t); ++k)
        if (base[v[k]] >= 0) g = std::min(g, base[v[k]]);
      return g;
    };
    constexpr size_t chunk = 1 << 16;
    auto each_chunk = [&](auto fn) {
      for (int t = 0; t < cell_type_count; ++t) {
        const CellType ct = static_cast<CellType>(t);
        parallel_for((M.count(ct) + chunk - 1) / chunk, [&](size_t c) {
          for (size_t i = c * chunk; i < std::min(M.count(ct), (c + 1) * chunk); ++i)
            fn(t, i, group(ct, M.cell(ct, i)));
        });
      }
    };
    std::vector<std::atomic<int>> count(nodes);
    each_chunk([&](int, size_t, int g) { count[g].fetch_add(1, std::memory_order_relaxed); });
    for (int g = 0; g < nodes; ++g) start[g + 1] = start[g] + count[g];
    cells.resize(start[nodes]);
    for (int g = 0; g < nodes; ++g) count[g].store(start[g], std::memory_order_relaxed);
    each_chunk([&](int t, size_t i, int g) {
      cells[count[g].fetch_add(1, std::memory_order_relaxed)] =
          static_cast<std::uint32_t>(t) << type_shift | static_cast<std::uint32_t>(i);
    });
    parallel_for((static_cast<size_t>(nodes) + chunk - 1) / chunk, [&](size_t c) {
      for (int g = static_cast<int>(c * chunk);
           g < std::min<int>(nodes, static_cast<int>((c + 1) * chunk)); ++g)
        for (int k = start[g]; k < start[g + 1]; ++k) {
          const CellType ct = static_cast<CellType>(cells[k] >> type_shift);
          const int* v = M.cell(ct, cells[k] & ((1u << type_shift) - 1));
          for (int i = 0; i < cell_nodes(ct); ++i) extend(box[g], M.points[v[i]]);
        }
    });
  }
};

// Segment pq meets the closed box (slab test); much more selective than box overlap for the
// oblique curves of a curved wall.
bool segment_meets_box(const Vec3& p, const Vec3& q, const Box& b) {
  double t0 = 0, t1 = 1;
  for (int d = 0; d < 3; ++d) {
    const double dir = q[d] - p[d];
    if (dir == 0) {
      if (p[d] < b.lo[d] || p[d] > b.hi[d]) return false;
      continue;
    }
    double a = (b.lo[d] - p[d]) / dir, c = (b.hi[d] - p[d]) / dir;
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a), t1 = std::min(t1, c);
    if (t0 > t1) return false;
  }
  return true;
}

CellType type_of(std::uint32_t ref) { return static_cast<CellType>(ref >> type_shift); }
size_t index_of(std::uint32_t ref) { return ref & ((1u << type_shift) - 1); }

bool segment_crosses_cell(const Vec3& p, const Vec3& q, const std::vector<Vec3>& P, CellType t,
                          const int* v) {
  for (const auto& f : faces(t)) {
    const Vec3 &a = P[v[f[0]]], &b = P[v[f[1]]], &c = P[v[f[2]]];
    if (f[3] < 0) {
      if (segment_meets_triangle(p, q, a, b, c)) return true;
      continue;
    }
    // A quad need not be planar: both of its splits count. Touching counts as crossing, so
    // symmetric fronts (curves through each other's vertices) are not missed.
    const Vec3& d = P[v[f[3]]];
    if (segment_meets_triangle(p, q, a, b, c) || segment_meets_triangle(p, q, a, c, d) ||
        segment_meets_triangle(p, q, a, b, d) || segment_meets_triangle(p, q, b, c, d))
      return true;
  }
  return false;
}

std::vector<int> bases_of(const std::vector<int>& base, const int* v, int n) {
  std::vector<int> out;
  for (int k = 0; k < n; ++k)
    if (base[v[k]] >= 0) out.push_back(base[v[k]]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void find_crossings(const Context& ctx, const std::vector<int>& base, double gap,
                    std::vector<Fault>& out) {
  const SurfaceMesh& m = ctx.surface;
  const VolumeMesh& M = ctx.mesh;
  const GrowthCurves& C = ctx.curves;
  const int nodes = static_cast<int>(m.n_vertices());
  const CellGroups groups(M, base, nodes);
  Box all = empty_box();
  for (int g = 0; g < nodes; ++g)
    if (groups.start[g + 1] > groups.start[g])
      extend(all, groups.box[g].lo), extend(all, groups.box[g].hi);
  AlternatingDigitalTree adt(all);
  for (int g = 0; g < nodes; ++g)
    if (groups.start[g + 1] > groups.start[g]) adt.insert(groups.box[g], g);
  const double outer = ctx.law.height(ctx.law.n) - ctx.law.height(ctx.law.n - 1);
  // Threads over fixed ranges of curves; their faults are joined in curve order.
  constexpr int chunk = 2048;
  std::vector<std::vector<Fault>> parts((C.size() + chunk - 1) / chunk);
  parallel_for(parts.size(), [&](size_t part) {
    std::vector<char> near(nodes, 0);
    std::vector<int> cand, ring, hit;
    const int end = std::min<int>(C.size(), static_cast<int>(part + 1) * chunk);
    for (int j = static_cast<int>(part) * chunk; j < end; ++j) {
      const Vec3 p0 = M.points[C.base[j]];
      const Vec3 p1 = p0 + C.direction[j] * (C.scale[j] * (ctx.law.total() + gap * outer));
      const Box seg{p0.cwiseMin(p1), p0.cwiseMax(p1)};
      // The node's own two rings touch its curve by construction.
      ring = {C.base[j]};
      near[C.base[j]] = 1;
      for (int r = 0; r < 2; ++r)
        for (size_t i = 0, n = ring.size(); i < n; ++i)
          for (auto u : m.vv_range(m.vertex_handle(ring[i])))
            if (!near[u.idx()]) near[u.idx()] = 1, ring.push_back(u.idx());
      cand.clear();
      adt.query(seg, cand);
      std::sort(cand.begin(), cand.end());
      hit.clear();
      for (int g : cand) {
        // Every cell of the group has g among its wall nodes.
        if (near[g] || !segment_meets_box(p0, p1, groups.box[g])) continue;
        for (int k = groups.start[g]; k < groups.start[g + 1]; ++k) {
          const CellType t = type_of(groups.cells[k]);
          const int* v = M.cell(t, index_of(groups.cells[k]));
          const int n = cell_nodes(t);
          Box b = empty_box();
          bool local = false;
          for (int i = 0; i < n; ++i) {
            extend(b, M.points[v[i]]);
            local |= base[v[i]] >= 0 && near[base[v[i]]];
          }
          if (local || !segment_meets_box(p0, p1, b) ||
              !segment_crosses_cell(p0, p1, M.points, t, v))
            continue;
          for (int i = 0; i < n; ++i)
            if (base[v[i]] >= 0) hit.push_back(base[v[i]]);
        }
      }
      for (int u : ring) near[u] = 0;
      if (hit.empty()) continue;
      std::sort(hit.begin(), hit.end());
      hit.erase(std::unique(hit.begin(), hit.end()), hit.end());
      parts[part].push_back({{C.base[j]}, hit});
    }
  });
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
}

// Envelope triangles that cross each other without any curve crossing them (folds between
// curves): TetGen needs a clean envelope.
void find_folds(const Context& ctx, const std::vector<int>& base, std::vector<Fault>& out) {
  const VolumeMesh& M = ctx.mesh;
  const auto& E = ctx.envelope;
  std::vector<Box> boxes(E.size());
  Box all = empty_box();
  for (size_t t = 0; t < E.size(); ++t) {
    boxes[t] = Box::of(M.points[E[t][0]], M.points[E[t][1]], M.points[E[t][2]]);
    extend(all, boxes[t].lo), extend(all, boxes[t].hi);
  }
  AlternatingDigitalTree adt(all);
  for (size_t t = 0; t < E.size(); ++t) adt.insert(boxes[t], static_cast<int>(t));
  constexpr size_t chunk = 4096;  // threads over fixed ranges, joined in order
  std::vector<std::vector<Fault>> parts((E.size() + chunk - 1) / chunk);
  parallel_for(parts.size(), [&](size_t part) {
    std::vector<int> cand;
    for (size_t t = part * chunk; t < std::min(E.size(), (part + 1) * chunk); ++t) {
      const auto& A = E[t];
      cand.clear();
      adt.query(boxes[t], cand);
      std::sort(cand.begin(), cand.end());
      for (int u : cand) {
        if (u <= static_cast<int>(t)) continue;
        const auto& B = E[u];
        int shared = 0;
        for (int a : A)
          for (int b : B) shared += a == b;
        if (shared) continue;
        const std::array<Vec3, 3> PA = {M.points[A[0]], M.points[A[1]], M.points[A[2]]};
        const std::array<Vec3, 3> PB = {M.points[B[0]], M.points[B[1]], M.points[B[2]]};
        if (triangles_intersect(PA, PB))
          parts[part].push_back({bases_of(base, A.data(), 3), bases_of(base, B.data(), 3)});
      }
    }
  });
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
}

}  // namespace

Faults find_faults(const Context& ctx, double gap) {
  const std::vector<int> base = point_bases(ctx);
  Faults f;
  find_crossings(ctx, base, gap, f.crossings);
  find_folds(ctx, base, f.folds);
  const VolumeMesh& M = ctx.mesh;
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    constexpr size_t chunk = 1 << 16;
    std::vector<std::vector<Fault>> parts((M.count(ct) + chunk - 1) / chunk);
    parallel_for(parts.size(), [&](size_t part) {
      for (size_t c = part * chunk; c < std::min(M.count(ct), (part + 1) * chunk); ++c) {
        const int* v = M.cell(ct, c);
        if (!(min_corner_det(M.points, ct, v) > 0))
          parts[part].push_back({bases_of(base, v, cell_nodes(ct)), {}});
      }
    });
    for (auto& p : parts) f.invalid.insert(f.invalid.end(), p.begin(), p.end());
  }
  return f;
}

}  // namespace prismesh
