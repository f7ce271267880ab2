// prismesh — the isotropy stop (issue 20): one layer count for the whole wall, the first at
// which a layer is as thick as the wall's median edge. The fill's tets at the envelope are about
// as large as the envelope's edges, which are the wall's (tetgen_fill.cpp's targets; paper Sec.
// II-F), so past that count the layers only stack cells flatter than the tets beside them.
#pragma once
#include "core/surface_mesh.h"

namespace prismesh {

double median_edge_length(const SurfaceMesh& m);
// The least N with h1 r^(N - 1) >= edge (r > 1), at least 1 and at most 10000.
int isotropic_layers(double h1, double r, double edge);

}  // namespace prismesh
