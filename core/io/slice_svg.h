// prismesh — a picture of a volume mesh cut by an axis-aligned plane (like the paper's Fig. 19):
// every cell crossing the plane becomes its cross-section polygon, coloured by cell type, so a
// user can see the layers and blends without ParaView.
#pragma once
#include <string>

#include "core/volume_mesh.h"

namespace prismesh {

struct SliceOptions {
  int axis = 2;  // 0 x, 1 y, 2 z: the plane is coordinate[axis] = value
  double value = 0;
  // Drawn window (u0, u1, v0, v1) in the other two coordinates in order (empty: the cut).
  double window[4] = {0, 0, 0, 0};
  bool has_window = false;
  int width_px = 1000;
};

// Writes an SVG; returns the number of cells drawn. Throws InputError when none crosses.
long write_slice_svg(const VolumeMesh& m, const SliceOptions& o, const std::string& path);

}  // namespace prismesh
