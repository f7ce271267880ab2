// prismesh — stage heights: every layer cell must be valid. Where one is not (layers thicker
// than the local geometry allows: sharp tips, concave corners, fronts folding), the total height
// of the curves of its nodes is reduced and graded into the neighbourhood, keeping N layers, and
// the layer mesh is rebuilt, until all cells are valid (ALGORITHM.md Sec. 6 local height
// reduction, Sec. 9). The collisions stage's rounds with invalid cells as the only faults and no
// smoothing; not in the default pipeline, where collisions does this among the rest.
#include <cstdio>

#include "core/layers/mend.h"
#include "core/stage.h"

namespace prismesh {
namespace {

class Heights : public Stage {
 public:
  explicit Heights(Params& p) { o_.reduction = Reduction::read(p, "the nodes of an invalid cell"); }
  std::vector<std::string> needs() const override { return {"envelope"}; }
  std::vector<std::string> provides() const override { return {"heights"}; }

  void run(Context& ctx) override {
    const MendResult m = mend_layers(ctx, o_, [&] { return find_invalid_cells(ctx); });
    Json& r = ctx.report["heights"];
    r["rounds"] = Json(m.rounds);
    r["nodes_scaled"] = Json(m.nodes_reduced);
    r["min_scale"] = Json(m.min_scale);
    r["nodes_stopped"] = Json(m.nodes_stopped);
    r["layers_removed"] = Json(m.layers_removed);
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%d reduction rounds; %ld nodes with reduced height (min scale %.3g)", m.rounds,
                  m.nodes_reduced, m.min_scale);
    ctx.out() << "      " << buf << "\n";
    if (m.nodes_stopped > 0) ctx.out() << "      " << stopped_summary(m) << "\n";
  }

 private:
  MendOptions o_;  // smooth_tries 0: reduction only
};

}  // namespace

PRISMESH_STAGE(Heights, "heights",
               "reduce and grade the local layer height until every layer cell is valid, N kept "
               "(not in the default pipeline: collisions does it)");

}  // namespace prismesh
