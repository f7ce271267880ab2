// prismesh — a box's surface lattice of right triangles (box_lattice.h).
#include "core/geometry/box_lattice.h"

#include <utility>

namespace prismesh {

std::vector<std::array<int, 3>> box_lattice_triangles(const int n[3],
                                                      const std::function<int(int, int, int)>& id) {
  std::vector<std::array<int, 3>> f;
  for (int x = 0; x < 3; ++x) {
    const int u = (x + 1) % 3, w = (x + 2) % 3;  // u x w = +x
    for (const int side : {0, n[x]})
      for (int a = 0; a < n[u]; ++a)
        for (int b = 0; b < n[w]; ++b) {
          int q[4];
          const int corner[4][2] = {{a, b}, {a + 1, b}, {a + 1, b + 1}, {a, b + 1}};
          for (int c = 0; c < 4; ++c) {
            int g[3];
            g[x] = side, g[u] = corner[c][0], g[w] = corner[c][1];
            q[c] = id(g[0], g[1], g[2]);
          }
          std::array<int, 3> t1 = {q[0], q[1], q[2]}, t2 = {q[0], q[2], q[3]};
          // Wound (u, w) on the high side, whose outward normal is +x; the other way on the low.
          if (side == 0) std::swap(t1[1], t1[2]), std::swap(t2[1], t2[2]);
          f.push_back(t1), f.push_back(t2);
        }
  }
  return f;
}

}  // namespace prismesh
