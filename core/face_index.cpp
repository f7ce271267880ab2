// prismesh — face index.
#include "core/face_index.h"

#include <algorithm>

namespace prismesh {
namespace {

template <class Fn>
void for_each_face(const VolumeMesh& m, bool listed, Fn fn) {
  long g = 0;
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    const auto& fs = faces(ct);
    for (size_t i = 0; i < m.count(ct); ++i, ++g) {
      const int* v = m.cell(ct, i);
      for (const auto& f : fs)
        fn(std::array<int, 4>{v[f[0]], v[f[1]], v[f[2]], f[3] < 0 ? -1 : v[f[3]]}, g);
    }
  }
  if (!listed) return;
  long b = 0;
  for (const auto& t : m.tris) fn(std::array<int, 4>{t[0], t[1], t[2], -1}, -(++b));
  for (const auto& q : m.quads) fn(q, -(++b));
}

int smallest(const std::array<int, 4>& c) {
  return c[3] < 0 ? std::min({c[0], c[1], c[2]}) : std::min({c[0], c[1], c[2], c[3]});
}

}  // namespace

std::array<int, 4> face_key(const std::array<int, 4>& c) {
  std::array<int, 4> k = c;
  std::sort(k.begin(), k.begin() + (c[3] < 0 ? 3 : 4));
  return k;
}

FaceIndex::FaceIndex(const VolumeMesh& m, bool listed, const std::vector<char>* only) {
  const long np = static_cast<long>(m.points.size());
  auto kept = [&](const std::array<int, 4>& c) {
    if (!only) return true;
    for (int k = 0; k < (c[3] < 0 ? 3 : 4); ++k)
      if (c[k] < 0 || c[k] >= np || !(*only)[c[k]]) return false;
    return true;
  };
  std::vector<long> start(np + 2, 0);
  for_each_face(m, listed, [&](const std::array<int, 4>& c, long) {
    const int s = smallest(c);
    if (s >= 0 && s < np && kept(c)) ++start[s + 1];
  });
  for (long i = 0; i < np; ++i) start[i + 1] += start[i];
  recs_.resize(start[np]);
  std::vector<long> pos(start.begin(), start.end() - 1);
  for_each_face(m, listed, [&](const std::array<int, 4>& c, long owner) {
    const int s = smallest(c);
    if (s >= 0 && s < np && kept(c)) recs_[pos[s]++] = {c, owner};
  });
  // Within each bucket: same vertex set together; cells (owner >= 0) first, in index order.
  auto less = [](const FaceRec& x, const FaceRec& y) {
    const auto kx = face_key(x.cycle), ky = face_key(y.cycle);
    if (kx != ky) return kx < ky;
    if ((x.owner >= 0) != (y.owner >= 0)) return x.owner >= 0;
    return x.owner >= 0 ? x.owner < y.owner : x.owner > y.owner;
  };
  for (long b = 0; b < np; ++b)
    if (start[b + 1] - start[b] > 1)
      std::sort(recs_.begin() + start[b], recs_.begin() + start[b + 1], less);
}

bool FaceIndex::same_set(const FaceRec& a, const FaceRec& b) {
  return face_key(a.cycle) == face_key(b.cycle);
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
