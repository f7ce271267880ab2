// prismesh — where the wall faces itself closer than two full fronts: a true gap, where no
// mesher keeps full layers (two fronts of height H and the clearance the collisions keep
// between them do not fit), as against height lost to folds a better normal field would mend.
#pragma once
#include <vector>

#include "core/context.h"

namespace prismesh {

// Per wall face: whether the ray along its normal from its centroid meets another wall face
// within `reach` (2 H plus the outer layer's thickness, for the report).
std::vector<char> faces_in_true_gaps(const SurfaceMesh& m, double reach);

}  // namespace prismesh
