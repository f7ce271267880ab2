// prismesh — the named test bodies of the shape generator (`prismesh-shape`), so tests and
// benches need no binary files. All are closed and wound outward; all but box_hole are
// surfaces of revolution about x.
#pragma once
#include <map>
#include <string>

#include "core/shapes/revolution.h"

namespace prismesh {

// name: sphere | ellipsoid | torus | capsule | cylinder | hemisphere_cylinder | two_spheres |
// tube | box_hole. params (all optional, defaults in shapes.cpp): spacing, radius, length, a, b, R,
// r, gap, hole, size.
Triangulation make_shape(const std::string& name, const std::map<std::string, double>& params);
std::string shape_help();

}  // namespace prismesh
