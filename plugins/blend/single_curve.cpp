// prismesh — shared group helpers of the templates.
#include "plugins/blend/single_curve.h"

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
  return split_groups(m, s, convex_ridges(m, s), o);
}

}  // namespace prismesh
