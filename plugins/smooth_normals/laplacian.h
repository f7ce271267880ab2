// prismesh — Laplacian smoothing of single growth directions over a region of wall nodes,
// keeping every direction visible from its faces (paper Sec. II-B, II-E; ALGORITHM.md Sec. 6).
// Shared by the smooth_normals stage (concave regions, before the layers grow) and the
// collisions stage (a front folding on itself).
#pragma once
#include <vector>

#include "core/context.h"

namespace prismesh {

// Per wall node: 1 if it has one growth curve. Only those directions are smoothed; ridge and
// corner nodes keep the directions their fans and caps are built from.
std::vector<char> single_curve_nodes(Context& ctx);

// Grows `region` by `rings` rings of single-curve neighbours and returns it sorted by index,
// each node once.
std::vector<VH> with_rings(const SurfaceMesh& m, const std::vector<char>& single,
                           std::vector<VH> region, int rings);

// Jacobi iterations d_v <- normalise(d_v + sum of single-curve neighbour directions) over the
// region; a new direction is taken only if its visibility (smallest dot product with the node's
// face normals) exceeds max(margin, min(0.5, current visibility)). Returns the number of moves.
long smooth_directions(Context& ctx, const std::vector<VH>& region, int iterations, double margin);

}  // namespace prismesh
