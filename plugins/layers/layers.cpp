// prismesh — stage layers: the growth law; the fans across blended edges and the curves of
// corner cavities (by the blend templates); points along every growth curve; N prisms on every
// wall triangle (ALGORITHM.md Sec. 3-4, paper Fig. 4 lines 16-17).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "core/geometry/intersect.h"
#include "core/layers/fans.h"
#include "core/layers/layer_mesh.h"
#include "core/stage.h"
#include "plugins/layers/first_height.h"
#include "plugins/layers/growth_params.h"
#include "plugins/layers/isotropic_stop.h"
#include "plugins/layers/yplus.h"

namespace prismesh {
namespace {

class Layers : public Stage {
 public:
  explicit Layers(Params& p) {
    q_.h1 = p.number_or_auto("h1", "first layer height; auto = 1e-4 reference length",
                             Range::positive());
    q_.r =
        p.number_or_auto("r", "growth ratio; auto = 1.2 (or solved)", Range{0, 100, true, false});
    q_.n = p.integer_or_auto("N", "number of layers; auto = from H", Range{1, 10000});
    q_.H = p.number_or_auto("H", "total layer height; auto = 0.01 reference length",
                            Range::positive());
    y_ = YplusRequest::read(p, q_.h1.has_value());
    if (y_.given() && q_.r && q_.n && q_.H)
      p.fail("yplus", "sets h1, so at most two of r, N and H may be given");
    isotropic_ = p.choice("stop", "height", {"height", "isotropic"},
                          "where the layers end: height (at H, or after N) or isotropic (N where "
                          "a layer is as thick as the wall's median edge, the fill's size there; "
                          "H follows)") == "isotropic";
    if (isotropic_ && (q_.n || q_.H))
      p.fail("stop", "isotropic sets N and H from the wall: give neither");
    if (isotropic_ && q_.r && !(*q_.r > 1))
      p.fail("stop", "isotropic needs layers that grow: r above 1");
    keep_h1_ = p.choice("reduce", "ratio", {"ratio", "scale"},
                        "how a reduced curve's layers shrink: ratio keeps h1 (and y+) and lowers "
                        "the growth ratio; scale shrinks every layer alike (the paper)") == "ratio";
    fan_aspect_ = p.number("fan_aspect", 800,
                           "OpenFOAM's aspect ratio a first-layer cell may reach: caps fan "
                           "sizes, and raises an auto h1 on long wall edges (checkMesh: 1000)",
                           Range{1, 1e9});
    stretch_ = p.number("stretch", 2,
                        "most a concave node's curve is lengthened so its layers keep their "
                        "heights from the wall (1: heights along the curve, the paper)",
                        Range::between(1, 10));
  }
  std::vector<std::string> needs() const override { return {"normals"}; }
  std::vector<std::string> provides() const override { return {"layers"}; }

  void run(Context& ctx) override {
    GrowthRequest q = q_;
    if (y_.given())
      q.h1 = yplus_height(*y_.yplus, y_.re(ctx.reference_length), ctx.reference_length);
    const double floor = q.h1 ? 0 : aspect_first_height(ctx.surface, ctx.curves, fan_aspect_);
    ResolvedGrowth g = resolve_growth(q, ctx.reference_length, floor);
    if (isotropic_) g = isotropic_growth(ctx, q, g);
    if (y_.given())
      g.derived = y_.derived(ctx.reference_length) + (g.derived.empty() ? "" : "; " + g.derived);
    ctx.law = g.law;
    ctx.law.keep_h1 = keep_h1_;
    const GrowthLaw& law = ctx.law;
    refuse_unresolved(law.h1, ctx.bbox_lo.cwiseAbs().cwiseMax(ctx.bbox_hi.cwiseAbs()).maxCoeff());
    refuse_beyond_farfield(ctx, law);
    {
      char buf[256];
      std::snprintf(buf, sizeof buf, "h1 = %.6g, r = %.6g, N = %d, H = %.6g", law.h1, law.r, law.n,
                    law.total());
      ctx.out() << "      growth: " << buf << (g.derived.empty() ? "" : " (" + g.derived + ")")
                << "\n";
    }
    SurfaceMesh& m = ctx.surface;
    GrowthCurves& C = ctx.curves;
    FanSummary fans = build_fans(ctx, law.total(), law.height(1), fan_aspect_);
    auto set = OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(m, prop::normal_set);
    auto cls = OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(m, prop::node_class);
    for (auto v : m.vertices())
      if (set[v].curves.size() >= 3) ctx.templates.of(cls[v])->cavity_curves(ctx, v);
    refuse_oversize(m, C, law);
    C.max_stretch = stretch_;
    place_points(ctx);
    face_prisms(ctx);
    Json& r = ctx.report["layers"];
    r["h1"] = Json(law.h1);
    r["r"] = Json(law.r);
    r["N"] = Json(law.n);
    r["H"] = Json(law.total());
    r["derived"] = g.derived;
    if (y_.given()) {
      r["yplus"] = Json(*y_.yplus);
      r["reynolds"] = Json(y_.re(ctx.reference_length));
      r["skin_friction"] =
          Json(skin_friction(y_.re(ctx.reference_length)));  // White's, core/yplus.h
    }
    r["coverage"] = Json(1.0);
    Json& fj = r["fans"];
    fj["blended_edges"] = Json(fans.blended_edges);
    fj["chains"] = Json(fans.chains);
    fj["chains_capped_for_aspect"] = Json(fans.capped_chains);
    fj["fan_curves"] = Json(fans.fan_curves);
    Json& seg = fj["chains_by_segments"];
    seg = Json::object();
    for (const auto& [k, n] : fans.chains_by_segments) seg[std::to_string(k)] = Json(n);
    ctx.out() << "      " << ctx.mesh.prisms.size() << " prisms, " << C.size() << " curves, "
              << ctx.mesh.points.size() << " vertices; " << fans.blended_edges
              << " blended edges in " << fans.chains << " chains, " << fans.fan_curves
              << " fan curves\n";
  }

