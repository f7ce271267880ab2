// prismesh — the layer mesh's geometry and its wall prisms, as functions the layers stage and
// the heights stage (which rebuilds after scaling heights) share.
#pragma once
#include "core/context.h"

namespace prismesh {

// Points of every growth curve at its scaled heights (ids by prefix sum); drops all cells,
// boundary faces and Steiner points, which are rebuilt after.
void place_points(Context& ctx);
// N prisms on every wall triangle (kept even if invalid: the heights stage scales the curves
// until every layer cell is valid), the wall boundary faces and the wall tags.
void face_prisms(Context& ctx);

}  // namespace prismesh
