// prismesh — the outer-layer split and the envelope (shared by the outer_split and heights
// stages): every layer cell with one exposed quad is capped by a pyramid on it where the cap
// crosses no envelope face, the others split at a Steiner point at their centroid (a pyramid on
// each unexposed quad, a tet on each triangle, two tets on each exposed quad), so TetGen sees
// only triangles and the cell's other faces keep matching (ALGORITHM.md Sec. 7, 9).
#pragma once
#include "core/context.h"

namespace prismesh {

struct SplitCounts {
  long cells_capped = 0, cells_split = 0, envelope = 0;
};
// Splits, then sets ctx.envelope (exposed non-wall faces, outward) and ctx.holes.
SplitCounts split_outer(Context& ctx);

}  // namespace prismesh
