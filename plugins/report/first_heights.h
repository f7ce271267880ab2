// prismesh — the first layer's heights as built: per growth curve with points, the distance of
// its first point from its wall node (the first point off the wall, where vertex-centred solvers
// evaluate y+; core/yplus.h's h1 is that distance). Curves reduced by scale or stretched at concave
// nodes differ from h1; with the flow known (layers.reynolds), the y+ each height gives by the
// same correlation.
#pragma once
#include "core/context.h"

namespace prismesh {

struct FirstHeights {
  long curves = 0;
  double min = 0, max = 0, mean = 0;
};
FirstHeights first_heights(const Context& ctx);

}  // namespace prismesh