 private:
  // The isotropy stop: h1 as resolved (given, from y+, or auto), r as given or 1.2, N the first
  // count whose last layer reaches the wall's median edge; H follows.
  static ResolvedGrowth isotropic_growth(const Context& ctx, GrowthRequest q,
                                         const ResolvedGrowth& first) {
    const double edge = median_edge_length(ctx.surface);
    q.h1 = first.law.h1;
    q.r = q.r.value_or(1.2);
    q.n = isotropic_layers(*q.h1, *q.r, edge);
    q.H.reset();
    ResolvedGrowth g = resolve_growth(q, ctx.reference_length, 0);
    std::ostringstream d;
    d.precision(4);
    const std::string h1_part = first.derived.substr(0, first.derived.find(';'));
    if (h1_part.rfind("h1", 0) == 0) d << h1_part << "; ";
    d << "N where a layer reaches the wall's median edge " << edge << " (isotropic stop)";
    g.derived = d.str();
    return g;
  }
  // A first height below one ulp of the wall's coordinates rounds the first layer onto the wall:
  // no collision repair can mend that (at 1e-300 it tried for minutes on 27M flat cells).
  static void refuse_unresolved(double h1, double largest_coordinate) {
    const double ulp = std::numeric_limits<double>::epsilon() * largest_coordinate;
    if (h1 >= ulp) return;
    std::ostringstream e;
    e << "h1 = " << h1 << " is below double precision at the wall's coordinates (up to "
      << largest_coordinate << ", resolved to " << ulp << "): raise h1";
    throw InputError("layers", e.str());
  }
  // Layers taller than the farfield box's distance from the wall cannot fit (tetgen_fill names
  // any envelope through the box too, after the normals have bent): said here, before N layers are
  // built out to it, naming the growth law (N with r = 1.2 gives H = 6e36 at N = 500).
  static void refuse_beyond_farfield(const Context& ctx, const GrowthLaw& law) {
    if (ctx.farfield.points.empty()) return;
    const Box& far = ctx.farfield.inner;
    const double room =
        std::min((ctx.bbox_lo - far.lo).minCoeff(), (far.hi - ctx.bbox_hi).minCoeff());
    if (law.total() < room) return;
    std::ostringstream e;
    e << "h1 = " << law.h1 << ", r = " << law.r << ", N = " << law.n
      << " give a total height H = " << law.total() << ", beyond the farfield box " << room
      << " from the wall: lower the layers' height (h1, r, N or H) or raise farfield.D";
    throw InputError("layers", e.str());
  }
  // Mesh ids are 32-bit (UGRID's integers too), and the layer cells alone take at least 64 bytes
  // each (bench/RESULTS.md): refused here, not by a wrapped id or the OOM killer.
  static void refuse_oversize(const SurfaceMesh& m, const GrowthCurves& C, const GrowthLaw& law) {
    const double points = m.n_vertices() + static_cast<double>(C.size()) * law.n;
    const double prisms = static_cast<double>(m.n_faces()) * law.n;
    const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
    std::ostringstream e;
    e << std::fixed << std::setprecision(0) << "N = " << law.n << " layers on " << m.n_faces()
      << " wall triangles make " << prisms << " prisms and " << points << " points, ";
    if (std::max(points, prisms) > std::numeric_limits<int>::max())
      e << "more than a mesh's 32-bit ids number";
    else if (memory > 0 && 64 * prisms > memory)
      e << std::setprecision(1) << "at least " << 64 * prisms / 1e9
        << " GB, more than this machine's " << memory / 1e9 << " GB";
    else
      return;
    throw InputError("layers", e.str() + ": lower N or give a coarser wall");
  }

  GrowthRequest q_;
  YplusRequest y_;
  bool isotropic_ = false;
  double fan_aspect_;
  double stretch_;
  bool keep_h1_;
};

}  // namespace

PRISMESH_STAGE(Layers, "layers",
               "the growth law; fans across blended edges (one size per ridge chain) and corner "
               "cavity curves; points, and N prisms on every wall triangle (Sec. II-B..D)");

}  // namespace prismesh
