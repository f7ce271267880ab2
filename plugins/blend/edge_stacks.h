// prismesh — the blend stacks along one edge (ALGORITHM.md Sec. 4, paper Sec. II-B, II-C):
//   ridge stack: fans at both ends; per fan segment a prism in layer 1 (the wall edge is its
//     collapsed side) and hexes in layers 2..N, conformal with the neighbouring edges' stacks;
//   cusp stack: one end has a single curve; per segment the five-vertex wedge of layer 1 is
//     split by a Steiner point near the midpoint of its fan edge into 2 tets + 2 pyramids
//     (Fig. 8), with prisms in layers 2..N.
#pragma once
#include "plugins/blend/builder.h"

namespace prismesh {

void ridge_stack(BlendBuilder& b, EH e);
void cusp_stack(BlendBuilder& b, EH e);

}  // namespace prismesh
