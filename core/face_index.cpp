// prismesh — face index.
#include "core/face_index.h"

#include <algorithm>
#include <atomic>
#include <numeric>

#include "core/errors.h"
#include "core/parallel.h"

namespace prismesh {
namespace {

int smallest(const std::array<int, 4>& c) {
  return c[3] < 0 ? std::min({c[0], c[1], c[2]}) : std::min({c[0], c[1], c[2], c[3]});
}

// The cells that can have a kept face (global ids, in order): those with three vertices in
// `only` or more (the outer split keeps the faces of one layer in N), and whose vertex ids reach
// into the slab [lo, hi) (a face's smallest vertex lies between its cell's smallest and largest).
std::vector<std::uint32_t> selected_cells(const VolumeMesh& m,
                                          const std::array<long, cell_type_count + 1>& first,
                                          const FaceSelection& sel, long lo, long hi) {
  const long np = static_cast<long>(m.points.size());
  const bool slab = lo > 0 || hi < np;
  const std::vector<char>* only = sel.only;
  const long total = first[cell_type_count];
  constexpr size_t chunk = 1 << 16;
  std::vector<std::vector<std::uint32_t>> parts(range_count(static_cast<size_t>(total), chunk));
  const char* keep = only && np > 0 ? only->data() : nullptr;  // np = 0: no face is kept
  parallel_ranges(static_cast<size_t>(total), chunk, [&](size_t k, size_t b, size_t e) {
    for (int t = 0; t < cell_type_count; ++t) {
      const CellType ct = static_cast<CellType>(t);
      const int nodes = cell_nodes(ct);
      const long from = first[t] + static_cast<long>(sel.from[t]);
      // A type's cells are one array of `nodes` ints each.
      const int* cells_of_type = first[t + 1] > first[t] ? m.cell(ct, 0) : nullptr;
      for (long g = std::max(static_cast<long>(b), from);
           g < std::min(static_cast<long>(e), first[t + 1]); ++g) {
        const int* v = cells_of_type + (g - first[t]) * nodes;
        if (keep) {  // counted without branches: most cells keep no vertex
          int n = 0;
          for (int j = 0; j < nodes; ++j) {
            const auto x = static_cast<std::uint32_t>(v[j]);  // negative ids: out of range
            const bool in = x < static_cast<std::uint32_t>(np);
            n += in & (keep[in ? x : 0] != 0);
          }
          if (n < 3) continue;
        }
        if (slab) {
          const auto [least, most] = std::minmax_element(v, v + nodes);
          if (*least >= hi || *most < lo) continue;
        }
        parts[k].push_back(static_cast<std::uint32_t>(g));
      }
    }
  });
  std::vector<std::uint32_t> some;
  for (const auto& q : parts) some.insert(some.end(), q.begin(), q.end());
  return some;
}

}  // namespace

std::array<int, 4> face_key(const std::array<int, 4>& c) {
  // A sorting network (the key is made for every face the validator sees).
  std::array<int, 4> k = c;
  auto order = [&](int i, int j) {
    if (k[j] < k[i]) std::swap(k[i], k[j]);
  };
  if (c[3] < 0) {
    order(0, 1), order(1, 2), order(0, 1);
  } else {
    order(0, 1), order(2, 3), order(0, 2), order(1, 3), order(1, 2);
  }
  return k;
}

FaceIndex::FaceIndex(const VolumeMesh& m, bool listed, const std::vector<char>* only)
    : FaceIndex(m, FaceSelection{listed, only}) {}

FaceIndex::FaceIndex(const VolumeMesh& m, const FaceSelection& sel) : m_(m) {
  const std::vector<char>* only = sel.only;
  first_[0] = 0;
  for (int t = 0; t < cell_type_count; ++t)
    first_[t + 1] = first_[t] + static_cast<long>(m.count(static_cast<CellType>(t)));
  const long np = static_cast<long>(m.points.size());
  const long lo = std::max(0L, sel.lowest[0]), hi = std::min(np, sel.lowest[1]);
  const bool slab = lo > 0 || hi < np;
  auto kept = [&](const std::array<int, 4>& c) {
    for (int k = 0; k < (c[3] < 0 ? 3 : 4); ++k)
      if (c[k] < 0 || c[k] >= np || (only && !(*only)[c[k]])) return false;
    if (slab) {
      const long v = smallest(c);
      return v >= lo && v < hi;
    }
    return true;
  };
  // With `only` or a slab, the cells that can have a kept face are found once; the two passes
  // below then visit those only.
  const long total = first_[cell_type_count];
  const bool select = only || slab;
  const std::vector<std::uint32_t> some =
      select ? selected_cells(m, first_, sel, lo, hi) : std::vector<std::uint32_t>();
  const long items = select ? static_cast<long>(some.size()) : total;
  // Calls fn(cycle, ref) for every face of the cells [k0, k1) of the visited ones (global order).
  auto cells = [&](long k0, long k1, auto fn) {
    auto one = [&](long g, int t) {
      const CellType ct = static_cast<CellType>(t);
      const auto& fs = faces(ct);
      const int* v = m.cell(ct, static_cast<size_t>(g - first_[t]));
      for (size_t f = 0; f < fs.size(); ++f) {
        const auto& F = fs[f];
        fn(std::array<int, 4>{v[F[0]], v[F[1]], v[F[2]], F[3] < 0 ? -1 : v[F[3]]},
           Ref{static_cast<std::int32_t>(g), static_cast<std::int32_t>(f)});
      }
    };
    if (select) {
      for (long k = k0; k < k1; ++k) {
        const long g = some[static_cast<size_t>(k)];
        one(g, type_of(g));
      }
      return;
    }
    for (int t = 0; t < cell_type_count; ++t) {
      const long from = first_[t] + static_cast<long>(sel.from[t]);
      for (long g = std::max(k0, from); g < std::min(k1, first_[t + 1]); ++g) one(g, t);
    }
  };
  // The listed faces (the extra ones are visited by `fill`, on threads).
  auto listed_faces = [&](auto fn) {
    if (sel.listed) {
      const size_t nt = m.tris.size();
      for (size_t i = sel.from_tri; i < nt; ++i) {
        const auto& t = m.tris[i];
        fn(std::array<int, 4>{t[0], t[1], t[2], -1}, Ref{-static_cast<std::int32_t>(i + 1), 0});
      }
      for (size_t i = sel.from_quad; i < m.quads.size(); ++i)
        fn(m.quads[i], Ref{-static_cast<std::int32_t>(nt + i + 1), 0});
    }
  };
  // A counting sort (on threads, with atomic counters; plain ones on one thread, where the
  // atomics' locked additions would be most of its time). The order within a bucket is settled
  // when it is expanded.
  const size_t slots =
      static_cast<size_t>(first_[cell_type_count]) + m.tris.size() + m.quads.size();
  if (slots >= (size_t{1} << 29))
    throw GeometryError("mesh too large for the face index (2^29 cells and listed faces)");
  const long span = std::max(0L, hi - lo);
  const bool wrap = sel.buckets > 0 && static_cast<long>(sel.buckets) < span;
  const long nb = wrap ? static_cast<long>(sel.buckets) : span;
  if (thread_count() > 1)
    fill<std::atomic<std::uint32_t>>(lo, nb, wrap, items, cells, listed_faces, sel.extra, kept);
  else
    fill<std::uint32_t>(lo, nb, wrap, items, cells, listed_faces, sel.extra, kept);
}

FaceIndex::Packed FaceIndex::pack(const Ref& r) const {
  const auto cells = static_cast<Packed>(first_[cell_type_count]);
  return r.id >= 0 ? static_cast<Packed>(r.id) << 3 | static_cast<Packed>(r.face)
                   : (cells + static_cast<Packed>(-r.id - 1)) << 3;
}

FaceIndex::Ref FaceIndex::unpack(Packed p) const {
  const auto cells = static_cast<Packed>(first_[cell_type_count]);
  const Packed slot = p >> 3;
  if (slot < cells) return {static_cast<std::int32_t>(slot), static_cast<std::int32_t>(p & 7)};
  return {-static_cast<std::int32_t>(slot - cells + 1), 0};
}

namespace {
std::uint32_t bump(std::uint32_t& c) { return c++; }
std::uint32_t bump(std::atomic<std::uint32_t>& c) {
  return c.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

template <class Count, class Cells, class Listed, class Kept>
void FaceIndex::fill(long lo, long nb, bool wrap, long items, const Cells& cells,
                     const Listed& listed_faces, const std::vector<Ref>* extra, const Kept& kept) {
  constexpr size_t chunk = 1 << 16;
  // The extra faces name cells anywhere in the mesh (the validator's: TetGen's boundary tets,
  // in no spatial order, and the envelope's layer cells): each is a cache miss, so the cells a
  // few faces ahead are fetched early.
  auto extra_faces = [&](auto fn) {
    if (!extra) return;
    const std::vector<Ref>& x = *extra;
    constexpr size_t lead = 16;
    parallel_ranges(x.size(), chunk, [&](size_t, size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) {
        if (i + lead < e) __builtin_prefetch(where(x[i + lead]));
        fn(rec(x[i]).cycle, x[i]);
      }
    });
  };
  const size_t total = static_cast<size_t>(items);
  auto bucket = [&](const std::array<int, 4>& c) {
    const long v = smallest(c) - lo;
    return wrap ? v % nb : v;
  };
  std::vector<Count> count(nb + 1);
  auto counted = [&](const std::array<int, 4>& c, Ref) {
    if (kept(c)) bump(count[bucket(c) + 1]);
  };
  parallel_ranges(total, chunk, [&](size_t, size_t b, size_t e) {
    cells(static_cast<long>(b), static_cast<long>(e), counted);
  });
  listed_faces(counted);
  extra_faces(counted);
  start_.assign(nb + 1, 0);
  for (long i = 0; i < nb; ++i) start_[i + 1] = start_[i] + count[i + 1];
  refs_.reset(new Packed[start_[nb]]);
  // The counters, reused as each bucket's next free place.
  for (long i = 0; i < nb; ++i) count[i] = start_[i];
  auto placed = [&](const std::array<int, 4>& c, Ref r) {
    if (kept(c)) refs_[bump(count[bucket(c)])] = pack(r);
  };
  parallel_ranges(total, chunk, [&](size_t, size_t b, size_t e) {
    cells(static_cast<long>(b), static_cast<long>(e), placed);
  });
  listed_faces(placed);
  extra_faces(placed);
}

std::vector<size_t> FaceIndex::bucket_ranges(size_t faces) const {
  std::vector<size_t> r = {0};
  const size_t n = buckets();
  for (size_t b = 0; b < n; ++b)
    if (static_cast<size_t>(start_[b + 1] - start_[r.back()]) >= faces) r.push_back(b + 1);
  if (r.back() != n) r.push_back(n);
  return r;
}

const int* FaceIndex::where(const Ref& r) const {
  if (r.id < 0) {
    const size_t i = static_cast<size_t>(-r.id - 1);
    return i < m_.tris.size() ? m_.tris[i].data() : m_.quads[i - m_.tris.size()].data();
  }
  const int t = type_of(r.id);
  return m_.cell(static_cast<CellType>(t), static_cast<size_t>(r.id - first_[t]));
}

FaceRec FaceIndex::rec(const Ref& r) const {
  if (r.id < 0) {
    const size_t i = static_cast<size_t>(-r.id - 1);
    if (i < m_.tris.size()) {
      const auto& t = m_.tris[i];
      return {{t[0], t[1], t[2], -1}, r.id, 0};
    }
    return {m_.quads[i - m_.tris.size()], r.id, 0};
  }
  const int t = type_of(r.id);
  const CellType ct = static_cast<CellType>(t);
  const int* v = m_.cell(ct, static_cast<size_t>(r.id - first_[t]));
  const auto& F = faces(ct)[r.face];
  return {{v[F[0]], v[F[1]], v[F[2]], F[3] < 0 ? -1 : v[F[3]]}, r.id, r.face};
}

void FaceIndex::expand(size_t b, Scratch& s) const {
  const long n = start_[b + 1] - start_[b];
  s.raw.resize(n), s.raw_keys.resize(n), s.order.resize(n), s.recs.resize(n), s.keys.resize(n);
  for (long k = 0; k < n; ++k) {
    s.raw[k] = rec(unpack(refs_[start_[b] + k]));
    s.raw_keys[k] = face_key(s.raw[k].cycle);
  }
  std::iota(s.order.begin(), s.order.end(), 0);
  // Same vertex set together; cells (owner >= 0) first, in index order (then by local face, so
  // the order is total), then listed faces.
  std::sort(s.order.begin(), s.order.end(), [&](int x, int y) {
    const auto &kx = s.raw_keys[x], &ky = s.raw_keys[y];
    for (int i = 0; i < 4; ++i)
      if (kx[i] != ky[i]) return kx[i] < ky[i];
    const long ox = s.raw[x].owner, oy = s.raw[y].owner;
    if ((ox >= 0) != (oy >= 0)) return ox >= 0;
    if (ox != oy) return ox >= 0 ? ox < oy : ox > oy;
    return s.raw[x].face < s.raw[y].face;
  });
  for (long k = 0; k < n; ++k) s.recs[k] = s.raw[s.order[k]], s.keys[k] = s.raw_keys[s.order[k]];
}

std::pair<CellType, size_t> cell_of(const VolumeMesh& m, long g) {
  for (int t = 0; t < cell_type_count; ++t) {
    const long c = static_cast<long>(m.count(static_cast<CellType>(t)));
    if (g < c) return {static_cast<CellType>(t), static_cast<size_t>(g)};
    g -= c;
  }
  return {CellType::hex, 0};
}

bool opposite(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  const int n = a[3] < 0 ? 3 : 4;
  if ((b[3] < 0 ? 3 : 4) != n) return false;
  for (int s = 0; s < n; ++s) {
    bool same = true;
    for (int k = 0; k < n && same; ++k) same = a[k] == b[((s - k) % n + n) % n];
    if (same) return true;
  }
  return false;
}

}  // namespace prismesh
