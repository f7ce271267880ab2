// prismesh — curve/element crossings, envelope folds and invalid cells of the layer mesh.
#include "core/layers/crossings.h"

#include <algorithm>
#include <atomic>
#include <cstdint>

#include "core/geometry/adt.h"
#include "core/geometry/crossing_triangles.h"
#include "core/geometry/intersect.h"
#include "core/layers/rebuild.h"
#include "core/parallel.h"

namespace prismesh {
namespace {

constexpr int type_shift = 30;  // cell reference: type in the top bits, index below

CellType type_of(std::uint32_t ref) { return static_cast<CellType>(ref >> type_shift); }
size_t index_of(std::uint32_t ref) { return ref & ((1u << type_shift) - 1); }

constexpr size_t cell_chunk = 1 << 16;  // cells per thread range

// Each column of layer cells over a wall node is cut into this many blocks by height, so a
// group's box is tight around its cells: a whole column's box on a curved wall (a tilted
// stack, H long) is met by the segments of curves far from its cells, and every cell of each
// group met is box-tested, a cost growing like (H / spacing)^2 x N per curve. Four blocks keep
// that cost near linear down the paper's family; more make the tree itself the cost
// (bench/RESULTS.md, 2026-12-17).
constexpr int column_blocks = 4;

// The block of each point's layer: surface nodes 0, layer point i by the height of layer i in
// the growth law; points on no curve (outer-layer Steiner points) in the top block.
std::vector<std::uint8_t> point_blocks(const Context& ctx) {
  const GrowthCurves& C = ctx.curves;
  const GrowthLaw& law = ctx.law;
  std::vector<std::uint8_t> by_layer(law.n + 1);
  for (int i = 0; i <= law.n; ++i)
    by_layer[i] = static_cast<std::uint8_t>(
        std::min(column_blocks - 1, static_cast<int>(column_blocks * law.height(i) / law.total())));
  std::vector<std::uint8_t> block(ctx.mesh.points.size(), column_blocks - 1);
  for (size_t v = 0; v < ctx.surface.n_vertices(); ++v) block[v] = 0;
  for (int j = 0; j < C.size(); ++j)
    for (int i = 1; i <= C.points[j]; ++i) block[C.vertex(j, i)] = by_layer[i];
  return block;
}

// The layer cells grouped by their smallest wall node and the block of their lowest point
// (group = node x column_blocks + block; CSR), with each group's extent. Built on threads: the
// order of cells within a group varies, which nothing downstream depends on (a curve's hits are
// sorted).
struct CellGroups {
  std::vector<int> start;
  std::vector<std::uint32_t> cells;
  std::vector<Box> box;

