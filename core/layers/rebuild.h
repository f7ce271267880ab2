// prismesh — rebuilding the layer mesh after curve heights or directions changed (the mending
// rounds of core/layers/mend.h), and grading of per-node height scales.
#pragma once
#include <string>
#include <vector>

#include "core/context.h"
#include "core/params.h"

namespace prismesh {

// Points and wall prisms again from the current curve scales, and the blends and the outer split
// where the pipeline has built them (ctx.has "blends", "envelope"): a rebuild makes what the
// stages made, no more.
void rebuild_layers(Context& ctx);
// Per-node height scale: the smallest scale of the node's curves.
std::vector<double> node_scales(const Context& ctx);
// Limits scale growth to `grade` per neighbour step (breadth-first from the reduced nodes) and
// gives every curve its node's scale.
void apply_scales(Context& ctx, std::vector<double>& s, double grade);
// Local height reduction (ALGORITHM.md Sec. 6, 9): the parameters shared by the stages that use it.
// grade 0.5, not 0.25: a quarter step spread each reduction over four rings of nodes, the most
// area real CAD lost, for no better cells by checkMesh (bench/RESULTS.md, 2026-12-20).
struct Reduction {
  double factor = 0.7, grade = 0.5, min_scale = 0.02;
  int rounds = 60;
  // Reads factor, grade, min_scale, rounds; `what` says which nodes are scaled.
  static Reduction read(Params& p, const std::string& what);
};
// The wall node under each layer point (-1 for Steiner points).
std::vector<int> point_bases(const Context& ctx);

}  // namespace prismesh
