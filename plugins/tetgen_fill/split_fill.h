// prismesh — the inviscid region as two TetGen inputs, cut at the first sizing shell: an inner
// part (envelope to shell) and an outer one (shell to farfield), filled by two workers at once.
// The shell's lattice triangles become a facet of both, kept by -Y as every input facet is, so
// the two fills meet face to face with no point added on the cut. On the family's mesh 2 the two
// parts took 9.7 and 3.9 s of TetGen against 14.4 s for the whole (2.07M tets either way, min
// dihedral 7.3 / 5.6 against 6.3 deg); on the bundled capsule 0.64 and 0.48 against 0.95 s.
// The parts' sizes follow from the shell: 66% and 34% of the tets on mesh 2, 48% and 52% on the
// capsule. Tried and left: one more shell nearer, where a model of the count balanced the parts
// (mesh 2: cut at 1.11, 1.06M and 0.98M tets, whole run 9.0-9.8 s against 11.0-11.1 an hour
// before at the first shell), but a box's target follows its distance from the wall's box, finer
// than the body's own distance asks where the body fills its box poorly: 11-19% more tets on the
// catalog's round bodies (07, 08, 10a, 10b), where cutting at the first shell adds none.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "plugins/tetgen_fill/tetgen_call.h"
#include "plugins/tetgen_fill/tetgen_job.h"

namespace prismesh {

struct FillPart {
  TetgenInput in;
  std::vector<int> whole;  // the whole input's index of each of the part's points
};

// The whole input's layout, as the fill builds it: points [0, envelope_points) of the envelope's
// triangles [0, envelope_triangles), then the farfield's points (up to cut_first) and triangles
// (the rest), then the first shell's points [cut_first, cut_end) with `cut` (whole indices) as
// its faces, then the other shells' points, all outside the first. `inside`: a point inside the
// cut (the hole of the outer part).
struct FillLayout {
  size_t envelope_points = 0, envelope_triangles = 0, cut_first = 0, cut_end = 0;
  std::vector<std::array<int, 3>> cut;
  Vec3 inside;
  double cut_distance = 0;  // of the cut from the wall's box (reported)
};

std::array<FillPart, 2> split_fill(const TetgenInput& whole, const FillLayout& L);

// The whole input as the one part.
std::vector<FillPart> whole_part(const TetgenInput& whole);

// The parts' meshes, from their jobs (started by the caller, each on its part), in order.
// Debian's TetGen 1.5.0 fails on some parts whose whole it fills (an assertion in its segment
// recovery, addsteiner4recoversegment): the split only saves time, so where one of several
// parts fails the others are stopped and `whole` is filled in one call; `parts` becomes that
// one part and `split_failed` says why. A failure of a single part, or of the whole, is thrown.
struct FinishedFill {
  std::vector<TetgenOutput> outs;
  std::vector<double> seconds, peak_mb;  // each call's TetGen time and worker high-water mark
  std::string split_failed;
};
FinishedFill finish_fill(std::vector<std::unique_ptr<TetgenJob>>& jobs,
                         std::vector<FillPart>& parts, const TetgenInput& whole);

}  // namespace prismesh
