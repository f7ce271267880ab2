// prismesh — how much of the wall keeps its layers (ALGORITHM.md Sec. 8), per wall patch and in
// all: a face is at full height when each of its corner curves carries N layers at full scale.
// By count of faces (what the report always gave) and by area, which is what a flow sees: a few
// large faces reduced weigh more than many slivers.
#pragma once
#include <string>
#include <vector>

#include "core/context.h"

namespace prismesh {

struct Coverage {
  std::string patch;        // "" for the whole wall
  double area = 0;          // the wall's (or patch's) area
  double faces_full = 0;    // fraction of faces at full height
  double area_full = 0;     // fraction of area at full height
  double mean_ratio = 0;    // area-weighted mean of the faces' height / the full height
  double min_ratio = 1;     // the least height / full height of any curve
  double area_stopped = 0;  // fraction of area whose layers stop short of N (a corner has fewer)
  double area_gap = 0;      // fraction of area in true gaps (plugins/report/true_gaps.h)
};

// The whole wall first, then each patch in patch order.
std::vector<Coverage> layer_coverage(Context& ctx);

}  // namespace prismesh
