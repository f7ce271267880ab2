// prismesh — the inviscid region cut in two at the first sizing shell (split_fill.h).
#include "plugins/tetgen_fill/split_fill.h"

#include <algorithm>
#include <numeric>

#include "core/errors.h"
#include "core/parallel.h"
#include "core/ranks.h"

namespace prismesh {

std::array<FillPart, 2> split_fill(const TetgenInput& whole, const FillLayout& L) {
  std::array<FillPart, 2> parts;
  auto take = [&](FillPart& P, size_t b, size_t e) {
    for (size_t v = b; v < e; ++v) {
      P.whole.push_back(static_cast<int>(v));
      P.in.points.push_back(whole.points[v]);
      P.in.target.push_back(whole.target[v]);
    }
  };
  // Inner: the envelope and the cut, the body's holes.
  FillPart& I = parts[0];
  take(I, 0, L.envelope_points);
  take(I, L.cut_first, L.inner_end);
  I.in.triangles.assign(whole.triangles.begin(), whole.triangles.begin() + L.envelope_triangles);
  const int shift = static_cast<int>(L.envelope_points) - static_cast<int>(L.cut_first);
  for (const auto& t : L.cut) I.in.triangles.push_back({t[0] + shift, t[1] + shift, t[2] + shift});
  I.in.holes = whole.holes;
  // Outer: every point from the farfield's on but the regions' inside the cut (the other free
  // points are outside it), the farfield and the cut, and everything inside the cut a hole.
  FillPart& O = parts[1];
  take(O, L.envelope_points, L.cut_end);
  take(O, L.inner_end, whole.points.size());
  const int back = static_cast<int>(L.envelope_points);
  for (size_t f = L.envelope_triangles; f < whole.triangles.size(); ++f) {
    const auto& t = whole.triangles[f];
    O.in.triangles.push_back({t[0] - back, t[1] - back, t[2] - back});
  }
  for (const auto& t : L.cut) O.in.triangles.push_back({t[0] - back, t[1] - back, t[2] - back});
  O.in.holes = {L.inside};
  I.in.switches = O.in.switches = whole.switches;
  if (!L.inner_switches.empty()) I.in.switches = L.inner_switches;
  return parts;
}

void start_parts(std::vector<std::unique_ptr<TetgenJob>>& jobs, const std::vector<FillPart>& parts,
                 size_t from) {
  jobs.resize(parts.size());
  const int ranks = rank_count();
  std::vector<int> running(static_cast<size_t>(ranks), 0);
  for (const auto& job : jobs)
    if (job && job->running()) ++running[static_cast<size_t>(job->rank())];
  for (size_t j = from; j < parts.size(); ++j) {
    const int rank = static_cast<int>(j % static_cast<size_t>(ranks));
    int& busy = running[static_cast<size_t>(rank)];
    if (jobs[j] || busy >= (rank == 0 ? core_count() : 1)) continue;
    jobs[j] = std::make_unique<TetgenJob>(parts[j].in, rank);
    ++busy;
  }
}

std::vector<FillPart> whole_part(const TetgenInput& whole) {
  FillPart P{whole, std::vector<int>(whole.points.size())};
  std::iota(P.whole.begin(), P.whole.end(), 0);
  std::vector<FillPart> one;
  one.push_back(std::move(P));
  return one;
}

namespace {

// A half model's call that may be made again with its plane facet in the other order: not after
// its worker was killed (out of memory in one order, it would be in the other).
bool reorderable(const TetgenInput& in, const TetgenJob& failed) {
  return in.plane_outline > 0 && in.plane_outline < in.plane_segments.size() && !failed.killed();
}

// The plane facet's trace first, then its outline (plane_facet.h).
TetgenInput trace_first(const TetgenInput& in) {
  TetgenInput again = in;
  std::rotate(again.plane_segments.begin(),
              again.plane_segments.begin() + static_cast<long>(in.plane_outline),
              again.plane_segments.end());
  again.plane_outline = 0;
  return again;
}

}  // namespace

FinishedFill finish_fill(std::vector<std::unique_ptr<TetgenJob>>& jobs,
                         std::vector<FillPart>& parts, const TetgenInput& whole,
                         const std::function<void()>& restarted) {
  FinishedFill f;
  // Parts not yet started start as others finish.
  auto finish_all = [&] {
    for (size_t k = 0; k < jobs.size(); ++k) {
      start_parts(jobs, parts, k);
      f.outs.push_back(jobs[k]->finish());
      f.seconds.push_back(jobs[k]->tetgen_seconds());
      f.peak_mb.push_back(jobs[k]->worker_peak_mb());
      f.rank.push_back(jobs[k]->rank());
      jobs[k].reset();
    }
    jobs.clear();
  };
  try {
    finish_all();
  } catch (const GeometryError& e) {
    const bool split = parts.size() > 1;
    if (!split && !reorderable(whole, *jobs[0])) throw;
    f = FinishedFill{};
    (split ? f.split_failed : f.plane_reordered) = e.what();
    jobs.clear();  // stops the other part's worker
    parts = whole_part(split ? whole : trace_first(whole));
    jobs.push_back(std::make_unique<TetgenJob>(parts[0].in));
    restarted();
    finish_all();
  }
  return f;
}

}  // namespace prismesh
