// prismesh — named test bodies.
#include "core/shapes/shapes.h"

#include <cmath>

#include "core/errors.h"
#include "core/shapes/box_hole.h"

namespace prismesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

double get(const std::map<std::string, double>& p, const std::string& k, double def) {
  auto it = p.find(k);
  return it == p.end() ? def : it->second;
}

ProfilePiece arc(double xc, double rc, double radius_x, double radius_r, double a0, double a1) {
  return [=](double t) {
    double a = a0 + (a1 - a0) * t;
    return Eigen::Vector2d(xc + radius_x * std::cos(a), std::max(0.0, rc + radius_r * std::sin(a)));
  };
}

ProfilePiece line(double x0, double r0, double x1, double r1) {
  return [=](double t) { return Eigen::Vector2d(x0 + (x1 - x0) * t, r0 + (r1 - r0) * t); };
}

}  // namespace

std::string shape_help() {
  return "shapes (keys with defaults):\n"
         "  sphere     radius=0.5 spacing=0.05\n"
         "  ellipsoid  a=1.5 (semi-axis along x) b=0.5 spacing=0.05   (3:1:1 by default)\n"
         "  torus      R=1 r=0.3 spacing=0.05\n"
         "  capsule    radius=0.5 length=2 (cylinder part) spacing=0.05\n"
         "  cylinder   radius=0.5 length=2 spacing=0.05   (flat ends: sharp convex rims)\n"
         "  hemisphere_cylinder radius=0.5 length=10 spacing=0.05 nose=spacing growth=0\n"
         "             (nose at x=0, flat base; spacing min(spacing, nose + growth x))\n"
         "  two_spheres radius=0.5 gap=0.03 spacing=0.05   (two shells, gap between them on x)\n"
         "  tube radius=0.5 hole=0.1 length=1 spacing=0.05   (sharp-edged tube, hole radius)\n"
         "  box_hole size=1 hole=0.2 spacing=0.05   (cube with a square hole along z, hole "
         "width)\n";
}

Triangulation make_shape(const std::string& name, const std::map<std::string, double>& p) {
  const double h = get(p, "spacing", 0.05);
  if (!(h > 0)) throw InputError("spacing", "must be positive");
  for (const auto& [k, v] : p)
    if (!(v > 0) && k != "growth") throw InputError(k, "must be positive");
  Spacing uniform = [h](double, double) { return h; };
  if (name == "sphere") {
    double R = get(p, "radius", 0.5);
    return revolve({arc(0, 0, R, R, kPi, 0)}, uniform, false);
  }
  if (name == "ellipsoid") {
    double a = get(p, "a", 1.5), b = get(p, "b", 0.5);
    return revolve({arc(0, 0, a, b, kPi, 0)}, uniform, false);
  }
  if (name == "torus") {
    double R = get(p, "R", 1.0), r = get(p, "r", 0.3);
    if (r >= R) throw InputError("r", "must be smaller than R");
    return revolve({arc(0, R, r, r, -kPi / 2, 1.5 * kPi)}, uniform, true);
  }
  if (name == "capsule") {
    double R = get(p, "radius", 0.5), L = get(p, "length", 2.0);
    return revolve({arc(0, 0, R, R, kPi, kPi / 2), line(0, R, L, R), arc(L, 0, R, R, kPi / 2, 0)},
                   uniform, false);
  }
  if (name == "cylinder") {
    double R = get(p, "radius", 0.5), L = get(p, "length", 2.0);
    return revolve({line(0, 0, 0, R), line(0, R, L, R), line(L, R, L, 0)}, uniform, false);
  }
  if (name == "hemisphere_cylinder") {
    double R = get(p, "radius", 0.5), L = get(p, "length", 10.0);
    // Points packed toward the nose (paper Sec. III, Fig. 18): spacing grows from `nose` at
    // x = 0 by `growth` per unit length up to `spacing`.
    const double nose = get(p, "nose", h), growth = get(p, "growth", 0.0);
    Spacing packed = [=](double x, double) { return std::min(h, nose + growth * x); };
    return revolve({arc(R, 0, R, R, kPi, kPi / 2), line(R, R, R + L, R), line(R + L, R, R + L, 0)},
                   packed, false);
  }
  if (name == "two_spheres") {
    const double R = get(p, "radius", 0.5), gap = get(p, "gap", 0.03);
    Triangulation a = revolve({arc(0, 0, R, R, kPi, 0)}, uniform, false);
    Triangulation b = a;
    const int off = static_cast<int>(a.points.size());
    for (const auto& x : b.points) a.points.push_back(x + Vec3(2 * R + gap, 0, 0));
    for (const auto& t : b.tris) a.tris.push_back({t[0] + off, t[1] + off, t[2] + off});
    return a;
  }
  if (name == "tube") {
    const double R = get(p, "radius", 0.5), r = get(p, "hole", 0.1), L = get(p, "length", 1.0);
    if (r >= R) throw InputError("hole", "must be smaller than radius");
    return revolve({line(0, r, 0, R), line(0, R, L, R), line(L, R, L, r), line(L, r, 0, r)},
                   uniform, true);
  }
  if (name == "box_hole") return box_with_hole(get(p, "size", 1.0), get(p, "hole", 0.2), h);
  throw InputError(name, "unknown shape\n" + shape_help());
}

}  // namespace prismesh
