// prismesh tests — the farfield stage's shapes (issue 19, item 3): a box reaching further
// downstream than upstream along the flow, and a sphere tiled as a subdivided icosahedron, closed,
// wound into the domain, every point on the sphere, its triangles near-equilateral of edge about
// L; each with an inner box that the fill's containment tests use.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "core/errors.h"
#include "core/registry.h"
#include "core/stage.h"

namespace prismesh {
namespace {

FarfieldBox farfield(const std::string& yaml) {
  Context ctx;
  std::ostringstream quiet;
  ctx.log = &quiet;
  ctx.reference_length = 2, ctx.bbox_lo = Vec3(0, 0, 0), ctx.bbox_hi = Vec3(2, 1, 1);
  Params p(YAML::Load(yaml), "farfield", "p.yaml");
  stage_registry().find("farfield")->make(p)->run(ctx);
  return ctx.farfield;
}

std::string refusal(const std::string& yaml) {
  try {
    farfield(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Every edge in two triangles, in opposite directions.
bool closed(const FarfieldBox& F) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : F.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : edges)
    if (n != 1 || edges.count({e.second, e.first}) != 1) return false;
  return true;
}

}  // namespace

TEST(Farfield, BoxReachesFurtherDownstreamAlongTheFlow) {
  const FarfieldBox F = farfield("{D: 5, L: 2, upstream: 3, downstream: 10}");
  EXPECT_TRUE(closed(F));
  EXPECT_EQ(F.inner.lo, Vec3(-6, -10, -10));  // 3 and 5 reference lengths of 2
  EXPECT_EQ(F.inner.hi, Vec3(22, 11, 11));
  const FarfieldBox G = farfield("{D: 5, L: 2, downstream: 10, flow: -z}");
  EXPECT_EQ(G.inner.lo, Vec3(-10, -10, -20));
  EXPECT_EQ(G.inner.hi, Vec3(12, 11, 11));
  for (const Vec3& p : G.points)
    EXPECT_TRUE(((p.array() >= G.inner.lo.array()) && (p.array() <= G.inner.hi.array())).all());
}

TEST(Farfield, SphereIsAClosedIcosphereOfEdgeAboutL) {
  const FarfieldBox F = farfield("{shape: sphere, D: 5, L: 2}");
  const Vec3 c(1, 0.5, 0.5);
  const double R = 0.5 * std::sqrt(6.0) + 10;
  EXPECT_TRUE(closed(F));
  EXPECT_EQ(F.triangles.size() + 4, 2 * F.points.size());  // Euler: a sphere
  double shortest = 1e300, longest = 0, least_angle = 180;
  for (const Vec3& p : F.points) EXPECT_NEAR((p - c).norm(), R, 1e-12 * R);
  for (const auto& t : F.triangles) {
    const Vec3 a = F.points[t[0]], b = F.points[t[1]], d = F.points[t[2]];
    EXPECT_GT(triangle_normal(a, b, d).dot(c - (a + b + d) / 3), 0) << "wound into the domain";
    const Vec3 e[3] = {b - a, d - b, a - d};
    for (int k = 0; k < 3; ++k) {
      shortest = std::min(shortest, e[k].norm()), longest = std::max(longest, e[k].norm());
      const double cos_a = -e[k].dot(e[(k + 1) % 3]) / (e[k].norm() * e[(k + 1) % 3].norm());
      least_angle = std::min(least_angle, std::acos(cos_a) * 180 / M_PI);
    }
  }
  EXPECT_LE(longest, 2.0);
  EXPECT_GT(shortest, 0.6 * 2.0);
  EXPECT_GT(least_angle, 50);
  // The inner box is inside every flat triangle's plane: each corner on the inside.
  for (const auto& t : F.triangles) {
    const Vec3 a = F.points[t[0]], n = triangle_normal(a, F.points[t[1]], F.points[t[2]]);
    for (int k = 0; k < 8; ++k) {
      const Vec3 q((k & 1 ? F.inner.hi : F.inner.lo).x(), (k & 2 ? F.inner.hi : F.inner.lo).y(),
                   (k & 4 ? F.inner.hi : F.inner.lo).z());
      EXPECT_GT(n.dot(q - a), 0);
    }
  }
}

// farfield.split: the box's face the flow enters is the inlet, the one it leaves the outlet,
// the other four the farfield; a sphere's halves are the inlet and the outlet.
TEST(Farfield, SplitNamesTheFacesByTheFlow) {
  const FarfieldBox F = farfield("{D: 5, L: 2, split: true, flow: -y}");
  ASSERT_EQ(F.part.size(), F.triangles.size());
  std::map<BoundaryKind, int> n;
  for (size_t t = 0; t < F.triangles.size(); ++t) {
    const auto& f = F.triangles[t];
    const Vec3 out = -triangle_normal(F.points[f[0]], F.points[f[1]], F.points[f[2]]).normalized();
    const BoundaryKind want = out.y() > 0.5    ? BoundaryKind::inlet  // flow along -y enters at +y
                              : out.y() < -0.5 ? BoundaryKind::outlet
                                               : BoundaryKind::farfield;
    EXPECT_EQ(F.part[t], want);
    ++n[F.part[t]];
  }
  EXPECT_EQ(n[BoundaryKind::inlet], n[BoundaryKind::outlet]);
  EXPECT_GT(n[BoundaryKind::farfield], 2 * n[BoundaryKind::inlet]);
  const FarfieldBox S = farfield("{shape: sphere, D: 5, L: 2, split: true}");
  for (size_t t = 0; t < S.triangles.size(); ++t) {
    const Vec3 c =
        (S.points[S.triangles[t][0]] + S.points[S.triangles[t][1]] + S.points[S.triangles[t][2]]) /
        3;
    EXPECT_EQ(S.part[t], c.x() < 1 ? BoundaryKind::inlet : BoundaryKind::outlet) << c.transpose();
  }
  EXPECT_TRUE(farfield("{D: 5, L: 2}").part.empty());
}

TEST(Farfield, RefusesWhatItCannotMake) {
  EXPECT_NE(refusal("{shape: sphere, upstream: 3}").find("farfield.upstream is a box's"),
            std::string::npos);
  EXPECT_NE(refusal("{shape: sphere, L: 1e-4}").find("L = 0.0001 is too small for the sphere"),
            std::string::npos);
  EXPECT_NE(refusal("{shape: cone}").find("must be one of box, sphere"), std::string::npos);
  EXPECT_NE(refusal("{flow: w}").find("must be one of x, -x"), std::string::npos);
  EXPECT_NE(refusal("{shape: sphere, D: 1e308}").find("beyond double precision"),
            std::string::npos);
}

}  // namespace prismesh
