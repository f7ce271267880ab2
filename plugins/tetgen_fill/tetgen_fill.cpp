// prismesh — stage tetgen_fill: the inviscid region between the layer envelope and the farfield,
// filled by TetGen with boundary preservation (-Y: no Steiner points on the envelope, so the
// fill conforms to the layers), a quality bound and per-vertex target lengths (-m), TetGen
// interpolating them for grading (paper Sec. II-F, ALGORITHM.md Sec. 7) between the envelope,
// the sizing shells (sizing_shells.h) and the farfield. The region is cut into parts filled at
// once (fill_parts.h), each by TetGen in a worker process (tetgen_job.h), started ahead of the
// stages that only seldom change the envelope (collisions) and restarted if they did change its
// input: TetGen is most of the run and single-threaded, so its parts and the layer work go on
// side by side. The parts' tets are joined in part order and their worst mended by moving free
// points (fill_smoothing.h). Where most of the envelope is too slender for TetGen's bound, the
// inner part (the whole fill if there is no cut) is seeded with our own graded points and not
// refined (slender_envelope.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "core/errors.h"
#include "core/layers/halve.h"
#include "core/mesh_check.h"
#include "core/parallel.h"
#include "core/ranks.h"
#include "core/stage.h"
#include "plugins/tetgen_fill/envelope_clearance.h"
#include "plugins/tetgen_fill/fill_estimate.h"
#include "plugins/tetgen_fill/fill_parts.h"
#include "plugins/tetgen_fill/fill_smoothing.h"
#include "plugins/tetgen_fill/free_points.h"
#include "plugins/tetgen_fill/plane_facet.h"
#include "plugins/tetgen_fill/sizing_regions.h"
#include "plugins/tetgen_fill/sizing_shells.h"
#include "plugins/tetgen_fill/slender_envelope.h"
#include "plugins/tetgen_fill/split_fill.h"
#include "plugins/tetgen_fill/tetgen_job.h"

namespace prismesh {
namespace {

class TetgenFill : public Stage {
 public:
  explicit TetgenFill(Params& p) {
    ratio_ = p.number("quality", 1.3, "TetGen radius-edge ratio bound (-q)", Range::above(1.0));
    angle_ = p.number("min_dihedral", 15, "TetGen dihedral angle bound, degrees (-q)",
                      Range{0, 30, false, false});
    // Bounded: below 0.2 the targets fall far under the envelope edges -Y keeps, and TetGen's
    // count grows as 1/size_scale^3 while its quality falls (at 1e-6 it never ends).
    size_scale_ = p.number("size_scale", 1.0, "multiplies the target lengths at the envelope",
                           Range::between(0.2, 10));
    // On by default: fewer tets below TetGen's angle bound on nearly every bundled and catalog
    // surface, and less of TetGen's time on fine meshes (sizing_shells.cpp, bench/RESULTS.md).
    grading_ = p.number("grading", 0.2,
                        "edge length per distance from the wall on the sizing shells, boxes "
                        "from 4 envelope spacings / grading out (sizing_shells.h); 0: none, "
                        "TetGen's interpolation of the targets alone",
                        Range::between(0, 1));
    split_ = p.flag("split", true,
                    "fill the inviscid region in parts at once (tetgen_fill.parts of them); "
                    "false: one TetGen call on the whole");
    parts_ = p.integer("parts", 2,
                       "how many parts the fill is cut into, at the first sizing shell and by "
                       "planes, each filled by a TetGen worker, as many at once as there are "
                       "cores (fill_parts.h); the mesh depends on it, not on the cores",
                       Range::between(1, 64));
    save_input_ = p.text("save_input", "",
                         "also write TetGen's input as PATH.node/.poly/.mtr (to inspect a "
                         "failure, or to time TetGen alone: bench/family.sh)");
    save_where_ = p.where("save_input");
    regions_ = read_regions(p);
  }
  std::vector<std::string> needs() const override { return {"envelope", "farfield"}; }
  std::vector<Destination> writes() const override {
    if (save_input_.empty()) return {};
    std::vector<Destination> d;
    for (const char* ext : {".node", ".poly", ".mtr"})
      d.push_back({save_input_ + ext, save_where_, "TetGen input"});
    return d;
  }
  std::vector<std::string> provides() const override { return {"volume"}; }

  // TetGen starts here when the envelope and the farfield are ready before the stages between
  // (collisions): those mostly leave the envelope as it is, and TetGen is most of the run.
  void ahead(Context& ctx) override {
    if (ctx.symmetry.active()) return;  // the half is cut from the final layers (halve.h)
    FillLayout layout;
    ahead_input_ = input(ctx, nullptr, nullptr, &layout);
    ahead_cut_ = parts(ctx, ahead_input_, layout);
    start_parts(jobs_, ahead_cut_.parts, 0);
  }

