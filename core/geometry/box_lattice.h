// prismesh — the surface of an axis-aligned box as a lattice of n[0] x n[1] x n[2] cells, each
// lattice square two right triangles (the farfield's tiling, paper Sec. II-F, and the fill's cut
// at the first sizing shell).
#pragma once
#include <array>
#include <functional>
#include <vector>

namespace prismesh {

// The triangles wound out of the box. `id` gives the point at lattice index (i, j, k); it is
// called for a square's corners in order (0,0), (1,0), (1,1), (0,1) of its face's (u, w) axes,
// faces by axis x, y, z, low side first, so a caller making points on first use numbers them in
// that order.
std::vector<std::array<int, 3>> box_lattice_triangles(const int n[3],
                                                      const std::function<int(int, int, int)>& id);

}  // namespace prismesh
