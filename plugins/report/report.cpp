// prismesh — stage report: Table-3-style counts (paper Sec. III), stage timings, layer coverage
// (coverage.h: by faces and by area, per patch) and node classes; a human summary on stderr
// and, if asked, JSON.
#include <array>
#include <cmath>
#include <cstdio>

#include "core/io/atomic_file.h"
#include "core/layers/halve.h"
#include "core/mesh_check.h"
#include "core/mesh_quality.h"
#include "core/stage.h"
#include "core/yplus.h"
#include "plugins/report/coverage.h"
#include "plugins/report/first_heights.h"

namespace prismesh {
namespace {

Json coverage_json(const Coverage& c) {
  Json j = Json::object();
  j["faces_full"] = Json(c.faces_full);
  j["area_full"] = Json(c.area_full);
  j["mean_height_ratio"] = Json(c.mean_ratio);
  j["min_height_ratio"] = Json(c.min_ratio);
  j["area_stopped"] = Json(c.area_stopped);
  j["area_true_gap"] = Json(c.area_gap);
  return j;
}

// Above this many cells `quality: auto` skips the quality pass: it takes about a second per
// million cells (bench/RESULTS.md), a large share of a run that size.
constexpr size_t auto_quality_cells = 2000000;

class Report : public Stage {
 public:
  explicit Report(Params& p) {
    json_ = p.text("json", "", "write the report as JSON to this file; --report sets it");
    print_ = p.flag("print", true, "print the summary on stderr");
    quality_ = p.choice("quality", "auto", {"auto", "true", "false"},
                        "OpenFOAM's aspect ratio, non-orthogonality and skewness of the filled "
                        "mesh (core/mesh_quality.h); auto: up to 2M cells, where the pass over "
                        "every face is a small part of the run");
    where_ = p.where("json");
  }
  // Needs only the wall: after classify and normals alone (pipelines/inspect.yaml) it reports
  // what they found; the counts and coverage need the layers.
  std::vector<std::string> needs() const override { return {"surface"}; }
  std::vector<Destination> writes() const override {
    if (json_.empty()) return {};
    return {{json_, where_, "report"}};
  }

  void run(Context& ctx) override {
    if (ctx.has.count("layers"))
      report_mesh(ctx);
    else if (print_)
      print_surface(ctx);
    if (!json_.empty()) {  // renamed into place with the mesh when the run is done
      AtomicFile& f = ctx.outputs.add(json_);
      ctx.report.write(f.stream());
      f.stream() << "\n";
    }
  }

 private:
  // No layers built: the wall, its ridges and node classes (the classify stage's counts).
  void print_surface(Context& ctx) const {
    auto& o = ctx.out();
    o << "prismesh report (no layers built)\n  wall: " << ctx.surface.n_faces() << " triangles, "
      << ctx.surface.n_vertices() << " nodes, " << ctx.patch_names.size() << " patch(es)\n";
    if (const Json* c = ctx.report.find("classification")) {
      o << "  ridges: " << c->find("convex_ridges")->number() << " convex, "
        << c->find("concave_ridges")->number() << " concave edges\n  node classes:";
      for (const auto& [k, v] : c->find("node_classes")->members())
        if (v.number() > 0) o << " " << k << " " << v.number();
      o << "\n";
    }
  }

  void report_mesh(Context& ctx) const {
    const VolumeMesh& M = ctx.mesh;
    long layer_tets = 0, inviscid = 0;
    for (const auto& i : M.info[static_cast<int>(CellType::tet)])
      (i.kind == CellKind::inviscid ? inviscid : layer_tets)++;
    Json& c = ctx.report["counts"];
    c["vertices"] = Json(static_cast<long>(M.points.size()));
    c["elements"] = Json(static_cast<long>(M.cell_count()));
    c["prisms"] = Json(static_cast<long>(M.prisms.size()));
    c["hexes"] = Json(static_cast<long>(M.hexes.size()));
    c["pyramids"] = Json(static_cast<long>(M.pyramids.size()));
    c["layer_tets"] = Json(layer_tets);
    c["inviscid_tets"] = Json(inviscid);
    c["wall_triangles"] = Json(static_cast<long>(wall_triangles(ctx).size()));
    report_cells(ctx);
    ctx.phase("wall coverage and true gaps");
    const Coverage wall = report_coverage(ctx);
    ctx.phase("first-layer heights");
    const std::string heights = report_first_heights(ctx);
    std::string quality;
    const bool want =
        quality_ == "true" || (quality_ == "auto" && M.cell_count() <= auto_quality_cells);
    if (quality_ == "auto" && !want)
      quality = "skipped above 2M cells (report.quality=true computes it, or prismesh check)";
    if (want && ctx.has.count("volume")) {
      const auto t0 = std::chrono::steady_clock::now();
      ctx.phase("cell quality (OpenFOAM's measures)");
      const MeshQuality mq = mesh_quality(M);
      ctx.report["quality"] = quality_json(mq);
      ctx.report["quality"]["seconds"] =
          Json(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      quality = quality_line(mq) + "\n  worst non-orthogonality: " + mq.worst_non_orthogonality +
                "; worst skewness: " + mq.worst_skewness +
                "\n  worst scaled Jacobian: " + mq.worst_scaled_jacobian;
    }
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.started).count();
    ctx.report["timings_s"]["total"] = Json(total);
    if (!print_) return;
    auto& o = ctx.out();
    char buf[256];
    o << "prismesh report\n";
    std::snprintf(buf, sizeof buf,
                  "  vertices %ld  elements %ld: prisms %ld  hexes %ld  pyramids %ld  "
                  "layer tets %ld  inviscid tets %ld\n",
                  static_cast<long>(M.points.size()), static_cast<long>(M.cell_count()),
                  static_cast<long>(M.prisms.size()), static_cast<long>(M.hexes.size()),
                  static_cast<long>(M.pyramids.size()), layer_tets, inviscid);
    o << buf;
    std::snprintf(buf, sizeof buf, "  reference length %.6g (%s)\n", ctx.reference_length,
                  ctx.reference_length_given ? "given" : "the largest bounding-box extent");
    o << buf;
    std::snprintf(buf, sizeof buf,
                  "  layers: N = %d, h1 = %.6g, r = %.6g, H = %.6g, coverage %.4f (area %.4f, "
                  "mean height %.4f, min %.4f, stopped %.4f; true gaps %.4f)\n",
                  ctx.law.n, ctx.law.h1, ctx.law.r, ctx.law.total(), wall.faces_full,
                  wall.area_full, wall.mean_ratio, wall.min_ratio, wall.area_stopped,
                  wall.area_gap);
    o << buf;
    if (!heights.empty()) o << "  " << heights << "\n";
    if (!quality.empty()) o << "  quality: " << quality << "\n";
    o << "  seconds:";
    for (const auto& [k, v] : ctx.report["timings_s"].members()) {
      if (k == "total") continue;
      std::snprintf(buf, sizeof buf, " %s %.3f", k.c_str(), v.number());
      o << buf;
    }
    std::snprintf(buf, sizeof buf, "  (total %.3f)\n", total);
    o << buf;
  }