  void run(Context& ctx) override {
    std::vector<int> global;
    std::vector<Vec3> shells;
    FillLayout layout;
    double estimate = 0;
    halve_layers(ctx);
    ctx.phase("TetGen's input: the envelope, the sizing shells and regions");
    TetgenInput in = input(ctx, &global, &shells, &layout, &estimate);
    const auto c0 = std::chrono::steady_clock::now();
    // The parts as cut ahead where the input is as it was (the cut is a pure function of it).
    FillParts cut = !ahead_cut_.parts.empty() && same(in, ahead_input_) ? std::move(ahead_cut_)
                                                                        : parts(ctx, in, layout);
    const double cut_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    std::vector<FillPart>& P = cut.parts;
    const bool ahead = !jobs_.empty();
    const size_t reused = keep_unchanged(P);
    const long shell_points =
        static_cast<long>(shells.size() - layout.region_points - layout.seeds);
    const size_t dropped = drop_unused_free_points(in, cut, layout.cut_first, global, shells);
    add_farfield(ctx);
    // The points inside the fill (the sizing shells', regions' and seeds', appended after the
    // check beside TetGen, then the cut faces' and TetGen's): free to move, as none is a layer
    // cell's corner or on a facet and that check's fingerprint holds none of them.
    const int first_free = static_cast<int>(ctx.mesh.points.size());
    ctx.out() << "      TetGen -" << in.switches << " on " << in.points.size() << " points, "
              << in.triangles.size() << " boundary triangles"
              << (P.size() > 1 ? ", in " + std::to_string(P.size()) + " parts" +
                                     (cut.planes ? " cut by " + std::to_string(cut.planes) +
                                                       (cut.planes > 1 ? " planes" : " plane")
                                                 : " cut at the first sizing shell")
                               : "")
              << (split_ && P.size() == 1 && !layout.uncut.empty()
                      ? ", in one call (" + layout.uncut + ")"
                      : "")
              << (!ahead ? ""
                  : reused == P.size()
                      ? " (started ahead)"
                      : " (restarted: the envelope changed after it started ahead)")
              << "\n";
    if (unrefined_seeds(layout, P.size())) {
      char share[32];
      std::snprintf(share, sizeof share, "%.2f", layout.unrefinable);
      ctx.out() << "      " << share << " of the envelope's area is too slender for TetGen's "
                << "bound (slender wall triangles): "
                << (P.size() > 1 ? "the inner part" : "the fill") << " seeded with " << layout.seeds
                << " points of our own, not refined\n";
    }
    if (!regions_.empty())
      ctx.out() << "      " << regions_.size() << " sizing region"
                << (regions_.size() > 1 ? "s" : "") << ": " << layout.region_points << " points\n";
    if (!save_input_.empty()) save_tetgen_input(in, save_input_);
    const auto t0 = std::chrono::steady_clock::now();
    watch_workers(ctx);
    check_beside(ctx, global);
    ctx.mesh.points.insert(ctx.mesh.points.end(), shells.begin(), shells.end());
    const auto t1 = std::chrono::steady_clock::now();
    FinishedFill done = finish_fill(jobs_, P, in, [&] { watch_workers(ctx); });
    if (ctx.progress) ctx.progress->watch(nullptr);
    ctx.phase("taking TetGen's tets");
    if (!done.split_failed.empty())
      ctx.out() << "      the two parts failed (" << done.split_failed
                << "); TetGen again on the whole\n";
    if (!done.plane_reordered.empty())
      ctx.out() << "      the fill failed (" << done.plane_reordered
                << "); TetGen again with the symmetry plane's trace first\n";
    Json& r = ctx.report["fill"];
    r["switches"] = in.switches;
    r["started_ahead"] = Json(ahead && reused == P.size());
    report_workers(r, done);
    r["check_beside_s"] = Json(std::chrono::duration<double>(t1 - t0).count());  // beside TetGen
    r["waited_s"] = Json(  // for TetGen, after that check
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
    const size_t first_tet = ctx.mesh.tets.size();
    if (P.size() > 1) {  // the cut faces' points join the mesh's (the whole has none)
      for (size_t k = 0; k < cut.face_points.size(); ++k)
        global.push_back(static_cast<int>(ctx.mesh.points.size() + k));
      ctx.mesh.points.insert(ctx.mesh.points.end(), cut.face_points.begin(), cut.face_points.end());
    }
    Taken taken = take_tets(ctx, P, done.outs, global);
    // A half model's TetGen points may lie on its plane facet, which must stay a plane.
    const size_t smoothed =
        ctx.symmetry.active() ? 0
                              : smooth_fill(ctx.mesh.points, ctx.mesh.tets.data() + first_tet,
                                            taken.tets, first_free, std::cos(angle_ * M_PI / 180));
    if (smoothed) measure(ctx.mesh, first_tet, taken);
    if (ctx.symmetry.active())
      add_plane_faces(ctx.mesh, first_tet, ctx.symmetry, symmetry_tag(ctx.mesh));
    const double worst = taken.tets ? std::acos(taken.worst_cos) * 180 / M_PI : 180;
    r["inviscid_tets"] = Json(static_cast<long>(taken.tets));
    r["estimated_tets"] = Json(estimate);  // before TetGen (fill_estimate.h)
    r["steiner_points"] = Json(static_cast<long>(taken.new_points));
    r["smoothed_points"] = Json(static_cast<long>(smoothed));     // fill_smoothing.h
    r["dropped_free_points"] = Json(static_cast<long>(dropped));  // too near a cut face
    r["shell_points"] = Json(shell_points);
    r["regions"] = Json(static_cast<long>(regions_.size()));
    r["region_points"] = Json(static_cast<long>(layout.region_points));
    r["unrefinable_share"] = Json(layout.unrefinable);  // of the envelope's area
    r["inner_seeds"] = Json(static_cast<long>(unrefined_seeds(layout, P.size())));
    r["uncut"] = layout.uncut;  // why the fill was not cut at the first shell, or empty
    if (P.size() > 1 && !cut.planes) r["cut_distance"] = Json(layout.cut_distance);
    r["parts"] = Json(static_cast<long>(P.size()));
    r["cut_s"] = Json(cut_s);  // cutting the parts in the run (0 where cut ahead)
    r["cut_planes"] = Json(static_cast<long>(P.size() > 1 ? cut.planes : 0));
    r["cut_face_triangles"] = Json(static_cast<long>(P.size() > 1 ? cut.face_triangles : 0));
    r["cut_face_points"] = Json(static_cast<long>(P.size() > 1 ? cut.face_points.size() : 0));
    r["cut_target_scans"] = Json(static_cast<long>(cut.target_scans));  // walks that gave up
    r["parts_short_by"] = cut.short_by;  // why fewer parts than asked, or empty
    Json est = Json::array();
    for (double e : cut.estimate) est.push_back(Json(e));
    r["parts_estimated_tets"] = est;
    Json planes = Json::array();
    for (const auto& [axis, at] : cut.plane_at) {
      Json p = Json::array();
      p.push_back(Json(static_cast<long>(axis))), p.push_back(Json(at));
      planes.push_back(p);
    }
    r["cut_plane_at"] = planes;  // axis (0: x) and coordinate of each plane cut, in order
    r["split_failed"] = done.split_failed;  // why the parts were filled again as one, or empty
    r["plane_reordered"] = done.plane_reordered;  // why the plane facet was given again, or empty
    r["min_dihedral_deg"] = Json(worst);
    r["tets_below_dihedral_bound"] = Json(taken.below);
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%zu tets, %zu new points, min dihedral %.2f deg (%ld below %.4g)", taken.tets,
                  taken.new_points, worst, taken.below, angle_);
    ctx.out() << "      " << buf << "\n";
  }

