// prismesh — the layer mesh's geometry and its wall prisms, as functions the layers stage and
// the heights stage (which rebuilds after scaling heights) share.
#pragma once
#include "core/context.h"

namespace prismesh {

// Points of every growth curve at its scaled heights, N or its limit (ids by prefix sum); drops
// all cells, boundary faces and Steiner points, which are rebuilt after.
void place_points(Context& ctx);
// The prisms on every wall triangle, as many as its three corner curves all carry (N unless one
// was stopped short: ALGORITHM.md Sec. 9), kept even if invalid (the collisions and heights
// stages mend the curves until every layer cell is valid); face f's are prisms
// [ctx.face_prisms[f], ctx.face_prisms[f + 1]), layer 1 first. Then the wall boundary faces and
// the wall tags.
void face_prisms(Context& ctx);
// Whether the last resort stopped any curve short of N layers.
bool layers_stopped(const Context& ctx);
// A column of cells ends at the lowest of its curves, so a stopped curve can leave its
// neighbours' top points unused by any cell: lowers those curves' limits to the highest layer a
// cell uses (no point may be left unused); true if any changed, and the cells must be rebuilt.
bool trim_unused_layers(Context& ctx);

}  // namespace prismesh
