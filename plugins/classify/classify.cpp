// prismesh — stage classify: convex/concave ridges and the node classes of Table 1.
#include "core/stage.h"
#include "plugins/classify/classify_surface.h"

namespace prismesh {
namespace {

class Classify : public Stage {
 public:
  explicit Classify(Params& p) {
    opt_.ridge_angle_deg =
        p.number("ridge_angle", opt_.ridge_angle_deg, "convex ridge above this turn (degrees)",
                 Range{0, 180, true, true});
    opt_.concave_angle_deg =
        p.number("concave_angle", opt_.concave_angle_deg, "concave ridge from this turn (degrees)",
                 Range{0, 180, true, true});
  }
  std::vector<std::string> needs() const override { return {"surface"}; }
  std::vector<std::string> provides() const override { return {"classification"}; }

  void run(Context& ctx) override {
    ClassifySummary s = classify_surface(ctx.surface, opt_);
    Json& r = ctx.report["classification"];
    r["ridge_angle_deg"] = Json(opt_.ridge_angle_deg);
    r["convex_ridges"] = Json(s.convex_ridges);
    r["concave_ridges"] = Json(s.concave_ridges);
    Json& n = r["node_classes"];
    n = Json::object();
    ctx.out() << "      " << s.convex_ridges << " convex, " << s.concave_ridges
              << " concave ridge edges;";
    for (int c = 0; c < node_class_count; ++c) {
      n[name(static_cast<NodeClass>(c))] = Json(s.nodes[c]);
      if (s.nodes[c] && c) ctx.out() << " " << name(static_cast<NodeClass>(c)) << " " << s.nodes[c];
    }
    ctx.out() << "\n";
  }

 private:
  ClassifyOptions opt_;
};

}  // namespace

PRISMESH_STAGE(Classify, "classify",
               "convex and concave ridges, and the node classes of Table 1 with the non-Lipschitz "
               "saddle (Sec. II)");

}  // namespace prismesh