 private:
  // The free points no part keeps (too near a cut face, plane_cut.h) leave the whole input, its
  // mesh ids and the mesh's free points, so no point of the mesh is left without a cell (the
  // whole, filled in one call where the parts fail, has them no more either). Free points are
  // the whole input's from `first_free` on, numbered so in the mesh. Returns their number.
  static size_t drop_unused_free_points(TetgenInput& in, FillParts& cut, size_t first_free,
                                        std::vector<int>& global, std::vector<Vec3>& shells) {
    std::vector<char> used(in.points.size() + cut.face_points.size(), 0);
    for (const FillPart& P : cut.parts)
      for (int v : P.whole) used[v] = 1;
    size_t dropped = 0;
    for (size_t v = first_free; v < in.points.size(); ++v) dropped += !used[v];
    if (dropped == 0 || cut.parts.size() < 2) return 0;
    std::vector<int> to(used.size(), -1);
    TetgenInput kept = in;
    kept.points.clear(), kept.target.clear();
    std::vector<Vec3> free;
    std::vector<int> ids;
    for (size_t v = 0; v < in.points.size(); ++v) {
      if (v >= first_free && !used[v]) continue;
      to[v] = static_cast<int>(kept.points.size());
      kept.points.push_back(in.points[v]), kept.target.push_back(in.target[v]);
      if (v >= first_free) free.push_back(shells[v - first_free]);
      if (v < first_free) ids.push_back(global[v]);
    }
    for (size_t k = 0; k < free.size(); ++k)
      ids.push_back(global[first_free] + static_cast<int>(k));
    for (size_t k = 0; k < cut.face_points.size(); ++k)
      to[in.points.size() + k] = static_cast<int>(kept.points.size() + k);
    for (auto& t : kept.triangles)
      for (int& v : t) v = to[v];
    for (FillPart& P : cut.parts)
      for (int& v : P.whole) v = to[v];
    in = std::move(kept), global = std::move(ids), shells = std::move(free);
    return dropped;
  }

