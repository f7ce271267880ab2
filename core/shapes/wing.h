// prismesh — a straight wing of a symmetric NACA four-digit section with a sharp trailing edge:
// its span along y from the root at y = 0, flat tip caps (convex ridges round them), or open at
// the root (a half model against the symmetry plane y = 0).
#pragma once
#include "core/shapes/revolution.h"

namespace prismesh {

// `thickness` as a fraction of the chord (0.12: NACA 0012, its trailing edge closed);
// `chord_points` segments per side along the chord, packed to both edges (cosine spacing); span
// stations `spacing` apart. Wound outward.
Triangulation naca_wing(double chord, double span, double thickness, int chord_points,
                        double spacing, bool half);

}  // namespace prismesh
