// prismesh — template pure_convex_corner/sphere_cap (default): the paper's cap (Sec. II-D-1,
// Fig. 9). Points of a uniform spherical grid strictly inside the polygon of fan directions are
// laid in rings between the polygon and its centre (each ring with points in proportion to its
// size, so spacing stays about the polygon's edge angle), the rings stitched to each other and
// the innermost to one centre point; one growth curve per point. A polygon too small for a
// ring is the centroid fan of the paper's fallback. Under each cap triangle: a tet in layer 1,
// prisms above (CentroidCap::node_elements).
#include <cmath>

#include "core/errors.h"
#include "plugins/blend/pure_convex_corner/centroid_cap.h"

namespace prismesh {
namespace {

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
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < m; ++k) c += d[k] = C.direction[poly[k]];
    c.normalize();
    double edge = 0, radius = 0;
    for (int k = 0; k < m; ++k) {
      edge += std::acos(std::clamp(d[k].dot(d[(k + 1) % m]), -1.0, 1.0)) / m;
      radius += std::acos(std::clamp(d[k].dot(c), -1.0, 1.0)) / m;
    }
    const int rings = edge > 0 ? std::max(0, static_cast<int>(std::lround(radius / edge)) - 1) : 0;
    // Boundary direction at polygon parameter u in [0, m).
    auto boundary = [&](double u) {
      const int k = static_cast<int>(std::floor(u)) % m;
      return slerp(d[k], d[(k + 1) % m], u - std::floor(u));
    };
    // Rings from the polygon inwards: ring 0 is the polygon itself (its curves exist).
    struct Ring {
      std::vector<int> curve;
      std::vector<double> u;  // polygon parameter of each point
    };
    std::vector<Ring> ring(1);
    for (int k = 0; k < m; ++k) ring[0].curve.push_back(poly[k]), ring[0].u.push_back(k);
    for (int j = 1; j <= rings; ++j) {
      const double t = 1.0 - static_cast<double>(j) / (rings + 1);
      const int n = std::max(3, static_cast<int>(std::lround(m * t)));
      Ring r;
      for (int i = 0; i < n; ++i) {
        const double u = (i + 0.5 * (j % 2)) * m / n;
        r.u.push_back(u);
        r.curve.push_back(C.add(v.idx(), slerp(c, boundary(u), t), 0));
      }
      ring.push_back(r);
    }
    const int centre = C.add(v.idx(), c, 0);
    // Orientation reference: the polygon runs clockwise seen from the fluid (along c).
    auto clockwise = [&](int a, int b, int e) {
      return (C.direction[b] - C.direction[a]).cross(C.direction[e] - C.direction[a]).dot(c) < 0;
    };
    Cap cap;
    auto add = [&](int a, int b, int e) {
      // Every cap triangle is (inner, outer_k, outer_k+1)-like: clockwise as the polygon.
      if (clockwise(a, b, e))
        cap.triangles.push_back({a, b, e});
      else
        cap.triangles.push_back({a, e, b});
    };
    for (size_t j = 0; j + 1 < ring.size(); ++j) {
      const Ring &A = ring[j], &B = ring[j + 1];
      const int na = static_cast<int>(A.curve.size()), nb = static_cast<int>(B.curve.size());
      auto ua = [&](int i) { return i < na ? A.u[i] : A.u[i - na] + m; };
      auto ub = [&](int i) { return i < nb ? B.u[i] : B.u[i - nb] + m; };
      int i = 0, k = 0;
      // Start B at its first point past A's first: merge the two parameter sequences.
      while (i < na || k < nb) {
        const bool advance_a = k == nb || (i < na && ua(i + 1) <= ub(k + 1));
        if (advance_a) {
          add(B.curve[k % nb], A.curve[i % na], A.curve[(i + 1) % na]);
          ++i;
        } else {
          add(A.curve[i % na], B.curve[k % nb], B.curve[(k + 1) % nb]);
          ++k;
        }
      }
    }
    const Ring& inner = ring.back();
    for (size_t i = 0; i < inner.curve.size(); ++i)
      add(centre, inner.curve[i], inner.curve[(i + 1) % inner.curve.size()]);
    OpenMesh::getOrMakeProperty<OpenMesh::VertexHandle, Cap>(ctx.surface, prop::cap)[v] = cap;
  }
};

}  // namespace

PRISMESH_TEMPLATE(SphereCap, NodeClass::pure_convex_corner, "sphere_cap",
                  "groups at the ridges; cap of spherical rings inside the fans; tet + prisms",
                  true);

}  // namespace prismesh