  // A part whose input is as it was started ahead keeps its worker (or its place in the
  // queue); the others start again. Returns the number kept.
  size_t keep_unchanged(const std::vector<FillPart>& P) {
    size_t kept = 0;
    const std::vector<FillPart>& before = ahead_cut_.parts.empty() ? P : ahead_cut_.parts;
    const bool started = !jobs_.empty();
    if (before.size() != P.size()) jobs_.clear();
    jobs_.resize(P.size());
    for (size_t k = 0; k < P.size(); ++k) {
      if (started && before.size() == P.size() && (&before == &P || same(P[k].in, before[k].in)))
        ++kept;
      else
        jobs_[k].reset();
    }
    ahead_cut_ = FillParts{};
    ahead_input_ = TetgenInput{};
    start_parts(jobs_, P, 0);
    return kept;
  }
  // The progress line while TetGen runs: each worker's phase and their memory.
  void watch_workers(Context& ctx) const {
    if (!ctx.progress) return;
    std::vector<std::shared_ptr<WorkerWatch>> w;
    for (const auto& job : jobs_)
      if (job) w.push_back(job->watch());
    ctx.progress->watch([w] {
      std::string s = "TetGen";
      double mb = 0;
      for (size_t k = 0; k < w.size(); ++k) {
        const double m = w[k]->memory_mb();
        const std::string phase = m > 0 || w[k]->remote() ? w[k]->phase() : "done";
        mb += m;
        s += w.size() == 1 ? ": " : ", part " + std::to_string(k + 1) + ": ";
        s += phase.empty() ? "starting" : phase;
      }
      char buf[48];
      std::snprintf(buf, sizeof buf, "; %s %.0f MB", w.size() == 1 ? "worker" : "workers", mb);
      return s + buf;
    });
  }

  // The farfield box's points join the mesh after its points, as `input` numbered them (the
  // free points after them, once the check beside TetGen has seen the rest); the box's
  // triangles are the farfield patch.
  static void add_farfield(Context& ctx) {
    VolumeMesh& M = ctx.mesh;
    const FarfieldBox& F = ctx.farfield;
    const int box = static_cast<int>(M.points.size());
    M.points.insert(M.points.end(), F.points.begin(), F.points.end());
    // A patch per name (an input's outer boundary's patch, else its kind's name: one patch, or
    // farfield.split's sides, inlet and outlet), numbered by kind, then by first appearance.
    int next = 1;
    for (const BoundaryTag& t : M.tags) next = std::max(next, t.id + 1);
    auto kind = [&](size_t t) { return F.part.empty() ? BoundaryKind::farfield : F.part[t]; };
    auto patch = [&](size_t t) {
      return F.names.empty() ? std::string(name(kind(t))) : F.names[t];
    };
    std::vector<int> tri_tag(F.triangles.size());
    std::map<std::string, int> ids;
    for (BoundaryKind k : {BoundaryKind::farfield, BoundaryKind::inlet, BoundaryKind::outlet})
      for (size_t t = 0; t < F.triangles.size(); ++t) {
        if (kind(t) != k) continue;
        const auto [it, fresh] = ids.try_emplace(patch(t), next);
        if (fresh) M.tags.push_back({next++, patch(t), k});
        tri_tag[t] = it->second;
      }
    for (size_t t = 0; t < F.triangles.size(); ++t) {
      const auto& f = F.triangles[t];
      M.tris.push_back({box + f[0], box + f[1], box + f[2]});
      M.tri_tags.push_back(tri_tag[t]);
    }
  }

  // The cells so far are final and TetGen runs in its workers, each on a core of its own: they
  // are checked on what is left meanwhile (write finishes the check), with the wall the write
  // stage compares the mesh with (its check reuses this part's verdict where the mesh's extent
  // and wall faces stayed the same). TetGen attaches only at its input points.
  static void check_beside(Context& ctx, const std::vector<int>& global) {
    std::vector<char> open(ctx.mesh.points.size(), 0);
    for (int v : global)
      if (static_cast<size_t>(v) < open.size()) open[v] = 1;  // the free points come after
    const std::vector<std::array<Vec3, 3>> wall = wall_triangles(ctx);
    CheckOptions opt;
    opt.surface = &wall;
    ctx.checked = check_first(ctx.mesh, std::move(open), opt);
  }

