// prismesh — how many tetrahedra TetGen will make, estimated before it starts, so a fill that
// cannot finish in this machine's memory is refused up front (a farfield edge of 1e-12 once grew
// TetGen by 45 MB/s toward it) rather than ended by the OOM killer or never. The region between
// nested boxes (the envelope's, the sizing shells', the farfield's) is taken at the larger
// target bounding each shell of it: TetGen's targets interpolate between them.
#pragma once
#include <vector>

#include "core/geometry/intersect.h"
#include "plugins/tetgen_fill/sizing_regions.h"
#include "plugins/tetgen_fill/sizing_shells.h"
#include "plugins/tetgen_fill/tetgen_call.h"

namespace prismesh {

// How fast TetGen's own interpolation of the targets grows the size away from the envelope,
// as a shell grading (fitted with the estimate below).
constexpr double ungraded_fill_grading = 0.3;
// Tets per (volume / target^3) of the boxes' regions and per graded cube next to the envelope,
// fitted to 74 fills (the catalog and the bundled capsule at grading 0, 0.2, 0.5, size_scale
// 0.5, farfield L = 1): the estimate is 0.55-1.94 times the tets TetGen made.
constexpr double tets_per_cube = 7.3, tets_per_graded_cube = 4.9;

// Tetrahedra of the fill of `in`, whose first `envelope_triangles` triangles are the envelope's
// (of bounding box `envelope` and largest target `envelope_target`); `grading`: the shells'
// (0, or no shells: TetGen's own interpolation).
double estimate_fill_tets(const TetgenInput& in, size_t envelope_triangles, const Box& envelope,
                          double envelope_target, const std::vector<ShellBox>& shells,
                          const Box& farfield, double L, double grading);

// Tetrahedra the sizing regions add: their volume at their targets and their graded halos,
// each region cut to the farfield box's extent (boxes exactly, the others along their length).
double estimate_region_tets(const std::vector<SizingRegion>& regions, const Box& farfield,
                            double grading);

// Throws InputError("tetgen_fill", ...) when `tets` would need more memory than this machine
// has, naming the estimate and what sets it (`region_tets` of them the sizing regions').
void refuse_oversized_fill(double tets, double L, double grading, double region_tets = 0);

}  // namespace prismesh
