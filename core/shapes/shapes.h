// prismesh — the named test bodies of the shape generator (`prismesh-shape`), so tests and
// benches need no binary files. All are wound outward and closed (but half ones, open on
// y = 0); all but box_hole, box, wing_body, wing and octahedron are surfaces of revolution
// about x.
#pragma once
#include <map>
#include <string>

#include "core/shapes/revolution.h"

namespace prismesh {

// name: sphere | ellipsoid | torus | capsule | cylinder | hemisphere_cylinder | two_spheres |
// tube | box_hole | box | wing_body | wing | octahedron. params (all optional, defaults in
// shapes.cpp): spacing, radius, length, a, b, R, r, gap, hole, size, chord, span, thickness,
// chord_points; half (0 or 1).
Triangulation make_shape(const std::string& name, const std::map<std::string, double>& params);
std::string shape_help();

}  // namespace prismesh
