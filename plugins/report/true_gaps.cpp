// prismesh — wall faces that face the wall within two fronts.
#include "plugins/report/true_gaps.h"

#include "core/geometry/adt.h"
#include "core/geometry/intersect.h"
#include "core/parallel.h"

namespace prismesh {

std::vector<char> faces_in_true_gaps(const SurfaceMesh& m, double reach) {
  const std::vector<std::array<Vec3, 3>> T = face_triangles(m);
  std::vector<Box> boxes;
  boxes.reserve(T.size());
  for (const auto& t : T) boxes.push_back(Box::of(t[0], t[1], t[2]));
  const AlternatingDigitalTree adt(boxes);
  std::vector<char> out(T.size(), 0);
  if (!(reach > 0)) return out;
  parallel_ranges(T.size(), 4096, [&](size_t, size_t begin, size_t end) {
    std::vector<int> cand;
    for (size_t f = begin; f < end; ++f) {
      const Vec3 n = triangle_normal(T[f][0], T[f][1], T[f][2]);
      if (n.squaredNorm() == 0) continue;
      const Vec3 p = (T[f][0] + T[f][1] + T[f][2]) / 3, q = p + n.normalized() * reach;
      cand.clear();
      adt.query(Box{p.cwiseMin(q), p.cwiseMax(q)}, cand);
      for (int g : cand) {
        if (static_cast<size_t>(g) == f) continue;
        if (segment_crosses_triangle(p, q, T[g][0], T[g][1], T[g][2])) {
          out[f] = 1;
          break;
        }
      }
    }
  });
  return out;
}

}  // namespace prismesh
