// prismesh — named test bodies.
#include "core/shapes/shapes.h"

#include <cmath>
#include <cstdio>

#include "core/errors.h"
#include "core/shapes/box_hole.h"
#include "core/shapes/octahedron.h"
#include "core/shapes/voxels.h"
#include "core/shapes/wing.h"

namespace prismesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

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
         "width)\n"
         "  wing chord=1 span=1.5 thickness=0.12 chord_points=40 spacing=0.05   (NACA 00xx,\n"
         "             sharp trailing edge, span along y from the root at y=0, flat tips)\n"
         "  box a=1 b=1 c=1 spacing=0.1   (sides a, b, c about the origin: sharp ridges, corners)\n"
         "  wing_body spacing=0.05   (a box fuselage along x with a box wing on top: concave\n"
         "             junction ridges across y=0)\n"
         "  octahedron size=1 spacing=0.1   (corners at +-size on the axes: four convex ridges\n"
         "             at each)\n"
         "  half=1 with sphere, ellipsoid, capsule, cylinder or hemisphere_cylinder: the half\n"
         "             y >= 0, open on the plane y = 0; with wing: open at the root; with box,\n"
         "             wing_body and octahedron: the half y >= 0 (a half model)\n";
}

namespace {

// Each shape's keys and defaults (shape_help() lists them).
const std::map<std::string, std::map<std::string, double>>& shape_keys() {
  static const std::map<std::string, std::map<std::string, double>> keys = {
      {"sphere", {{"radius", 0.5}, {"spacing", 0.05}}},
      {"ellipsoid", {{"a", 1.5}, {"b", 0.5}, {"spacing", 0.05}}},
      {"torus", {{"R", 1.0}, {"r", 0.3}, {"spacing", 0.05}}},
      {"capsule", {{"radius", 0.5}, {"length", 2.0}, {"spacing", 0.05}}},
      {"cylinder", {{"radius", 0.5}, {"length", 2.0}, {"spacing", 0.05}}},
      {"hemisphere_cylinder",
       {{"radius", 0.5}, {"length", 10.0}, {"spacing", 0.05}, {"nose", 0.05}, {"growth", 0.0}}},
      {"two_spheres", {{"radius", 0.5}, {"gap", 0.03}, {"spacing", 0.05}}},
      {"tube", {{"radius", 0.5}, {"hole", 0.1}, {"length", 1.0}, {"spacing", 0.05}}},
      {"box", {{"a", 1.0}, {"b", 1.0}, {"c", 1.0}, {"spacing", 0.1}}},
      {"wing_body", {{"spacing", 0.05}}},
      {"octahedron", {{"size", 1.0}, {"spacing", 0.1}}},
      {"wing",
       {{"chord", 1.0},
        {"span", 1.5},
        {"thickness", 0.12},
        {"chord_points", 40},
        {"spacing", 0.05}}},
      {"box_hole", {{"size", 1.0}, {"hole", 0.2}, {"spacing", 0.05}}}};
  return keys;
}

// Lengths are bounded in magnitude so a body's coordinates, areas and triangle counts stay
// well inside double precision; the count itself is bounded by max_triangles.
constexpr double max_length = 1e6;
constexpr double max_triangles = 2e7;  // a 1 GB binary STL

// The parameters with defaults filled in, every key known and in range.
std::map<std::string, double> shape_params(const std::string& name,
                                           const std::map<std::string, double>& given) {
  auto shape = shape_keys().find(name);
  if (shape == shape_keys().end()) throw InputError(name, "unknown shape\n" + shape_help());
  std::map<std::string, double> p = shape->second;
  for (const auto& [k, v] : given) {
    if (!p.count(k)) {
      std::string valid;
      for (const auto& [key, d] : shape->second) valid += (valid.empty() ? "" : ", ") + key;
      throw InputError(k, "unknown key for shape '" + name + "' (valid: " + valid + ")");
    }
    const bool growth = k == "growth";  // the one key that may be 0
    if (!std::isfinite(v) || v < 0 || (v == 0 && !growth) || v > max_length)
      throw InputError(k, growth ? "must be from 0 to 1e6" : "must be positive and at most 1e6");
    p[k] = v;
  }
  if (name == "hemisphere_cylinder" && !given.count("nose")) p["nose"] = p["spacing"];
  return p;
}

void refuse_too_many(const std::string& name, double triangles) {
  if (triangles <= max_triangles) return;
  char b[160];
  std::snprintf(b, sizeof b, "would have some %.3g triangles (more than %.0g): raise spacing",
                triangles, max_triangles);
  throw InputError(name, b);
}

Triangulation revolved(const std::string& name, const std::vector<ProfilePiece>& pieces,
                       const Spacing& h, bool closed, bool half) {
  refuse_too_many(name, revolved_triangles(pieces, h) / (half ? 2 : 1));
  return revolve(pieces, h, closed, half);
}

}  // namespace