  CellGroups(const VolumeMesh& M, const std::vector<int>& base,
             const std::vector<std::uint8_t>& block, int nodes)
      : start(nodes * column_blocks + 1, 0), box(nodes * column_blocks, Box::empty()) {
    const int groups = nodes * column_blocks;
    std::array<size_t, cell_type_count + 1> first{};
    for (int t = 0; t < cell_type_count; ++t)
      first[t + 1] = first[t] + M.count(static_cast<CellType>(t));
    const size_t total = first[cell_type_count];
    // Pass 1, in storage order: each cell's group, the group sizes, and the extents (one set of
    // boxes per thread's share of the cells, merged after: min and max need no order).
    std::vector<int> group(total);
    std::vector<std::atomic<int>> count(groups);
    const size_t shares = static_cast<size_t>(std::max(1, thread_count()));
    std::vector<std::vector<Box>> boxes(shares);
    parallel_for(shares, [&](size_t k) {
      std::vector<Box>& own = boxes[k];
      own.assign(groups, Box::empty());
      for (size_t c = total * k / shares; c < total * (k + 1) / shares; ++c) {
        const int t =
            static_cast<int>(std::upper_bound(first.begin(), first.end(), c) - first.begin()) - 1;
        const CellType ct = static_cast<CellType>(t);
        const int* v = M.cell(ct, c - first[t]);
        int g = nodes, b = column_blocks - 1;
        for (int i = 0; i < cell_nodes(ct); ++i) {
          if (base[v[i]] >= 0) g = std::min(g, base[v[i]]);
          b = std::min<int>(b, block[v[i]]);
        }
        g = g * column_blocks + b;
        group[c] = g;
        count[g].fetch_add(1, std::memory_order_relaxed);
        for (int i = 0; i < cell_nodes(ct); ++i) own[g].extend(M.points[v[i]]);
      }
    });
    for (const auto& own : boxes)
      for (int g = 0; g < groups; ++g) box[g].extend(own[g]);
    for (int g = 0; g < groups; ++g) start[g + 1] = start[g] + count[g];
    cells.resize(start[groups]);
    for (int g = 0; g < groups; ++g) count[g].store(start[g], std::memory_order_relaxed);
    // Pass 2: the cells into their groups.
    parallel_ranges(total, cell_chunk, [&](size_t, size_t b, size_t e) {
      for (size_t c = b; c < e; ++c) {
        const int t =
            static_cast<int>(std::upper_bound(first.begin(), first.end(), c) - first.begin()) - 1;
        cells[count[group[c]].fetch_add(1, std::memory_order_relaxed)] =
            static_cast<std::uint32_t>(t) << type_shift | static_cast<std::uint32_t>(c - first[t]);
      }
    });
  }
};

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
  const CellGroups groups(M, base, point_blocks(ctx), nodes);
  std::vector<Box> boxes;
  std::vector<int> ids;
  for (int g = 0; g < nodes * column_blocks; ++g)
    if (groups.start[g + 1] > groups.start[g]) boxes.push_back(groups.box[g]), ids.push_back(g);
  const AlternatingDigitalTree adt(boxes, ids);
  const GrowthLaw& law = ctx.law;
  // Threads over fixed ranges of curves; their faults are joined in curve order.
  constexpr size_t chunk = 2048;
  std::vector<std::vector<Fault>> parts(range_count(C.size(), chunk));
  parallel_ranges(C.size(), chunk, [&](size_t part, size_t begin, size_t end) {
    std::vector<char> near(nodes, 0);
    std::vector<int> cand, ring, hit;
    for (int j = static_cast<int>(begin); j < static_cast<int>(end); ++j) {
      // The curve to its outer point (N, or fewer where the last resort stopped it) and a gap of
      // its outer layer beyond; a curve with no layers has nothing to guard.
      const int top = C.points[j];
      if (top == 0) continue;
      const GrowthLaw g = law.reduced(C.scale[j]);
      const double outer = g.height(top) - g.height(top - 1);
      const Vec3 p0 = M.points[C.base[j]];
      const Vec3 p1 = p0 + C.direction[j] * C.arc(j, g.height(top) + gap * outer);
      // The node's own two rings touch its curve by construction.
      ring = {C.base[j]};
      near[C.base[j]] = 1;
      grow_rings(m, ring, 2, [&](int u) {
        if (near[u]) return false;
        near[u] = 1;
        return true;
      });
      cand.clear();
      adt.query(Box{p0.cwiseMin(p1), p0.cwiseMax(p1)}, cand);
      std::sort(cand.begin(), cand.end());
      hit.clear();
      for (int g : cand) {
        // Every cell of the group has its node among its wall nodes.
        if (near[g / column_blocks] || !segment_meets_box(p0, p1, groups.box[g])) continue;
        for (int k = groups.start[g]; k < groups.start[g + 1]; ++k) {
          const CellType t = type_of(groups.cells[k]);
          const int* v = M.cell(t, index_of(groups.cells[k]));
          const int n = cell_nodes(t);
          Box b = Box::empty();
          bool local = false;
          for (int i = 0; i < n; ++i) {
            b.extend(M.points[v[i]]);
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
  const auto& E = ctx.envelope;
  for (const auto& pr : crossing_triangles(ctx.mesh.points, E))
    out.push_back({bases_of(base, E[pr[0]].data(), 3), bases_of(base, E[pr[1]].data(), 3)});
}

std::vector<Fault> invalid_cells(const Context& ctx, const std::vector<int>& base) {
  const VolumeMesh& M = ctx.mesh;
  std::vector<Fault> out;
  long first = 0;  // global index of the type's first cell
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    std::vector<std::vector<Fault>> parts(range_count(M.count(ct), cell_chunk));
    parallel_ranges(M.count(ct), cell_chunk, [&](size_t part, size_t begin, size_t end) {
      for (size_t c = begin; c < end; ++c) {
        const int* v = M.cell(ct, c);
        if (!(min_corner_det(M.points, ct, v) > 0))
          parts[part].push_back(
              {bases_of(base, v, cell_nodes(ct)), {}, first + static_cast<long>(c)});
      }
    });
    for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
    first += static_cast<long>(M.count(ct));
  }
  return out;
}

}  // namespace

Faults find_faults(const Context& ctx, double gap) {
  const std::vector<int> base = point_bases(ctx);
  Faults f;
  find_crossings(ctx, base, gap, f.crossings);
  find_folds(ctx, base, f.folds);
  f.invalid = invalid_cells(ctx, base);
  return f;
}

Faults find_invalid_cells(const Context& ctx) {
  Faults f;
  f.invalid = invalid_cells(ctx, point_bases(ctx));
  return f;
}

}  // namespace prismesh
