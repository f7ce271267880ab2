// prismesh — validation of a raw surface before it becomes the wall (ALGORITHM.md Sec. 0):
// welding, zero-area triangles, open and non-manifold edges and vertices, orientation, shells
// (negative ones flipped), nested shells and self-intersections. Each failure is one
// InputError naming the triangle(s) by file position.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/io/surface_file.h"

namespace prismesh {

struct CheckedSurface {
  std::vector<Vec3> points;              // welded, only used points
  std::vector<std::array<int, 3>> tris;  // outward-wound
  std::vector<int> shell;                // per triangle
  int shell_count = 0;
  std::vector<int> flipped_shells;
  // With SurfaceCheckOptions::open_ok, the boundary edges (point pairs, the triangle's direction)
  // of an open surface, whose vertex links, shells and orientation are then not checked.
  std::vector<std::array<int, 2>> open_edges;
  std::vector<int> open_edge_tri;  // the triangle of each
};

struct SurfaceCheckOptions {
  double weld_tolerance = 1e-9;  // relative to the bounding-box diagonal
  bool self_intersection = true;
  bool open_ok = false;  // an open surface is returned with its open_edges, not refused
};

// Winding number of the closed triangles `tris` of T about x (1 inside, 0 outside).
double winding(const std::vector<Vec3>& P, const std::vector<std::array<int, 3>>& T,
               const std::vector<int>& tris, const Vec3& x);

// All the checks: check_topology, then check_placement.
CheckedSurface check_surface(const RawSurface& raw, const SurfaceCheckOptions& opt);
// Welding, degenerate triangles, edges, vertices, shells and their orientation.
CheckedSurface check_topology(const RawSurface& raw, const SurfaceCheckOptions& opt);
// Self-intersections (opt.self_intersection) and nested shells of a surface that passed
// check_topology; read_surface runs it beside the halfedge build.
void check_placement(const RawSurface& raw, const CheckedSurface& s,
                     const SurfaceCheckOptions& opt);

}  // namespace prismesh
