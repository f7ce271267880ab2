// prismesh — blend builder.
#include "plugins/blend/builder.h"

#include <algorithm>

#include "core/errors.h"

namespace prismesh {

BlendBuilder::BlendBuilder(Context& c)
    : ctx(c), m(c.surface), fan_(m, prop::edge_fan), cls_(m, prop::node_class) {}

int BlendBuilder::add_point(const Vec3& x) {
  ctx.mesh.points.push_back(x);
  return static_cast<int>(ctx.mesh.points.size()) - 1;
}

static void mirror(CellType t, int* v) {
  switch (t) {
    case CellType::tet: std::swap(v[1], v[2]); break;
    case CellType::pyramid: std::swap(v[1], v[3]); break;
    case CellType::prism: std::swap(v[1], v[2]), std::swap(v[4], v[5]); break;
    case CellType::hex: std::swap(v[1], v[3]), std::swap(v[5], v[7]); break;
  }
}

bool BlendBuilder::orient(CellType t, int* v) const {
  if (min_corner_det(ctx.mesh.points, t, v) > 0) return true;
  mirror(t, v);
  if (min_corner_det(ctx.mesh.points, t, v) > 0) return true;
  mirror(t, v);
  return false;
}

double BlendBuilder::quality(CellType t, const int* v) const {
  return min_scaled_jacobian(ctx.mesh.points, t, v);
}

void BlendBuilder::add(CellType t, int* v, CellInfo info, const std::string& where) {
  if (!orient(t, v))
    throw GeometryError(std::string("invalid ") + name(t) + " in the " + where + " near " +
                        to_string(p(v[0])) + " (layer " + std::to_string(info.layer) + ")");
  ctx.mesh.add(t, v, info);
}

}  // namespace prismesh
