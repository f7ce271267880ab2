// prismesh — one growth direction from a set of face normals (paper Sec. II-A): the average of
// the unique normals (near-equal ones counted once, so a finely split flat region does not
// dominate), moved toward the most visible direction when a face sees it poorly.
#pragma once
#include <vector>

#include "core/vec.h"

namespace prismesh {

// Average of the unit normals, counting normals within `same_deg` degrees of an earlier one once.
Vec3 unique_average(const std::vector<Vec3>& unit_normals, double same_deg = 1.0);
// Smallest dot product of d with the normals (the visibility of d).
double visibility(const Vec3& d, const std::vector<Vec3>& unit_normals);
// Maximises the smallest dot product (most visible direction), starting from `start`;
// returns `start` unchanged if it already sees every face at least `good`.
Vec3 most_visible(const std::vector<Vec3>& unit_normals, const Vec3& start, double good);

}  // namespace prismesh