  // The smallest scaled corner Jacobian of the boundary-layer cells by what made them (from the
  // check before the write, or the check's cell pass when nothing was written), and the cells
  // by what made them and by type (the blends a user sees in ParaView's `kind`).
  static void report_cells(Context& ctx) {
    const VolumeMesh& M = ctx.mesh;
    Json& q = ctx.report["layer_quality"];
    q = Json::object();
    const CheckResult quality = ctx.check ? *ctx.check : check_cells(M);
    for (int k = 0; k < 5; ++k)
      if (quality.min_scaled_jacobian_by_kind[k] <= 1.0)
        q[name(static_cast<CellKind>(k))] = Json(quality.min_scaled_jacobian_by_kind[k]);
    std::array<std::array<long, cell_type_count>, 6> kinds{};
    for (int t = 0; t < cell_type_count; ++t)
      for (const auto& i : M.info[t]) ++kinds[static_cast<int>(i.kind)][t];
    Json& by_kind = ctx.report["cells_by_kind"];
    by_kind = Json::object();
    for (int k = 0; k < 6; ++k) {
      Json entry = Json::object();
      long total = 0;
      for (int t = 0; t < cell_type_count; ++t) {
        if (kinds[k][t]) entry[name(static_cast<CellType>(t))] = Json(kinds[k][t]);
        total += kinds[k][t];
      }
      if (total) by_kind[name(static_cast<CellKind>(k))] = entry;
    }
  }

  // The first layer's heights as built (first_heights.h) and, with the flow known, the y+ they
  // give by the layers' correlation (core/yplus.h); returns the summary line.
  static std::string report_first_heights(Context& ctx) {
    const FirstHeights h = first_heights(ctx);
    if (!h.curves) return "";
    Json& layers = ctx.report["layers"];
    Json& f = layers["first_height"];
    f = Json::object();
    f["min"] = Json(h.min), f["max"] = Json(h.max), f["mean"] = Json(h.mean);
    char buf[200];
    std::snprintf(buf, sizeof buf, "first layer height %.4g to %.4g (mean %.4g)", h.min, h.max,
                  h.mean);
    std::string line = buf;
    const Json* re = layers.find("reynolds");
    if (!re) return line;
    const double per_length = yplus_of(1, re->number(), ctx.reference_length);
    Json& y = layers["yplus_estimate"];
    y = Json::object();
    y["min"] = Json(h.min * per_length), y["max"] = Json(h.max * per_length);
    y["mean"] = Json(h.mean * per_length);
    std::snprintf(buf, sizeof buf, "; y+ %.4g to %.4g (mean %.4g) at Re = %.4g", h.min * per_length,
                  h.max * per_length, h.mean * per_length, re->number());
    return line + buf;
  }

  // The wall's layer coverage (coverage.h), whole and per patch; returns the whole wall's.
  static Coverage report_coverage(Context& ctx) {
    const std::vector<Coverage> covered = layer_coverage(ctx);
    const Coverage& wall = covered.front();
    Json& layers = ctx.report["layers"];
    layers["coverage"] = Json(wall.faces_full);  // by faces, as always
    layers["area_coverage"] = Json(wall.area_full);
    layers["mean_height_ratio"] = Json(wall.mean_ratio);
    layers["min_height_ratio"] = Json(wall.min_ratio);
    layers["area_stopped"] = Json(wall.area_stopped);
    layers["area_true_gap"] = Json(wall.area_gap);
    Json& patches = layers["patches"];
    patches = Json::object();
    for (size_t k = 1; k < covered.size(); ++k)
      patches[covered[k].patch] = coverage_json(covered[k]);
    return wall;
  }

  std::string json_, where_;
  bool print_;
  std::string quality_;
};

}  // namespace

PRISMESH_STAGE(Report, "report",
               "Table-3 counts, cells by kind, layer quality, coverage by faces and area (full, "
               "stopped, true gaps) per patch, timings; stderr and JSON");

}  // namespace prismesh
