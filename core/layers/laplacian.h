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
                           const std::vector<VH>& region, int rings);

// A smoothed direction is taken only if it sees the node's faces better than
// max(margin, min(0.5, visibility of the current one)): smoothing never makes a poorly visible
// direction worse, nor a good one poor.
bool better_direction(const Vec3& next, const Vec3& current, const std::vector<Vec3>& faces,
                      double margin);

// Jacobi iterations d_v <- normalise(d_v + sum of single-curve neighbour directions) over the
// region, each new direction taken if better_direction. Returns the number of moves.
long smooth_directions(Context& ctx, const std::vector<VH>& region, int iterations, double margin);

}  // namespace prismesh
