// prismesh — the layers stage's y+ keys (core/yplus.h has the correlation): yplus with
// reynolds, or with velocity, density and viscosity.
#pragma once
#include <optional>
#include <string>

#include "core/params.h"
#include "core/yplus.h"

namespace prismesh {

// The layers stage's y+ keys: yplus with reynolds, or with velocity, density and viscosity
// (Re = density velocity length / viscosity). Reading them checks the combination (h1 and yplus
// together are refused, naming where each was given).
struct YplusRequest {
  std::optional<double> yplus, reynolds, velocity, density, viscosity;
  // Declares and reads the keys; `h1_given` says whether layers.h1 was set.
  static YplusRequest read(Params& p, bool h1_given);
  bool given() const { return yplus.has_value(); }
  // Re per reference length `length` (the flow values are in the surface's units).
  double re(double length) const;
  // What the output says about the first height, e.g. "h1 from y+ = 1 at Re = 3e+06 (White's
  // Cf = 0.026 Re^-1/7 = 0.00309)".
  std::string derived(double length) const;
};

}  // namespace prismesh
