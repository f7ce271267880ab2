// prismesh — stage blends: the blend elements between multiple normals (paper Sec. II-B..D,
// ALGORITHM.md Sec. 4). Each blended edge's stack is emitted by the template of its single-curve
// end (cusp procedure) or, with fans at both ends, by the convex-convex ridge template; each
// node with 3+ groups emits its own cavity.
#include "core/layers/emit_blends.h"
#include "core/stage.h"

namespace prismesh {
namespace {

class Blends : public Stage {
 public:
  explicit Blends(Params&) {}
  std::vector<std::string> needs() const override { return {"layers"}; }
  std::vector<std::string> provides() const override { return {"blends"}; }

  void run(Context& ctx) override {
    BlendCounts n = emit_blends(ctx);
    ctx.report["blends"]["edges"] = Json(n.edges);
    ctx.report["blends"]["corners"] = Json(n.corners);
    ctx.report["blends"]["cells"] = Json(n.cells);
    ctx.out() << "      " << n.cells << " blend cells on " << n.edges << " edges and " << n.corners
              << " corners\n";
  }
};

}  // namespace

PRISMESH_STAGE(Blends, "blends",
               "ridge stacks (prism + hexes), cusp stacks and corner caps, by the templates of the "
               "node classes (Sec. II-B..D)");

}  // namespace prismesh
