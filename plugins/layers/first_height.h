// prismesh — the least first-layer height at which the first cells of this wall keep
// OpenFOAM's aspect ratio within a bound (core/geometry/cell_aspect.h). The wall stays the
// input (ALGORITHM.md Sec. 0), so a CAD export's long triangles and long ridge edges can only be
// met by a taller first layer; auto h1 takes it (growth_params.h).
#pragma once
#include "core/growth.h"
#include "core/surface_mesh.h"

namespace prismesh {

// The largest, over the wall's triangles (their prisms) and its blended edges (their ridge
// cells at the best segment angle between the curves `C` gives them), of the least height for
// `bound`.
double aspect_first_height(SurfaceMesh& m, const GrowthCurves& C, double bound);

}  // namespace prismesh
