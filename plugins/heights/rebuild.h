// prismesh — rebuilding the layer mesh after curve heights changed (shared by the collisions and
// heights stages), and grading of per-node height scales.
#pragma once
#include <vector>

#include "core/context.h"

namespace prismesh {

// Points, wall prisms, blends and the outer split again, from the current curve scales.
void rebuild_layers(Context& ctx);
// Per-node height scale: the smallest scale of the node's curves.
std::vector<double> node_scales(const Context& ctx);
// Limits scale growth to `grade` per neighbour step (breadth-first from the reduced nodes) and
// gives every curve its node's scale.
void apply_scales(Context& ctx, std::vector<double>& s, double grade);
// The wall node under each layer point (-1 for Steiner points).
std::vector<int> point_bases(const Context& ctx);

}  // namespace prismesh
