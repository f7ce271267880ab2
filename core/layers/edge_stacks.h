// prismesh — the blend stacks along one edge (ALGORITHM.md Sec. 4, paper Sec. II-B, II-C):
//   ridge stack: fans at both ends; per fan segment a prism in layer 1 (the wall edge is its
//     collapsed side) and hexes in layers 2..N, conformal with the neighbouring edges' stacks;
//   cusp stack: one end has a single curve; per segment the five-vertex wedge of layer 1
//     (Fig. 8) becomes 2 tets through the single-curve node, the two wall prisms beside the
//     edge split their side quad to match, and prisms fill layers 2..N. (The paper's 2 tets +
//     2 pyramids around a Steiner point cannot pass a corner test: the wedge's two quads meet
//     along both edges at the single-curve node, so it has no solid angle there.)
#pragma once
#include "core/layers/builder.h"

namespace prismesh {

void ridge_stack(BlendBuilder& b, EH e);
void cusp_stack(BlendBuilder& b, EH e);
// The cusp stack when one end has a single curve, else the ridge stack.
void edge_stack(BlendBuilder& b, EH e);

}  // namespace prismesh