Triangulation make_shape(const std::string& name, const std::map<std::string, double>& given_all) {
  // half=1: the half y >= 0 of a body of revolution, open on y = 0 (a half model).
  std::map<std::string, double> given = given_all;
  bool half = false;
  if (auto it = given.find("half"); it != given.end()) {
    if (it->second != 0 && it->second != 1) throw InputError("half", "must be 0 or 1");
    half = it->second == 1;
    given.erase(it);
    if (half && name != "sphere" && name != "ellipsoid" && name != "capsule" &&
        name != "cylinder" && name != "hemisphere_cylinder" && name != "wing" && name != "box" &&
        name != "wing_body" && name != "octahedron")
      throw InputError("half",
                       "is for sphere, ellipsoid, capsule, cylinder, hemisphere_cylinder, wing, "
                       "box, wing_body and octahedron");
  }
  const std::map<std::string, double> p = shape_params(name, given);
  const double h = p.at("spacing");
  Spacing uniform = [h](double, double) { return h; };
  if (name == "sphere") {
    const double R = p.at("radius");
    return revolved(name, {arc(0, 0, R, R, kPi, 0)}, uniform, false, half);
  }
  if (name == "ellipsoid") {
    const double a = p.at("a"), b = p.at("b");
    return revolved(name, {arc(0, 0, a, b, kPi, 0)}, uniform, false, half);
  }
  if (name == "torus") {
    const double R = p.at("R"), r = p.at("r");
    if (r >= R) throw InputError("r", "must be smaller than R");
    return revolved(name, {arc(0, R, r, r, -kPi / 2, 1.5 * kPi)}, uniform, true, false);
  }
  if (name == "capsule") {
    const double R = p.at("radius"), L = p.at("length");
    return revolved(name,
                    {arc(0, 0, R, R, kPi, kPi / 2), line(0, R, L, R), arc(L, 0, R, R, kPi / 2, 0)},
                    uniform, false, half);
  }
  if (name == "cylinder") {
    const double R = p.at("radius"), L = p.at("length");
    return revolved(name, {line(0, 0, 0, R), line(0, R, L, R), line(L, R, L, 0)}, uniform, false,
                    half);
  }
  if (name == "hemisphere_cylinder") {
    const double R = p.at("radius"), L = p.at("length");
    // Points packed toward the nose (paper Sec. III, Fig. 18): spacing grows from `nose` at
    // x = 0 by `growth` per unit length up to `spacing`.
    const double nose = p.at("nose"), growth = p.at("growth");
    Spacing packed = [=](double x, double) { return std::min(h, nose + growth * x); };
    return revolved(name,
                    {arc(R, 0, R, R, kPi, kPi / 2), line(R, R, R + L, R), line(R + L, R, R + L, 0)},
                    packed, false, half);
  }
  if (name == "two_spheres") {
    const double R = p.at("radius"), gap = p.at("gap");
    refuse_too_many(name, 2 * revolved_triangles({arc(0, 0, R, R, kPi, 0)}, uniform));
    Triangulation a = revolve({arc(0, 0, R, R, kPi, 0)}, uniform, false);
    Triangulation b = a;
    const int off = static_cast<int>(a.points.size());
    for (const auto& x : b.points) a.points.push_back(x + Vec3(2 * R + gap, 0, 0));
    for (const auto& t : b.tris) a.tris.push_back({t[0] + off, t[1] + off, t[2] + off});
    return a;
  }
  if (name == "tube") {
    const double R = p.at("radius"), r = p.at("hole"), L = p.at("length");
    if (r >= R) throw InputError("hole", "must be smaller than radius");
    return revolved(name, {line(0, r, 0, R), line(0, R, L, R), line(L, R, L, r), line(L, r, 0, r)},
                    uniform, true, false);
  }
  if (name == "octahedron") {
    const double a = p.at("size");
    const double n = std::ceil(a * std::sqrt(2.0) / h);
    refuse_too_many(name, (half ? 4 : 8) * n * n);
    return octahedron(a, h, half);
  }
  if (name == "box" || name == "wing_body") {
    std::vector<GridBox> boxes;
    if (name == "box") {
      const Vec3 half_size(p.at("a") / 2, p.at("b") / 2, p.at("c") / 2);
      boxes.push_back({-half_size, half_size});
    } else {  // a box fuselage, a box wing on its top: the junction's concave ridges cross y = 0
      boxes.push_back({Vec3(-1, -0.25, -0.25), Vec3(1, 0.25, 0.25)});
      boxes.push_back({Vec3(-0.25, -1, 0.1), Vec3(0.25, 1, 0.3)});
    }
    for (const GridBox& b : boxes)
      for (int a = 0; a < 3; ++a)
        for (double x : {b.lo[a], b.hi[a]})
          if (std::abs(x / h - std::round(x / h)) > 1e-9)
            throw InputError(
                "spacing", "must divide the body's faces' coordinates (" + std::to_string(x) + ")");
    double cells = 0;
    for (const GridBox& b : boxes) cells += 2 * ((b.hi - b.lo) / h).prod();
    refuse_too_many(name, cells);
    return voxel_body(boxes, h, half);
  }
  if (name == "wing") {
    const double n = p.at("chord_points");
    if (n < 4 || n > 1e5 || n != std::floor(n))
      throw InputError("chord_points", "must be a whole number from 4 to 1e5");
    if (p.at("thickness") > 0.5)
      throw InputError("thickness", "must be at most 0.5 (of the chord)");
    refuse_too_many(name, 4 * n * std::ceil(p.at("span") / h));
    return naca_wing(p.at("chord"), p.at("span"), p.at("thickness"), static_cast<int>(n), h, half);
  }
  const double size = p.at("size"), hole = p.at("hole");
  refuse_too_many(name, 4 * (6 * size * size + 4 * hole * size) / (h * h));
  return box_with_hole(size, hole, h);
}

}  // namespace prismesh
