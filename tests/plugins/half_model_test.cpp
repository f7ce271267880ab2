// prismesh tests — half models: the symmetry plane of an open wall, the wall mirrored whole, and
// the plane's facet of the fill (issue 19, item 1).
#include "plugins/read_surface/half_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/shapes/shapes.h"
#include "plugins/tetgen_fill/plane_facet.h"

namespace prismesh {
namespace {

RawSurface half_sphere_raw(double spacing = 0.1) {
  const Triangulation t = make_shape("sphere", {{"spacing", spacing}, {"half", 1}});
  RawSurface r;
  r.path = "h.stl";
  r.points = t.points;
  r.tris = t.tris;
  r.patch.assign(t.tris.size(), 0);
  r.patch_names = {"wall"};
  for (size_t i = 0; i < t.tris.size(); ++i) r.source.push_back(static_cast<long>(i) + 1);
  return r;
}

CheckedSurface open_checked(const RawSurface& r) {
  SurfaceCheckOptions o;
  o.open_ok = true;
  return check_topology(r, o);
}

TEST(SymmetryPlane, ParsesAxisPlanesOnly) {
  const auto p = parse_symmetry_plane(" z = -2.5 ");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->axis, 2);
  EXPECT_EQ(p->value, -2.5);
  EXPECT_EQ(p->name(), "z=-2.5");
  for (const char* bad : {"", "y", "y=", "w=0", "y=0 1", "y=nan", "y=inf", "x==1"})
    EXPECT_FALSE(parse_symmetry_plane(bad)) << bad;
}

TEST(HalfModel, FindsThePlaneAndMirrorsTheWallClosed) {
  const RawSurface r = half_sphere_raw();
  const CheckedSurface s = open_checked(r);
  ASSERT_FALSE(s.open_edges.empty());
  const SymmetryPlane P = boundary_plane(r, s, std::nullopt, 1e-6);
  EXPECT_EQ(P.axis, 1);
  EXPECT_EQ(P.value, 0.0);
  EXPECT_EQ(P.side, 1);
  const RawSurface w = mirrored_whole(r, s, P, 1e-6);
  EXPECT_EQ(w.tris.size(), 2 * r.tris.size());
  const CheckedSurface whole = check_surface(w, {});
  EXPECT_EQ(whole.shell_count, 1);
  EXPECT_TRUE(whole.flipped_shells.empty());  // the mirror images are wound outward too
  // Enclosed volume: the whole sphere's, to its faceting.
  double vol = 0;
  for (const auto& t : whole.tris)
    vol += whole.points[t[0]].dot(whole.points[t[1]].cross(whole.points[t[2]])) / 6;
  EXPECT_NEAR(vol, 4.0 / 3 * M_PI * 0.125, 0.02);
}

TEST(HalfModel, RefusesABoundaryOffThePlaneAndWallsAcrossIt) {
  const RawSurface r = half_sphere_raw();
  const CheckedSurface s = open_checked(r);
  auto error = [&](const RawSurface& raw, const std::optional<SymmetryPlane>& p) {
    try {
      boundary_plane(raw, open_checked(raw), p, 1e-6);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(r, parse_symmetry_plane("y=0.01")).find("not on the symmetry plane y=0.01"),
            std::string::npos);
  EXPECT_NE(error(r, parse_symmetry_plane("x=0")).find("not on the symmetry plane x=0"),
            std::string::npos);
  RawSurface across = r;
  for (auto& p : across.points)
    if (p.y() > 0.05) {
      p.y() = -0.05;
      break;
    }
  EXPECT_NE(error(across, std::nullopt).find("crosses the symmetry plane y=0"), std::string::npos);
  RawSurface touching = r;
  for (auto& p : touching.points)
    if (p.y() > 0.05) {
      p.y() = 0;
      break;
    }
  EXPECT_NE(error(touching, std::nullopt).find("touches the symmetry plane"), std::string::npos);
  RawSurface skew = r;
  for (auto& p : skew.points) p.y() += 0.2 * p.x();  // the boundary on a tilted plane
  EXPECT_NE(error(skew, std::nullopt).find("not all on one axis plane"), std::string::npos);
}

// The facet between a square trace and the outline: segments for both, points outside the
// trace only, exactly on the plane, spaced finer near the trace than at the outline.
TEST(PlaneFacet, PointsGradedBetweenTraceAndOutline) {
  TetgenInput in;
  // Envelope: an open box over the square [-1,1]^2 at y = 0 (two triangles per face, 4 faces
  // and a top); farfield: the half box [-10,10] x [0,10] x [-10,10] without its y = 0 face.
  auto P = [&](double x, double y, double z, double t) {
    in.points.push_back(Vec3(x, y, z));
    in.target.push_back(t);
    return static_cast<int>(in.points.size()) - 1;
  };
  int e[8];
  for (int k = 0; k < 8; ++k) e[k] = P(k & 1 ? 1 : -1, k & 2 ? 1 : 0, k & 4 ? 1 : -1, 0.2);
  auto quad = [&](int a, int b, int c, int d) {
    in.triangles.push_back({a, b, c});
    in.triangles.push_back({a, c, d});
  };
  quad(e[0], e[1], e[3], e[2]);
  quad(e[4], e[6], e[7], e[5]);
  quad(e[0], e[2], e[6], e[4]);
  quad(e[1], e[5], e[7], e[3]);
  quad(e[2], e[3], e[7], e[6]);
  const size_t envelope = in.triangles.size();
  int f[8];
  for (int k = 0; k < 8; ++k) f[k] = P(k & 1 ? 10 : -10, k & 2 ? 10 : 0, k & 4 ? 10 : -10, 3);
  quad(f[0], f[2], f[3], f[1]);
  quad(f[4], f[5], f[7], f[6]);
  quad(f[0], f[4], f[6], f[2]);
  quad(f[1], f[3], f[7], f[5]);
  quad(f[2], f[6], f[7], f[3]);
  SymmetryPlane plane;
  plane.axis = 1;
  const PlaneFacet F = plane_facet(plane, in, envelope, 3, 0.2);
  EXPECT_EQ(F.segments.size(), 8u);  // four of the trace, four of the outline
  ASSERT_GT(F.points.size(), 20u);
  double near = 1e9, far = 0;
  for (size_t k = 0; k < F.points.size(); ++k) {
    const Vec3& x = F.points[k];
    EXPECT_EQ(x.y(), 0.0);
    EXPECT_FALSE(std::abs(x.x()) < 1 && std::abs(x.z()) < 1) << to_string(x);
    EXPECT_LE(std::abs(x.x()), 10);
    const double d = std::max(std::abs(x.x()), std::abs(x.z()));
    if (d < 2) near = std::min(near, F.target[k]);
    if (d > 8) far = std::max(far, F.target[k]);
  }
  EXPECT_LT(near, 0.5);
  EXPECT_GT(far, 1.5);
  EXPECT_LE(far, 3.0);
}

}  // namespace
}  // namespace prismesh