  // The parts run at once: the longer is TetGen's time on the run's path, and their peaks add
  // up.
  static void report_workers(Json& r, const FinishedFill& done) {
    double tetgen_s = 0, worker_mb = 0;
    Json parts_s = Json::array(), parts_tets = Json::array(), parts_points = Json::array(),
         parts_rank = Json::array();
    for (size_t k = 0; k < done.outs.size(); ++k) {
      parts_rank.push_back(Json(static_cast<long>(done.rank[k])));
      tetgen_s = std::max(tetgen_s, done.seconds[k]), worker_mb += done.peak_mb[k];
      parts_s.push_back(Json(done.seconds[k]));
      parts_tets.push_back(Json(done.outs[k].tets.size()));
      parts_points.push_back(Json(done.outs[k].new_points.size()));
    }
    r["tetgen_s"] = Json(tetgen_s);  // TetGen's own call in its worker, without our conversions
    r["tetgen_parts_s"] = parts_s;   // each part's, inner then outer
    r["tetgen_parts_tets"] = parts_tets;
    r["tetgen_parts_new_points"] = parts_points;         // TetGen's Steiner points, part by part
    r["worker_peak_mb"] = Json(worker_mb);               // the worker's own high-water mark
    r["ranks"] = Json(static_cast<long>(rank_count()));  // MPI's under mpirun, else 1
    r["tetgen_parts_rank"] = parts_rank;                 // where each part ran (0: here)
  }

  struct Quality {
    double worst_cos = -1;  // of the smallest dihedral angle
    long below = 0;
  };
  struct Taken {
    size_t tets = 0, new_points = 0;
    double worst_cos = -1;
    long below = 0;
  };

  // The fill's tets' worst angle and count below the bound, again (after smoothing).
  void measure(const VolumeMesh& M, size_t first, Taken& taken) const {
    constexpr size_t chunk = 1 << 15;
    const double bound_cos = std::cos(angle_ * M_PI / 180);
    std::vector<Quality> part(range_count(taken.tets, chunk));
    parallel_ranges(taken.tets, chunk, [&](size_t c, size_t b, size_t e) {
      Quality q;
      for (size_t i = first + b; i < first + e; ++i) {
        const auto& t = M.tets[i];
        const double cos_d =
            smallest_dihedral_cos(M.points[t[0]], M.points[t[1]], M.points[t[2]], M.points[t[3]]);
        q.worst_cos = std::max(q.worst_cos, cos_d);
        q.below += cos_d > bound_cos;
      }
      part[c] = q;
    });
    taken.worst_cos = -1, taken.below = 0;
    for (const Quality& q : part)
      taken.worst_cos = std::max(taken.worst_cos, q.worst_cos), taken.below += q.below;
  }

  // Each part's points as mesh ids: its input points by the whole input's, its new points
  // appended in order, part after part; its tets likewise, in TetGen's order, each tet wound
  // positive and its smallest dihedral angle measured. TetGen's neighbours spare the final
  // check a face index over its tets (verified there; the cut's faces, on no part's list, are
  // paired with the boundary's).
  Taken take_tets(Context& ctx, const std::vector<FillPart>& P, std::vector<TetgenOutput>& outs,
                  const std::vector<int>& global) const {
    VolumeMesh& M = ctx.mesh;
    Taken taken;
    for (const TetgenOutput& o : outs) taken.tets += o.tets.size();
    const size_t first = M.tets.size();
    M.tets.resize(first + taken.tets);
    M.info[static_cast<int>(CellType::tet)].resize(first + taken.tets,
                                                   CellInfo{0, CellKind::inviscid, -1});
    bool claims = true;
    for (const TetgenOutput& o : outs) claims &= o.neighbours.size() == o.tets.size();
    std::vector<std::array<int, 4>> neighbours;  // the parts' claims, by tet of the whole
    std::vector<Quality> quality;
    size_t offset = 0;
    for (size_t k = 0; k < P.size(); ++k) {
      TetgenOutput& out = outs[k];
      const int n_in = static_cast<int>(P[k].in.points.size());
      std::vector<int> id(n_in + out.new_points.size());
      for (int l = 0; l < n_in; ++l) id[l] = global[P[k].whole[l]];
      for (size_t l = 0; l < out.new_points.size(); ++l)
        id[n_in + l] = static_cast<int>(M.points.size() + l);
      M.points.insert(M.points.end(), out.new_points.begin(), out.new_points.end());
      taken.new_points += out.new_points.size();
      const std::vector<Quality> part =
          convert_part(P[k].in.points, out, id, claims, offset, M.tets.data() + first + offset);
      quality.insert(quality.end(), part.begin(), part.end());
      if (claims && neighbours.empty())
        neighbours = std::move(out.neighbours);
      else if (claims)
        neighbours.insert(neighbours.end(), out.neighbours.begin(), out.neighbours.end());
      offset += out.tets.size();
    }
    if (claims) ctx.checked.tet_neighbours = std::move(neighbours);
    for (const Quality& q : quality)
      taken.worst_cos = std::max(taken.worst_cos, q.worst_cos), taken.below += q.below;
    return taken;
  }

