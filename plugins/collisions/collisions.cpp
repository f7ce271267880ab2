// prismesh — stage collisions: boundary layers that meet (bodies close together, thin walls,
// narrow gaps, deep concave corners; paper Sec. II-E, ALGORITHM.md Sec. 6). Each round finds the
// faults of the layer mesh (curves crossing elements of another part of the front, envelope
// folds, invalid cells; crossings.h) and mends them (folds smoothed, meeting fronts reduced;
// mend.h), so the stage ends with a valid layer mesh whose fronts stop `gap` outer layers apart,
// or fails naming the place.
#include <cstdio>

#include "core/layers/mend.h"
#include "core/stage.h"

namespace prismesh {
namespace {

class Collisions : public Stage {
 public:
  explicit Collisions(Params& p) {
    gap_ = p.number("gap", 1.0, "clearance kept beyond each curve, in outer-layer thicknesses",
                    Range::non_negative());
    o_.reduction = Reduction::read(p, "colliding curves");
    o_.smooth_tries = p.integer("smooth_tries", 3,
                                "smoothing rounds a node of a folding front gets before its "
                                "height is reduced instead (0: reduce only)",
                                Range{0, 100});
    o_.contiguous_rings =
        p.integer("contiguous_rings", o_.contiguous_rings,
                  "a fault is contiguous if its sides are within this many rings", Range{0, 100});
    o_.rings = p.integer("rings", o_.rings, "neighbour rings smoothed around a fold", Range{0, 20});
    o_.iterations = p.integer("iterations", o_.iterations,
                              "Laplacian iterations per smoothing round", Range{1, 1000});
    o_.visibility = p.number("visibility", o_.visibility,
                             "smallest dot product kept with every face", Range{0, 1, true, true});
  }
  std::vector<std::string> needs() const override { return {"envelope"}; }
  std::vector<std::string> provides() const override { return {"collisions"}; }

  void run(Context& ctx) override {
    const MendResult m = mend_layers(ctx, o_, [&] { return find_faults(ctx, gap_); });
    Json& r = ctx.report["collisions"];
    r["rounds"] = Json(m.rounds);
    r["crossing_curves_first_round"] = Json(m.crossings);
    r["envelope_folds_first_round"] = Json(m.folds);
    r["invalid_cells_first_round"] = Json(m.invalid);
    r["nodes_smoothed"] = Json(m.nodes_smoothed);
    r["smoothing_moves"] = Json(m.moves);
    r["nodes_reduced"] = Json(m.nodes_reduced);
    r["min_height_ratio"] = Json(m.min_scale);
    r["nodes_stopped"] = Json(m.nodes_stopped);
    r["layers_removed"] = Json(m.layers_removed);
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "%ld crossing curves, %ld envelope folds, %ld invalid cells; %d rounds; %ld "
                  "nodes smoothed, %ld reduced (min height ratio %.3g)",
                  m.crossings, m.folds, m.invalid, m.rounds, m.nodes_smoothed, m.nodes_reduced,
                  m.min_scale);
    ctx.out() << "      " << buf << "\n";
    if (m.nodes_stopped > 0) ctx.out() << "      " << stopped_summary(m) << "\n";
  }

 private:
  double gap_;
  MendOptions o_;
};

}  // namespace

PRISMESH_STAGE(Collisions, "collisions",
               "rounds of: crossing curves (alternating digital tree), envelope folds and invalid "
               "cells found; contiguous folds smoothed, meeting fronts lowered locally; a node "
               "still at fault at min_scale keeps fewer layers (Sec. II-E; ALGORITHM.md Sec. 9)");

}  // namespace prismesh
