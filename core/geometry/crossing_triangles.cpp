// prismesh — crossing triangles.
#include "core/geometry/crossing_triangles.h"

#include "core/geometry/box_pairs.h"
#include "core/geometry/intersect.h"
#include "core/parallel.h"

namespace prismesh {

std::vector<std::array<int, 2>> crossing_triangles(const std::vector<Vec3>& P,
                                                   const std::vector<std::array<int, 3>>& T,
                                                   bool first_only) {
  std::vector<Box> boxes(T.size());
  for (size_t t = 0; t < T.size(); ++t) boxes[t] = Box::of(P[T[t][0]], P[T[t][1]], P[T[t][2]]);
  const auto pairs = overlapping_pairs(boxes);
  constexpr size_t chunk = 1 << 14;
  std::vector<std::vector<std::array<int, 2>>> parts(range_count(pairs.size(), chunk));
  parallel_ranges(pairs.size(), chunk, [&](size_t part, size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) {
      const auto& A = T[pairs[i][0]];
      const auto& B = T[pairs[i][1]];
      int sa = -1, sb = -1, shared = 0;
      for (int u = 0; u < 3; ++u)
        for (int w = 0; w < 3; ++w)
          if (A[u] == B[w]) sa = u, sb = w, ++shared;
      if (shared >= 2) continue;
      if (triangles_intersect({P[A[0]], P[A[1]], P[A[2]]}, {P[B[0]], P[B[1]], P[B[2]]}, sa, sb)) {
        parts[part].push_back(pairs[i]);
        if (first_only) return;
      }
    }
  });
  std::vector<std::array<int, 2>> out;
  for (const auto& p : parts) {
    out.insert(out.end(), p.begin(), p.end());
    if (first_only && !out.empty()) break;
  }
  return out;
}

}  // namespace prismesh
