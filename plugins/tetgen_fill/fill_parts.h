// prismesh — the inviscid fill in K parts filled at once (issue 21), by recursive bisection: the
// region is cut in two in the ratio of the parts each side is to hold (K = 3: a third and two
// thirds, the larger cut again), at the first sizing shell (split_fill.h; the whole only, where
// it balances about as well) or by a plane at the estimate's quantile (plane_cut.h). The
// estimate is the fill's own model (fill_estimate.h) laid out in space: each envelope triangle's
// graded tets at its centroid, and the volume's tets at its target in octree cells over the
// farfield box. Parts come in a fixed order for a given K, so the mesh is the same whatever the
// number of workers that fill them. A plane that cannot be cut cleanly is tried a little to
// either side and along the other axes; a part no plane cuts stays whole (fewer parts), and the
// reason is reported.
#pragma once
#include <string>
#include <vector>

#include "core/geometry/intersect.h"
#include "plugins/tetgen_fill/split_fill.h"

namespace prismesh {

// What the estimate needs: the wall's box, the envelope's largest target, the fill's grading
// (0: TetGen's own), the farfield's box and L.
struct FillFrame {
  Box wall, farfield;
  double spacing = 0, grading = 0, L = 0;
};

struct FillParts {
  std::vector<FillPart> parts;
  // The cut faces' own points: whole index whole.points.size() + k is point k.
  std::vector<Vec3> face_points;
  std::vector<double> estimate;                  // each part's estimated tets
  int planes = 0;                                // plane cuts made
  std::vector<std::pair<int, double>> plane_at;  // each one's axis and place
  size_t face_triangles = 0;                     // their faces' triangles
  size_t target_scans = 0;                       // face points located by trying every tet
  std::string short_by;                          // why fewer parts than asked, or empty
};

// `whole` laid out as `layout` says; K >= 1 parts asked, `shell`: the first shell's cut may be
// used, `planes`: planes may be (not for a half model, whose plane facet is one part's).
FillParts fill_parts(const TetgenInput& whole, const FillLayout& layout, int K, bool shell,
                     bool planes, const FillFrame& frame);

}  // namespace prismesh
