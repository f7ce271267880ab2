// prismesh — the first layer height from a target y+ (issue 20): h1 = y+ nu / u_tau at the
// wall of a turbulent flat plate of the reference length, u_tau = U sqrt(Cf / 2), with White's
// skin-friction correlation Cf = 0.026 Re^(-1/7) (F. M. White, Fluid Mechanics; the one the
// common y+ calculators use). In reference lengths: h1 / L = y+ / (Re sqrt(Cf / 2)), Re = U L / nu.
// y+ is taken at the first layer's top (the first point off the wall, where vertex-centred
// solvers such as SU2 and FUN3D evaluate it).
#pragma once
#include <optional>
#include <string>

#include "core/params.h"

namespace prismesh {

// White's turbulent flat-plate skin-friction coefficient at Reynolds number re.
double skin_friction(double re);
// The first height, in the units of `chord` (the reference length of re), for y+ at re.
double yplus_height(double yplus, double re, double chord);

// The layers stage's y+ keys: yplus with reynolds, or with velocity, density and viscosity
// (Re = density velocity chord / viscosity). Reading them checks the combination (h1 and yplus
// together are refused, naming where each was given).
struct YplusRequest {
  std::optional<double> yplus, reynolds, velocity, density, viscosity;
  // Declares and reads the keys; `h1_given` says whether layers.h1 was set.
  static YplusRequest read(Params& p, bool h1_given);
  bool given() const { return yplus.has_value(); }
  // Re per reference length `chord` (the flow values are in the surface's units).
  double re(double chord) const;
  // What the output says about the first height, e.g. "h1 from y+ = 1 at Re = 3e+06 (White's
  // Cf = 0.026 Re^-1/7 = 0.00309)".
  std::string derived(double chord) const;
};

}  // namespace prismesh
