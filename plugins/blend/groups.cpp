// prismesh — shared group helpers of the templates.
#include "plugins/blend/groups.h"

#include "core/errors.h"

namespace prismesh {

NodeGroups one_group(const SurfaceMesh& m, const NodeStar& s, const NormalOptions& o) {
  return split_groups(m, s, std::vector<bool>(s.size(), false), o);
}

NodeGroups split_groups(const SurfaceMesh& m, const NodeStar& s, const std::vector<bool>& dividing,
                        const NormalOptions& o) {
  NodeGroups g;
  int count = 0;
  g.face_group = split_at(s, dividing, &count);
  std::vector<std::vector<FH>> faces(count);
  for (size_t k = 0; k < s.size(); ++k) faces[g.face_group[k]].push_back(m.face_handle(s.in[k]));
  for (const auto& f : faces) g.direction.push_back(group_direction(m, f, o, s.v));
  return g;
}

double opening(const SurfaceMesh& m, const NodeStar& s, const NodeGroups& g,
               const std::vector<bool>& dividing) {
  const Vec3 x = point(m, s.v);
  double open = 1e300;
  for (size_t k = 0; k < s.size(); ++k) {
    if (!dividing[k]) continue;
    const Vec3& a = g.direction[g.face_group[k]];
    const Vec3& b = g.direction[g.face_group[(k + 1) % s.size()]];
    open =
        std::min(open, a.cross(b).dot((point(m, m.to_vertex_handle(s.after[k])) - x).normalized()));
  }
  return open;
}

NodeGroups ConvexGroupsTemplate::groups(const SurfaceMesh& m, const NodeStar& s,
                                        const NormalOptions& o) const {
  const std::vector<bool> dividing = convex_ridges(m, s);
  NodeGroups g = split_groups(m, s, dividing, o);
  // Groups whose directions barely differ (concave creases between the convex ridges can make
  // them nearly parallel) leave their blends no room to open: a sliver fan that no height
  // reduction mends. Where one direction sees every face, it replaces them, and the ridges
  // end at this node as at a cusp.
  constexpr double min_opening = 0.1;  // about sin 6 degrees
  if (g.direction.size() > 1 && opening(m, s, g, dividing) < min_opening) try {
      return one_group(m, s, o);
    } catch (const GeometryError&) {
    }
  return g;
}

}  // namespace prismesh
