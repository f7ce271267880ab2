// prismesh — closed triangulated surfaces of revolution about the x axis, ring by ring, for the
// test bodies (sphere, ellipsoid, torus, capsule, flat-ended cylinder, hemisphere-cylinder).
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "core/vec.h"

namespace prismesh {

struct Triangulation {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> tris;
};

// One smooth piece of the meridian: t in [0,1] -> (x, rho >= 0). Pieces meet at corners, which
// stay sample points (so sharp rims of the profile are exact edges of the surface).
using ProfilePiece = std::function<Eigen::Vector2d(double)>;

// Spacing at a meridian point (x, rho): the target edge length there.
using Spacing = std::function<double(double x, double rho)>;

// About how many triangles revolve() makes of the profile (rings of 2 pi rho / h points, one a
// spacing apart along it), counted on a coarse pre-sampling before any point is made.
double revolved_triangles(const std::vector<ProfilePiece>& pieces, const Spacing& h);

// Revolves the profile. `closed` joins the last sample to the first (torus); otherwise both
// ends must lie on the axis (rho = 0) and become poles. Wound outward. `half`: only the half
// y >= 0 (not closed), open on the plane y = 0, each ring's two ends exactly on it (a half model).
Triangulation revolve(const std::vector<ProfilePiece>& pieces, const Spacing& h, bool closed,
                      bool half = false);

}  // namespace prismesh
