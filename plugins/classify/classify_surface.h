// prismesh — edge and node classification (paper Sec. II, Fig. 4 lines 1-9, Table 1).
// Writes the edge properties prop::edge_kind / prop::edge_turn and the vertex property
// prop::node_class on a mesh the caller owns.
#pragma once
#include <array>

#include "core/surface_mesh.h"

namespace prismesh {

struct ClassifyOptions {
  double ridge_angle_deg = 30;   // convex edges turning more than this are convex ridges
  double concave_angle_deg = 5;  // concave edges turning at least this are concave ridges
};

struct ClassifySummary {
  int convex_ridges = 0, concave_ridges = 0;
  std::array<int, node_class_count> nodes{};
};

ClassifySummary classify_surface(SurfaceMesh& m, const ClassifyOptions& opt);

// Signed turn of an edge: positive convex, negative concave (radians).
double edge_turn(const SurfaceMesh& m, SurfaceMesh::EdgeHandle e);

}  // namespace prismesh
