// prismesh — the first layer height for a target y+ (issue 20): h1 = y+ nu / u_tau at the wall
// of a turbulent flat plate of the reference length, u_tau = U sqrt(Cf / 2), with White's
// skin-friction correlation Cf = 0.026 Re^(-1/7) (F. M. White, Fluid Mechanics; the one the
// common y+ calculators use). In reference lengths: h1 / L = y+ / (Re sqrt(Cf / 2)), Re = U L / nu.
// y+ is taken at the first layer's top (the first point off the wall, where vertex-centred
// solvers such as SU2 and FUN3D evaluate it). Shared by the layers stage (h1 from y+) and the
// report (y+ from the heights built).
#pragma once

namespace prismesh {

// White's turbulent flat-plate skin-friction coefficient at Reynolds number re.
double skin_friction(double re);
// The first height, in the units of `length`, the reference length of re, for y+ at re.
double yplus_height(double yplus, double re, double length);
// The y+ of a first height h (the inverse of yplus_height).
double yplus_of(double h, double re, double length);

}  // namespace prismesh