  // One part's tets into `to` (mesh ids by `id`), on threads in fixed chunks. The corners are
  // read from TetGen's own points (its input's, then the new ones): the same values as the
  // mesh's, but compact (the envelope's lie one per column in the mesh's). TetGen lists its tets
  // in no spatial order, so each tet's corners are misses; fetched 16 tets ahead they overlap.
  std::vector<Quality> convert_part(const std::vector<Vec3>& in_points, TetgenOutput& out,
                                    const std::vector<int>& id, bool claims, size_t offset,
                                    std::array<int, 4>* to) const {
    const int n_in = static_cast<int>(in_points.size());
    auto corner = [&](int v) -> const Vec3& {
      return v < n_in ? in_points[v] : out.new_points[v - n_in];
    };
    constexpr size_t chunk = 1 << 15, lead = 16;
    const double bound_cos = std::cos(angle_ * M_PI / 180);
    const size_t m = out.tets.size();
    std::vector<Quality> part(range_count(m, chunk));
    parallel_ranges(m, chunk, [&](size_t c, size_t b, size_t e) {
      Quality q;
      for (size_t i = b; i < e; ++i) {
        if (i + lead < e)
          for (int v : out.tets[i + lead]) __builtin_prefetch(&corner(v));
        auto t = out.tets[i];
        const bool flip = orient3d(corner(t[0]), corner(t[1]), corner(t[2]), corner(t[3])) < 0;
        if (flip) std::swap(t[2], t[3]);
        if (claims) {
          auto& nb = out.neighbours[i];
          for (int& j : nb) j = j < 0 ? -1 : j + static_cast<int>(offset);
          if (flip) std::swap(nb[2], nb[3]);  // neighbours by corner
        }
        to[i] = {id[t[0]], id[t[1]], id[t[2]], id[t[3]]};
        const double cos_d =
            smallest_dihedral_cos(corner(t[0]), corner(t[1]), corner(t[2]), corner(t[3]));
        q.worst_cos = std::max(q.worst_cos, cos_d);
        q.below += cos_d > bound_cos;
      }
      part[c] = q;
    });
    return part;
  }

