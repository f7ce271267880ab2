// prismesh tests — surface validation names each defect.
#include "plugins/read_surface/surface_checks.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/shapes/shapes.h"

namespace prismesh {

namespace {
RawSurface sphere_raw(double shift = 0) {
  Triangulation t = make_shape("sphere", {{"spacing", 0.15}});
  RawSurface r;
  r.path = "s.stl";
  for (auto p : t.points) r.points.push_back(p + Vec3(shift, 0, 0));
  r.tris = t.tris;
  r.patch.assign(t.tris.size(), 0);
  r.patch_names = {"wall"};
  for (size_t i = 0; i < t.tris.size(); ++i) r.source.push_back(static_cast<long>(i) + 1);
  return r;
}
std::string error_of(const RawSurface& r) {
  try {
    check_surface(r, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SurfaceChecks, GoodSphere) {
  RawSurface r = sphere_raw();
  CheckedSurface s = check_surface(r, {});
  EXPECT_EQ(s.shell_count, 1);
  EXPECT_TRUE(s.flipped_shells.empty());
  EXPECT_EQ(s.tris.size(), r.tris.size());
}

// As an STL stores it (every triangle its own three points), with points moved by less than
// the tolerance: welded back to the sphere, and with tolerance 0 only the exact repeats are.
TEST(SurfaceChecks, WeldsWithinTheTolerance) {
  const RawSurface r = sphere_raw();
  RawSurface soup = r;
  soup.points.clear();
  for (auto& t : soup.tris)
    for (int& v : t) {
      soup.points.push_back(r.points[v] + Vec3(1e-11, -1e-11, 0) * (soup.points.size() % 3));
      v = static_cast<int>(soup.points.size()) - 1;
    }
  EXPECT_EQ(check_surface(soup, {}).points.size(), r.points.size());
  SurfaceCheckOptions exact;
  exact.weld_tolerance = 0;
  try {
    check_surface(soup, exact);
    ADD_FAILURE() << "points 1e-11 apart were welded with tolerance 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("open"), std::string::npos) << e.what();
  }
  for (auto& t : soup.tris)
    for (int& v : t) soup.points[v] = r.points[r.tris[&t - soup.tris.data()][&v - t.data()]];
  EXPECT_EQ(check_surface(soup, exact).points.size(), r.points.size());
}

TEST(SurfaceChecks, InvertedShellIsFlipped) {
  RawSurface r = sphere_raw();
  for (auto& t : r.tris) std::swap(t[1], t[2]);
  CheckedSurface s = check_surface(r, {});
  EXPECT_EQ(s.flipped_shells, std::vector<int>{0});
  EXPECT_EQ(s.tris[0][1], r.tris[0][2]);
}

TEST(SurfaceChecks, EachDefectNamed) {
  RawSurface open = sphere_raw();
  open.tris.pop_back();
  EXPECT_NE(error_of(open).find("surface is open: 3 boundary edges"), std::string::npos);

  RawSurface flipped = sphere_raw();
  std::swap(flipped.tris[5][1], flipped.tris[5][2]);
  EXPECT_NE(error_of(flipped).find("inconsistent orientation"), std::string::npos);

  RawSurface degenerate = sphere_raw();
  degenerate.tris[3][2] = degenerate.tris[3][1];
  std::string e = error_of(degenerate);
  EXPECT_NE(e.find("s.stl:4: zero-area (degenerate) triangle"), std::string::npos) << e;

  RawSurface nonmanifold = sphere_raw();
  nonmanifold.points.push_back(Vec3(2, 2, 2));
  const auto& t0 = nonmanifold.tris[0];
  nonmanifold.tris.push_back({t0[0], t0[1], static_cast<int>(nonmanifold.points.size()) - 1});
  nonmanifold.patch.push_back(0);
  nonmanifold.source.push_back(999);
  EXPECT_NE(error_of(nonmanifold).find("non-manifold edge"), std::string::npos);

  RawSurface nan = sphere_raw();
  nan.points[7].y() = std::nan("");
  EXPECT_NE(error_of(nan).find("non-finite"), std::string::npos);

  // Finite but past 1e30: named as such, not as the zero-area triangle its overflow made.
  RawSurface huge = sphere_raw();
  huge.points[7].x() = 1e300;
  e = error_of(huge);
  EXPECT_NE(e.find("vertex coordinate beyond 1e30 in magnitude"), std::string::npos) << e;
}

TEST(SurfaceChecks, IntersectingAndNestedShells) {
  RawSurface a = sphere_raw(), b = sphere_raw(0.5);
  RawSurface both = a;
  const int off = static_cast<int>(a.points.size());
  both.points.insert(both.points.end(), b.points.begin(), b.points.end());
  for (auto t : b.tris) both.tris.push_back({t[0] + off, t[1] + off, t[2] + off});
  both.patch.resize(both.tris.size(), 0);
  both.source.resize(both.tris.size(), 0);
  EXPECT_NE(error_of(both).find("shells 1 and 2 intersect"), std::string::npos) << error_of(both);
  // Without the crossing test the nesting test still tells an intersection from a nesting.
  SurfaceCheckOptions unchecked;
  unchecked.self_intersection = false;
  try {
    check_surface(both, unchecked);
    FAIL() << "intersecting shells passed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("intersect: part of shell"), std::string::npos)
        << e.what();
  }

  RawSurface nested = a;
  for (auto t : a.tris) nested.tris.push_back({t[0] + off, t[1] + off, t[2] + off});
  for (const auto& p : a.points) nested.points.push_back(0.3 * p);
  nested.patch.resize(nested.tris.size(), 0);
  nested.source.resize(nested.tris.size(), 0);
  EXPECT_NE(error_of(nested).find("lies inside shell"), std::string::npos) << error_of(nested);

  RawSurface apart = a;
  for (auto t : a.tris) apart.tris.push_back({t[0] + off, t[1] + off, t[2] + off});
  for (const auto& p : a.points) apart.points.push_back(p + Vec3(1.5, 0, 0));
  apart.patch.resize(apart.tris.size(), 0);
  apart.source.resize(apart.tris.size(), 0);
  EXPECT_EQ(check_surface(apart, {}).shell_count, 2);
}

// Two tetrahedra whose bases lie in one plane and overlap there, one above it and one below: no
// edge crosses the other's faces strictly, so this passed read_surface and failed later.
TEST(SurfaceChecks, CoplanarOverlapIsAnIntersection) {
  RawSurface r;
  r.path = "t.stl";
  auto tet = [&](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& apex) {
    const int n = static_cast<int>(r.points.size());
    for (const Vec3& p : {a, b, c, apex}) r.points.push_back(p);
    for (std::array<int, 3> t : {std::array<int, 3>{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}})
      r.tris.push_back({n + t[0], n + t[1], n + t[2]});
  };
  tet(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.2, 0.2, 1));
  tet(Vec3(0.3, 0.3, 0), Vec3(0.3, -0.5, 0), Vec3(-0.5, 0.3, 0), Vec3(0, 0, -1));
  r.patch.assign(r.tris.size(), 0);
  r.patch_names = {"wall"};
  for (size_t i = 0; i < r.tris.size(); ++i) r.source.push_back(static_cast<long>(i) + 1);
  EXPECT_NE(error_of(r).find("shells 1 and 2 intersect"), std::string::npos) << error_of(r);
}

}  // namespace prismesh
