// prismesh — fans across blended edges (ALGORITHM.md Sec. 3, paper Sec. II-B): intermediate
// growth directions between the group directions on either side of an edge, by spherical
// interpolation. Edges dividing at a two-group node share that node's fan, so they form chains
// with one fan size each (blend hexes conform along a ridge); the nodes' templates decide it.
#pragma once
#include <array>
#include <map>

#include "core/context.h"

namespace prismesh {

struct FanSummary {
  int blended_edges = 0;
  int chains = 0;
  int fan_curves = 0;
  std::map<int, int> chains_by_segments;  // segments -> number of chains
  int capped_chains = 0;                  // chains given fewer segments than asked, for aspect
};

// The curves at each end of edge e, [end][side]: end 0 at from(halfedge 0), side 0 the face of
// halfedge 0. An end whose two curves differ divides there, and the edge is blended.
using CornerCurves = OpenMesh::PropertyManager<OpenMesh::HPropHandleT<int>>;
using EndCurves = std::array<std::array<int, 2>, 2>;
EndCurves end_curves(const SurfaceMesh& m, CornerCurves& corner, OpenMesh::EdgeHandle e);

// Fills prop::edge_fan for every edge and adds the fan curves to ctx.curves. A chain's fan
// size is the most the templates of its dividing ends ask for (BlendTemplate::fan_segments,
// max_fan_segments), capped so the first-layer blend cells (edge length L along the ridge, h1
// high, a segment angle phi wide) keep OpenFOAM's aspect ratio, about
// (2 L / h1) (1 + sin(phi / 2)) / sin(phi), at most max_aspect (checkMesh fails a mesh above
// 1000): finer fans on a long edge make slivers solvers reject. A chain with a ridge lying in a
// half model's symmetry plane gets an even size, so its middle curve lies in the plane.
FanSummary build_fans(Context& ctx, double total_height, double first_height, double max_aspect);

}  // namespace prismesh
