// prismesh — template pure_convex_corner/sphere_cap (default): the paper's cap (Sec. II-D-1,
// Fig. 9). Points strictly inside the polygon of fan directions are laid in rings between the
// polygon and its centre, the rings stitched to each other and the innermost to one centre
// point; one growth curve per point. A polygon too small for a ring is the centroid fan of the
// paper's fallback. Under each cap triangle: a tet in layer 1, prisms above
// (CentroidCap::node_elements).
#include <cmath>

#include "core/errors.h"
#include "plugins/blend/pure_convex_corner/centroid_cap.h"

namespace prismesh {
namespace {

double arc(const Vec3& a, const Vec3& b) { return std::acos(std::clamp(a.dot(b), -1.0, 1.0)); }

// The polygon's sides: the runs of points between its corners, the node's group directions
// (each side is one fan, so its points lie on one great circle).
std::vector<int> side_starts(const std::vector<int>& poly, const NormalSet& set) {
  std::vector<int> starts;
  for (size_t k = 0; k < poly.size(); ++k)
    if (std::find(set.curves.begin(), set.curves.end(), poly[k]) != set.curves.end())
      starts.push_back(static_cast<int>(k));
  return starts;
}

class SphereCap : public CentroidCap {
 public:
  void cavity_curves(Context& ctx, VH v) const override {
    const std::vector<int> poly = corner_polygon(ctx.surface, v);
    const int m = static_cast<int>(poly.size());
    if (m < 3)
      throw GeometryError("corner cap at node " + std::to_string(v.idx()) + " has " +
                          std::to_string(m) + " directions");
    GrowthCurves& C = ctx.curves;
    std::vector<Vec3> d(m);
    for (int k = 0; k < m; ++k) d[k] = C.direction[poly[k]];
    const Vec3 c = cap_centre(C, poly);
    double edge = 0, radius = 0;
    for (int k = 0; k < m; ++k) edge += arc(d[k], d[(k + 1) % m]) / m, radius += arc(d[k], c) / m;
    const int rings = edge > 0 ? std::max(0, static_cast<int>(std::lround(radius / edge)) - 1) : 0;
    const auto set =
        OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(ctx.surface, prop::normal_set);
    std::vector<int> starts = side_starts(poly, set[v]);
    if (starts.empty() || starts.front() != 0)
      throw GeometryError("corner cap at node " + std::to_string(v.idx()) +
                          ": its polygon does not start at a group direction");
    const int sides = static_cast<int>(starts.size());
    starts.push_back(m);
    // Rings from the polygon inwards: ring 0 is the polygon itself (its curves exist). Each
    // ring keeps a point at every corner of the polygon and spaces the others evenly along the
    // sides, about one polygon edge apart: a ring spaced along the polygon by point count
    // would cut across a corner between long sides, inside the next ring's point there.
    // The parameter u of a point is its side plus its fraction of that side.
    struct Ring {
      std::vector<int> curve;
      std::vector<double> u;
    };
    std::vector<Ring> ring(1);
    for (int s = 0; s < sides; ++s)
      for (int k = starts[s]; k < starts[s + 1]; ++k) {
        ring[0].curve.push_back(poly[k]);
        ring[0].u.push_back(s + double(k - starts[s]) / (starts[s + 1] - starts[s]));
      }
    // On a half model's symmetry plane the plane bisects the sides it crosses (the fans of
    // ridges lying in it, even there: core/layers/fans.h): an even count per side puts a ring
    // point on it, which place_points keeps in the plane, so no cap cell crosses it.
    const SymmetryPlane& P = ctx.symmetry;
    const bool on_plane = P.active() && P.holds(point(ctx.surface, v));
    for (int j = 1; j <= rings; ++j) {
      const double t = 1.0 - static_cast<double>(j) / (rings + 1);
      Ring r;
      for (int s = 0; s < sides; ++s) {
        const Vec3 &a = d[starts[s]], &b = d[starts[s + 1] % m];
        int n = std::max(1, static_cast<int>(std::lround(arc(a, b) * t / edge)));
        if (on_plane && n % 2) ++n;
        for (int i = 0; i < n; ++i) {
          r.u.push_back(s + double(i) / n);
          r.curve.push_back(C.add(v.idx(), slerp(c, slerp(a, b, double(i) / n), t), 0));
        }
      }
      ring.push_back(r);
    }
    const int centre = C.add(v.idx(), c, 0);
    // Every cap triangle is (inner, outer_k, outer_k+1) or (outer, inner_k+1, inner_k):
    // clockwise as the polygon, seen from the fluid.
    Cap cap;
    for (size_t j = 0; j + 1 < ring.size(); ++j) {
      const Ring &A = ring[j], &B = ring[j + 1];
      const int na = static_cast<int>(A.curve.size()), nb = static_cast<int>(B.curve.size());
      auto ua = [&](int i) { return i < na ? A.u[i] : A.u[i - na] + sides; };
      auto ub = [&](int i) { return i < nb ? B.u[i] : B.u[i - nb] + sides; };
      // Both rings start at the polygon's first corner: merge the two parameter sequences.
      for (int i = 0, k = 0; i < na || k < nb;) {
        const bool advance_a = k == nb || (i < na && ua(i + 1) <= ub(k + 1));
        if (advance_a) {
          cap.triangles.push_back({B.curve[k % nb], A.curve[i % na], A.curve[(i + 1) % na]});
          ++i;
        } else {
          cap.triangles.push_back({A.curve[i % na], B.curve[(k + 1) % nb], B.curve[k % nb]});
          ++k;
        }
      }
    }
    const Ring& inner = ring.back();
    for (size_t i = 0; i < inner.curve.size(); ++i)
      cap.triangles.push_back({centre, inner.curve[i], inner.curve[(i + 1) % inner.curve.size()]});
    refuse_folded_cap(C, cap, v);
    OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, Cap>(ctx.surface, prop::cap)[v] = cap;
  }
};

}  // namespace

PRISMESH_TEMPLATE(SphereCap, NodeClass::pure_convex_corner, "sphere_cap",
                  "groups at the ridges; cap of spherical rings inside the fans; tet + prisms");

}  // namespace prismesh
