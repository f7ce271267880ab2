// prismesh — the fill's free points: the sizing shells' (sizing_shells.h) and the sizing
// regions' (sizing_regions.h), each kept where it helps. A region's point must stand clear of the
// envelope (envelope_clearance.h) and 2 L inside the farfield, as the shells do, and no point may
// be coarser than a region asks where it lies (nor a region's point than the wall's grading
// asks there): TetGen interpolates the targets of the points round it, so one coarse point in a
// fine region leaves a coarse bubble. The first shell stays whole where the fill is cut there
// (split_fill.h); a region that reaches it makes the fill one call.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/geometry/intersect.h"
#include "plugins/tetgen_fill/envelope_clearance.h"
#include "plugins/tetgen_fill/sizing_regions.h"
#include "plugins/tetgen_fill/sizing_shells.h"

namespace prismesh {

struct FreePoints {
  std::vector<Vec3> points;
  std::vector<double> target;
  size_t cut = 0;    // points [0, cut): the first shell, whole, where the fill is cut (0: none)
  size_t inner = 0;  // points [cut, inner): the regions' points inside the cut
  std::vector<std::array<int, 3>> cut_faces;  // the cut's triangles, indexing points
  std::string uncut;         // why a fill with a first shell is not cut there, or empty
  size_t region_points = 0;  // the regions' points kept
};

// What the points are kept against: the wall's box and the envelope's largest target (the
// shells' grading starts there), the farfield box and its L, the fill's grading.
struct FreePointFrame {
  Box wall, farfield;
  double spacing = 0, L = 0, grading = 0;
};

// `envelope` may be null when there are no regions.
FreePoints free_points(const std::vector<ShellBox>& shells,
                       const std::vector<SizingRegion>& regions, const EnvelopeClearance* envelope,
                       const FreePointFrame& f);

}  // namespace prismesh
