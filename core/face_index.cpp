// prismesh — face index.
#include "core/face_index.h"

#include <algorithm>
#include <numeric>

namespace prismesh {
namespace {

int smallest(const std::array<int, 4>& c) {
  return c[3] < 0 ? std::min({c[0], c[1], c[2]}) : std::min({c[0], c[1], c[2], c[3]});
}

}  // namespace

std::array<int, 4> face_key(const std::array<int, 4>& c) {
  std::array<int, 4> k = c;
  std::sort(k.begin(), k.begin() + (c[3] < 0 ? 3 : 4));
  return k;
}

FaceIndex::FaceIndex(const VolumeMesh& m, bool listed, const std::vector<char>* only) : m_(m) {
  first_[0] = 0;
  for (int t = 0; t < cell_type_count; ++t)
    first_[t + 1] = first_[t] + static_cast<long>(m.count(static_cast<CellType>(t)));
  const long np = static_cast<long>(m.points.size());
  auto kept = [&](const std::array<int, 4>& c) {
    for (int k = 0; k < (c[3] < 0 ? 3 : 4); ++k)
      if (c[k] < 0 || c[k] >= np || (only && !(*only)[c[k]])) return false;
    return true;
  };
  // Calls fn(cycle, ref) for every face, in cell order, then the listed faces.
  auto each = [&](auto fn) {
    for (int t = 0; t < cell_type_count; ++t) {
      const CellType ct = static_cast<CellType>(t);
      const auto& fs = faces(ct);
      for (size_t i = 0; i < m.count(ct); ++i) {
        const int* v = m.cell(ct, i);
        const auto id = static_cast<std::int32_t>(first_[t] + static_cast<long>(i));
        for (size_t f = 0; f < fs.size(); ++f) {
          const auto& F = fs[f];
          fn(std::array<int, 4>{v[F[0]], v[F[1]], v[F[2]], F[3] < 0 ? -1 : v[F[3]]},
             Ref{id, static_cast<std::int32_t>(f)});
        }
      }
    }
    if (!listed) return;
    std::int32_t b = 0;
    for (const auto& t : m.tris) fn(std::array<int, 4>{t[0], t[1], t[2], -1}, Ref{-(++b), 0});
    for (const auto& q : m.quads) fn(q, Ref{-(++b), 0});
  };
  start_.assign(np + 1, 0);
  each([&](const std::array<int, 4>& c, Ref) {
    if (kept(c)) ++start_[smallest(c) + 1];
  });
  std::partial_sum(start_.begin(), start_.end(), start_.begin());
  refs_.resize(start_[np]);
  std::vector<long> pos(start_.begin(), start_.end() - 1);
  each([&](const std::array<int, 4>& c, Ref r) {
    if (kept(c)) refs_[pos[smallest(c)]++] = r;
  });
}

FaceRec FaceIndex::rec(const Ref& r) const {
  if (r.id < 0) {
    const size_t i = static_cast<size_t>(-r.id - 1);
    if (i < m_.tris.size()) {
      const auto& t = m_.tris[i];
      return {{t[0], t[1], t[2], -1}, r.id};
    }
    return {m_.quads[i - m_.tris.size()], r.id};
  }
  int t = 0;
  while (r.id >= first_[t + 1]) ++t;
  const CellType ct = static_cast<CellType>(t);
  const int* v = m_.cell(ct, static_cast<size_t>(r.id - first_[t]));
  const auto& F = faces(ct)[r.face];
  return {{v[F[0]], v[F[1]], v[F[2]], F[3] < 0 ? -1 : v[F[3]]}, r.id};
}

void FaceIndex::expand(size_t b, Scratch& s) const {
  const long n = start_[b + 1] - start_[b];
  s.raw.resize(n), s.raw_keys.resize(n), s.order.resize(n), s.recs.resize(n), s.keys.resize(n);
  for (long k = 0; k < n; ++k) {
    s.raw[k] = rec(refs_[start_[b] + k]);
    s.raw_keys[k] = face_key(s.raw[k].cycle);
  }
  std::iota(s.order.begin(), s.order.end(), 0);
  // Same vertex set together; cells (owner >= 0) first, in index order; then listed faces.
  std::sort(s.order.begin(), s.order.end(), [&](int x, int y) {
    if (s.raw_keys[x] != s.raw_keys[y]) return s.raw_keys[x] < s.raw_keys[y];
    const long ox = s.raw[x].owner, oy = s.raw[y].owner;
    if ((ox >= 0) != (oy >= 0)) return ox >= 0;
    return ox >= 0 ? ox < oy : ox > oy;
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
