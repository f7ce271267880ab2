// prismesh — mending a layer mesh round by round (paper Sec. II-E, ALGORITHM.md Sec. 6, 9),
// shared by the collisions stage (every fault) and the heights stage (invalid cells only). Each
// round takes the faults found and fixes them by kind:
// - contiguous (one front folding on itself: the two sides are within a few rings on the wall
//   and face the same way; an invalid cell always) whose nodes all have one growth curve and
//   smoothing tries left: Laplacian smoothing of the directions over them and a ring of
//   neighbours, visibility kept;
// - otherwise the total height of the curves is reduced, graded to their neighbours, N layers
//   kept: a crossing curve is shortened itself (the other front's curves are shortened where
//   they cross in turn, so a short curve is not cut again by its neighbours' crossings), a fold
//   or an invalid cell at all its nodes; a node already at the smallest scale keeps fewer layers
//   instead (the last resort, below).
// The layers are rebuilt and everything found again until nothing is wrong.
#pragma once
#include <functional>
#include <string>

#include "core/layers/crossings.h"
#include "core/layers/rebuild.h"

namespace prismesh {

struct MendOptions {
  Reduction reduction;
  int smooth_tries = 0;  // smoothing rounds a node gets before its height is reduced instead
  int contiguous_rings = 4, rings = 1, iterations = 10;
  double visibility = 0.1;
};

struct MendResult {
  int rounds = 0;
  long crossings = 0, folds = 0, invalid = 0;  // found in the first round
  long nodes_smoothed = 0, moves = 0;
  long nodes_reduced = 0;   // nodes whose curves end below full height
  double min_scale = 1;     // the smallest height scale
  long nodes_stopped = 0;   // nodes whose curves keep fewer than N layers (the last resort)
  long layers_removed = 0;  // over all curves, the layers they keep fewer than N
};

// Where a node is still at fault at the smallest scale, the last resort (ALGORITHM.md Sec. 9):
// its layers stop short, just below an invalid cell, or to 0.6 of them a round for a crossing
// or a fold; when the rounds run out, every node of every fault keeps none. A wall with no
// layers has no fault, so this ends; it throws GeometryError (naming a node of the first fault,
// its point, the counts and, for an invalid cell, what made it) only if faults remain with
// every node of them bare, which a valid surface cannot give.
MendResult mend_layers(Context& ctx, const MendOptions& o, const std::function<Faults()>& find);
// The line that tells the user where layers stopped short (the report's coverage gives the area).
std::string stopped_summary(const MendResult& m);

}  // namespace prismesh
