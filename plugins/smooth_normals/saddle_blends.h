// prismesh — smoothing of the blend normals around non-Lipschitz (saddle) nodes (paper Sec.
// II-D-3, Fig. 13): the group directions on the two convex ridges through a saddle vary sharply
// there, which twists the blends. Along those ridges each side's direction is averaged with the
// same side's directions at the neighbouring ridge nodes, visibility kept; the normals of the
// other faces are left alone.
#pragma once
#include "core/context.h"

namespace prismesh {

struct SaddleSmoothing {
  long curves = 0, moves = 0;
};

// Smooths the group directions of the ridge nodes within `rings` convex-ridge steps of a node
// whose template smooths its ridges (BlendTemplate::smooths_ridges: the saddle's).
SaddleSmoothing smooth_saddle_blends(Context& ctx, int rings, int iterations, double margin);

}  // namespace prismesh
