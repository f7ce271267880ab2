// prismesh — White's flat-plate y+.
#include "core/yplus.h"

#include <cmath>

namespace prismesh {

double skin_friction(double re) { return 0.026 * std::pow(re, -1.0 / 7); }

double yplus_height(double yplus, double re, double length) {
  return yplus * length / (re * std::sqrt(skin_friction(re) / 2));
}

double yplus_of(double h, double re, double length) {
  return h * re * std::sqrt(skin_friction(re) / 2) / length;
}

}  // namespace prismesh
