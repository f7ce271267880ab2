// prismesh — envelopes whose faces TetGen's quality bound cannot meet, and the seeds that fill
// their inner part in its place.
//
// Why: -Y keeps every envelope face, and a tet on a face is no better than the face: its
// circumradius is at least the face's, its shortest edge at most the face's. Where the wall's own
// triangles are slender (a CAD export of an extruded aerofoil: span-long triangles a chordwise
// spacing wide), so are the envelope's, every tet on them breaks the bound (-q), and TetGen's
// Delaunay refinement beside them only grows cavities through their huge circumspheres: on
// OpenFOAM's NACA0012.obj two thirds of the fill's tets stayed below 15 deg after minutes of it.
// There the inner part of the split fill (envelope to first shell, split_fill.h), or the whole
// fill where no shell fits, is given a graded cloud of points of our own instead, and TetGen only
// tetrahedralizes (no -q): the same grading the shells state, no refinement to wait for. The
// outer part is refined as ever. Not with sizing regions (their insides are left to TetGen's
// refinement) nor on a half model (one call, its plane facet sampled apart).

#pragma once
#include <array>
#include <vector>

#include "core/geometry/intersect.h"
#include "core/vec.h"
#include "plugins/tetgen_fill/envelope_clearance.h"

namespace prismesh {

// A face is beyond repair when its radius-edge ratio passes the bound this many times over.
constexpr double beyond_repair = 10;

// The share of the envelope's area, triangles [0, n) of `triangles` over `points`, in faces whose
// radius-edge ratio (circumradius over shortest edge) exceeds beyond_repair * `ratio`.
double unrefinable_share(const std::vector<Vec3>& points,
                         const std::vector<std::array<int, 3>>& triangles, size_t n, double ratio);

// Past this share the inner part is seeded, not refined: where most of the envelope is beyond
// repair. Of the envelope's area so at the default bound: the catalog none, the real-CAD solids
// next to none (their walls' share below 0.001), OpenFOAM's bullet 0.48 (its barrel's long
// triangles; refined, as TetGen's refinement is quick there and helps the rest), the aerofoil
// export 0.97.
constexpr double seed_share = 0.8;

// The seeds of a part left unrefined, out to L-infinity distance `reach` from the wall's box (the
// first shell's, or where the shells would stop short of the farfield): boxes round the wall's
// box from where they clear the envelope's box by their own size out to within a size of
// `reach`, each a lattice on its faces at h = min(spacing + grading d, L) and the next h farther
// out, so the cloud is graded as the shells are; and a lattice at `spacing` (coarser if that
// would pass a million points) inside the wall's box, where the body leaves room clear of the
// envelope (envelope_clearance.h). Appended with their targets.
void inner_seeds(const Box& wall, const Box& envelope, double reach, double spacing, double grading,
                 double L, const EnvelopeClearance& clearance, std::vector<Vec3>& points,
                 std::vector<double>& target);

}  // namespace prismesh
