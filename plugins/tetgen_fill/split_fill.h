// prismesh — the inviscid region as two TetGen inputs, cut at the first sizing shell: an inner
// part (envelope to shell) and an outer one (shell to farfield), one of the cuts fill_parts.h
// chooses from. The shell's lattice triangles become a facet of both, kept by -Y as every input
// facet is, so the two fills meet face to face with no point added on the cut. The parts' sizes
// follow from the shell, so they are not balanced (the inner part is the larger on fine meshes):
// fill_parts.h takes this cut only where it balances about as well as a plane, or for a seeded
// inner part. Tried and left: a shell nearer the wall where a model of the count balances the
// parts; but a box's target follows its distance from the wall's box, finer than the body's own
// distance asks where the body fills its box poorly, which adds tets on round bodies
// (bench/RESULTS.md).
#pragma once
#include <array>
#include <functional>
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
// its faces, then the sizing regions' points inside it [cut_end, inner_end), then the other free
// points, all outside the first shell. `inside`: a point inside the cut (the hole of the outer
// part).
struct FillLayout {
  size_t envelope_points = 0, envelope_triangles = 0, cut_first = 0, cut_end = 0, inner_end = 0;
  std::vector<std::array<int, 3>> cut;
  Vec3 inside;
  double cut_distance = 0;   // of the cut from the wall's box (reported)
  std::string uncut;         // why a fill with a first shell is not cut there (reported)
  size_t region_points = 0;  // the sizing regions' points among the free ones (reported)
  // An envelope TetGen cannot refine against (slender_envelope.h): the share of its area so,
  // the seeds put in the inner part ([cut_end, inner_end) holds them) and that part's switches,
  // without -q; no seeds and no switches of its own otherwise.
  // `seeded_whole`: no cut, the whole fill seeded and unrefined, by its own switches.
  double unrefinable = 0;
  size_t seeds = 0;
  bool seeded_whole = false;
  std::string inner_switches;
};

// The inner part takes L.inner_switches where there are any.
std::array<FillPart, 2> split_fill(const TetgenInput& whole, const FillLayout& L);

// Starts the parts from `from` on not yet started (null jobs). Under mpirun part k runs on rank
// k mod ranks (core/ranks.h), one at a time on each other rank; here as many at once as there
// are cores (core_count()). The rest wait, in part order.
void start_parts(std::vector<std::unique_ptr<TetgenJob>>& jobs, const std::vector<FillPart>& parts,
                 size_t from);

// The whole input as the one part.
std::vector<FillPart> whole_part(const TetgenInput& whole);

// The parts' meshes, from their jobs, in order: the caller starts some (null: not yet), and the
// rest start as others finish, as many running as there are cores.
// Debian's TetGen 1.5.0 fails on some parts whose whole it fills (an assertion in its segment
// recovery, addsteiner4recoversegment): the split only saves time, so where one of several
// parts fails the others are stopped and `whole` is filled in one call; `parts` becomes that
// one part and `split_failed` says why. Where the one call of a half model fails, it is made
// again with the plane facet's polygons in the other order, the trace first (plane_facet.h), and
// `plane_reordered` says why (not where its worker was killed, out of memory most often). Any
// other failure is thrown.
struct FinishedFill {
  std::vector<TetgenOutput> outs;
  std::vector<double> seconds, peak_mb;  // each call's TetGen time and worker high-water mark
  std::vector<int> rank;                 // the MPI rank each ran on (0: here)
  std::string split_failed, plane_reordered;
};
// `restarted` is called when the whole is started in place of the parts.
FinishedFill finish_fill(
    std::vector<std::unique_ptr<TetgenJob>>& jobs, std::vector<FillPart>& parts,
    const TetgenInput& whole, const std::function<void()>& restarted = [] {});

}  // namespace prismesh