  // TetGen's input: the envelope then the farfield box, points numbered in order of first use;
  // `global` (if given) gets each input point's mesh id, the farfield's counted from the end of
  // the mesh's points. Targets: the mean length of the incident envelope edges (Sec. II-F),
  // scaled, and the farfield's own (its edge length). TetGen interpolates them over the region,
  // so the box's target sets most of the count, and TetGen's time is least near the box's own
  // edge length (coarser targets abort more of its splits: a point within half a target of a
  // vertex, or encroaching a facet -Y keeps). Left out, for quality: seeding the region with a
  // graded cloud of our own points (faster, but several times more tets below 15 deg), and a
  // background sizing mesh (-m with .b.*: far more tets for the same targets). A few sparse
  // boxes of points, the sizing shells, do help (on by default: sizing_shells.cpp).
  TetgenInput input(const Context& ctx, std::vector<int>* global, std::vector<Vec3>* shells,
                    FillLayout* layout, double* estimate = nullptr) const {
    const VolumeMesh& M = ctx.mesh;
    const FarfieldBox& F = ctx.farfield;
    const int first = static_cast<int>(M.points.size());
    TetgenInput in;
    std::vector<int> local(M.points.size(), -1), box(F.points.size(), -1);
    auto use = [&](std::vector<int>& ids, int v, const Vec3& x, int mesh_id) {
      if (ids[v] < 0) {
        ids[v] = static_cast<int>(in.points.size());
        in.points.push_back(x);
        if (global) global->push_back(mesh_id);
      }
      return ids[v];
    };
    for (const auto& t : ctx.envelope) {
      std::array<int, 3> l;
      for (int k = 0; k < 3; ++k) l[k] = use(local, t[k], M.points[t[k]], t[k]);
      in.triangles.push_back(l);
    }
    std::vector<double> sum(in.points.size(), 0.0);
    std::vector<int> count(in.points.size(), 0);
    double shortest = std::numeric_limits<double>::infinity();
    for (const auto& t : in.triangles)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        const double l = (in.points[a] - in.points[b]).norm();
        sum[a] += l, sum[b] += l;
        count[a]++, count[b]++;
        shortest = std::min(shortest, l);
      }
    for (size_t v = 0; v < sum.size(); ++v) in.target.push_back(size_scale_ * sum[v] / count[v]);
    const size_t n_envelope = in.target.size();
    Box envelope = Box::empty(), far = Box::empty();
    for (const Vec3& p : in.points) envelope.extend(p);
    for (const Vec3& p : F.points) far.extend(p);
    inside_the_box(envelope, F.inner);
    for (const auto& t : F.triangles) {
      std::array<int, 3> l;
      for (int k = 0; k < 3; ++k) l[k] = use(box, t[k], F.points[t[k]], first + t[k]);
      in.triangles.push_back(l);
    }
    in.target.resize(in.points.size(), F.target);
    layout->envelope_points = n_envelope;
    layout->envelope_triangles = ctx.envelope.size();
    layout->cut.clear();
    const double spacing = *std::max_element(in.target.begin(), in.target.begin() + n_envelope);
    const Box wall{ctx.bbox_lo, ctx.bbox_hi};
    const std::vector<ShellBox> boxes =
        grading_ > 0 ? shell_boxes(wall, spacing, envelope, F.inner, F.target, grading_)
                     : std::vector<ShellBox>{};
    const std::vector<SizingRegion> regions = place_regions(
        regions_, std::vector<Vec3>(in.points.begin(), in.points.begin() + n_envelope));
    const double region_tets = estimate_region_tets(regions, far, grading_);
    const double tets = region_tets + estimate_fill_tets(in, layout->envelope_triangles, envelope,
                                                         spacing, boxes, far, F.target, grading_);
    refuse_oversized_fill(tets, F.target, grading_, region_tets);
    if (estimate) *estimate = tets;
    std::unique_ptr<EnvelopeClearance> clearance;
    if (!regions.empty())
      clearance = std::make_unique<EnvelopeClearance>(
          in.points, in.target,
          std::vector<std::array<int, 3>>(in.triangles.begin(),
                                          in.triangles.begin() + layout->envelope_triangles),
          grading_ > 0 ? grading_ : ungraded_fill_grading);
    // Free points after the box's, numbered so in the mesh too (run appends them there).
    FreePoints S = free_points(boxes, regions, clearance.get(),
                               FreePointFrame{wall, F.inner, spacing, F.target, grading_});
    if (ctx.symmetry.active()) to_the_half(ctx.symmetry, S);
    layout->unrefinable =
        unrefinable_share(in.points, in.triangles, layout->envelope_triangles, ratio_);
    // Seeded where too slender: the inner part of a cut fill, or the whole where no shell fits
    // (the region's outer reach then where the shells would stop, 2 L inside the farfield).
    layout->seeds = 0;
    layout->seeded_whole = false;
    if (regions.empty() && !ctx.symmetry.active() && layout->unrefinable > seed_share) {
      if (S.cut) {
        layout->seeds = seed_inner_part(in, layout->envelope_triangles, wall, envelope,
                                        (wall.lo - boxes[0].lo).maxCoeff(), spacing, F.target, S);
      } else if (S.points.empty()) {
        const double reach =
            std::min((wall.lo - F.inner.lo).minCoeff(), (F.inner.hi - wall.hi).minCoeff()) -
            2 * F.target;
        layout->seeds = seed_inner_part(in, layout->envelope_triangles, wall, envelope, reach,
                                        spacing, F.target, S);
        layout->seeded_whole = layout->seeds > 0;
      }
    }
    if (S.cut) {
      const Vec3& p = S.points[0];
      layout->cut_distance = (wall.lo - p).cwiseMax(p - wall.hi).maxCoeff();
    }
    if (global)
      for (size_t k = 0; k < S.points.size(); ++k)
        global->push_back(first + static_cast<int>(F.points.size() + k));
    const int cut = static_cast<int>(in.points.size());
    layout->cut_first = cut, layout->cut_end = cut + S.cut, layout->inner_end = cut + S.inner;
    for (const auto& f : S.cut_faces) layout->cut.push_back({cut + f[0], cut + f[1], cut + f[2]});
    layout->inside = 0.5 * (ctx.bbox_lo + ctx.bbox_hi);
    layout->uncut = S.uncut;
    layout->region_points = S.region_points;
    in.points.insert(in.points.end(), S.points.begin(), S.points.end());
    in.target.insert(in.target.end(), S.target.begin(), S.target.end());
    if (ctx.symmetry.active()) {
      const PlaneFacet plane = plane_facet(ctx.symmetry, in, layout->envelope_triangles, F.target,
                                           grading_ > 0 ? grading_ : ungraded_fill_grading);
      in.plane_segments = plane.segments;
      in.plane_outline = plane.outline;
      for (size_t k = 0; k < plane.points.size(); ++k) {
        in.plane_points.push_back(static_cast<int>(in.points.size() + k));
        if (global)
          global->push_back(first + static_cast<int>(F.points.size() + S.points.size() + k));
      }
      in.points.insert(in.points.end(), plane.points.begin(), plane.points.end());
      in.target.insert(in.target.end(), plane.target.begin(), plane.target.end());
      S.points.insert(S.points.end(), plane.points.begin(), plane.points.end());
      in.plane_holes = footprint_points(ctx.mesh, symmetry_tag(ctx.mesh));
    }
    if (shells) *shells = std::move(S.points);
    in.holes = ctx.holes;
    char sw[64];
    std::snprintf(sw, sizeof sw, "pYq%.4g/%.4gm", ratio_, angle_);
    std::string tolerance;
    if (const double T = merge_tolerance(shortest, (far.hi - far.lo).norm()); T > 0) {
      char t[32];
      std::snprintf(t, sizeof t, "T%.3g", T);
      tolerance = t;
    }
    // Seeded points are tetrahedralized, not refined (slender_envelope.h).
    in.switches = (layout->seeded_whole ? "pY" : sw) + tolerance;
    layout->inner_switches = layout->seeds && !layout->seeded_whole ? "pY" + tolerance : "";
    return in;
  }
  // The seeds that went unrefined (slender_envelope.h): none where the parts failed and the
  // whole was filled again, refined, in one call.
  static size_t unrefined_seeds(const FillLayout& layout, size_t parts) {
    return layout.seeded_whole || parts > 1 ? layout.seeds : 0;
  }
  // The seeds of an envelope too slender to refine against (slender_envelope.h), out to `reach`
  // from the wall's box, put after the free points inside the cut (if any). Returns their number.
  size_t seed_inner_part(const TetgenInput& in, size_t envelope_triangles, const Box& wall,
                         const Box& envelope, double reach, double spacing, double L,
                         FreePoints& S) const {
    const double g = grading_ > 0 ? grading_ : ungraded_fill_grading;
    const EnvelopeClearance around(
        in.points, in.target,
        std::vector<std::array<int, 3>>(in.triangles.begin(),
                                        in.triangles.begin() + envelope_triangles),
        g);
    std::vector<Vec3> seeds;
    std::vector<double> targets;
    inner_seeds(wall, envelope, reach, spacing, g, L, around, seeds, targets);
    S.points.insert(S.points.begin() + static_cast<long>(S.inner), seeds.begin(), seeds.end());
    S.target.insert(S.target.begin() + static_cast<long>(S.inner), targets.begin(), targets.end());
    S.inner += seeds.size();
    return seeds.size();
  }
  // A half model's free points: those on its side and half their target clear of the plane (the
  // plane's facet has its own), in one call (the first shell is cut by the plane).
  static void to_the_half(const SymmetryPlane& P, FreePoints& S) {
    size_t n = 0;
    for (size_t k = 0; k < S.points.size(); ++k)
      if (P.height(S.points[k]) >= 0.5 * S.target[k])
        S.points[n] = S.points[k], S.target[n++] = S.target[k];
    S.points.resize(n), S.target.resize(n);
    S.cut = 0, S.inner = 0, S.cut_faces.clear();
    S.uncut = "a half model: the symmetry plane cuts the first shell";
  }
  // Layers taller than the box's distance from the wall reach through the farfield; TetGen would
  // call that a self-intersecting boundary, so name its cause.
  static void inside_the_box(const Box& envelope, const Box& far) {
    if ((envelope.lo.array() > far.lo.array()).all() &&
        (envelope.hi.array() < far.hi.array()).all())
      return;
    throw GeometryError("the layer envelope, " + to_string(envelope.lo) + " to " +
                        to_string(envelope.hi) + ", reaches the farfield box, " +
                        to_string(far.lo) + " to " + to_string(far.hi) +
                        ": raise farfield.D or lower layers.H");
  }
  // The fill's TetGen calls (fill_parts.h): a half model's plane facet is one call's, so it is
  // cut at most at the first shell.
  FillParts parts(const Context& ctx, const TetgenInput& in, const FillLayout& layout) const {
    const FarfieldBox& F = ctx.farfield;
    FillFrame frame;
    frame.wall = Box{ctx.bbox_lo, ctx.bbox_hi};
    frame.farfield = Box::empty();
    for (const Vec3& p : F.points) frame.farfield.extend(p);
    frame.spacing =
        *std::max_element(in.target.begin(), in.target.begin() + layout.envelope_points);
    frame.grading = grading_, frame.L = F.target;
    return fill_parts(in, layout, split_ ? parts_ : 1, true, !ctx.symmetry.active(), frame);
  }
  static bool same(const TetgenInput& a, const TetgenInput& b) {
    return a.points == b.points && a.target == b.target && a.triangles == b.triangles &&
           a.holes == b.holes && a.switches == b.switches;
  }

  double ratio_, angle_, size_scale_, grading_;
  bool split_;
  int parts_;
  std::string save_input_, save_where_;
  std::vector<std::unique_ptr<TetgenJob>> jobs_;  // TetGen started ahead, on ahead_cut_'s parts
  TetgenInput ahead_input_;                       // the fill's input then
  FillParts ahead_cut_;
  std::vector<RegionSpec> regions_;
};

}  // namespace

PRISMESH_STAGE(
    TetgenFill, "tetgen_fill",
    "TetGen -pYqm between the envelope and the farfield (boundary kept; sizes from the envelope, "
    "the sizing shells and L), in workers started as soon as both exist (Sec. II-F)");

}  // namespace prismesh
