// prismesh tests — the shape generator gives closed, outward, consistently wound bodies whose
// volumes approach the analytic ones.
#include "core/shapes/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/errors.h"

namespace prismesh {

namespace {
double volume(const Triangulation& t) {
  double v = 0;
  for (const auto& f : t.tris) v += t.points[f[0]].dot(t.points[f[1]].cross(t.points[f[2]])) / 6;
  return v;
}
// Every directed edge appears once and its reverse once.
bool closed_and_consistent(const Triangulation& t) {
  std::map<std::pair<int, int>, int> e;
  for (const auto& f : t.tris)
    for (int k = 0; k < 3; ++k) e[{f[k], f[(k + 1) % 3]}]++;
  for (const auto& [k, n] : e)
    if (n != 1 || !e.count({k.second, k.first})) return false;
  return true;
}
}  // namespace

TEST(Shapes, ClosedOutwardWithAnalyticVolumes) {
  const double pi = M_PI;
  struct Case {
    std::string name;
    double volume;
  };
  for (const Case& c :
       {Case{"sphere", 4.0 / 3 * pi * 0.125}, Case{"ellipsoid", 4.0 / 3 * pi * 1.5 * 0.25},
        Case{"torus", 2 * pi * pi * 1 * 0.09},
        Case{"capsule", 4.0 / 3 * pi * 0.125 + pi * 0.25 * 2}, Case{"cylinder", pi * 0.25 * 2},
        Case{"hemisphere_cylinder", 2.0 / 3 * pi * 0.125 + pi * 0.25 * 10}}) {
    Triangulation t = make_shape(c.name, {{"spacing", 0.03}});
    EXPECT_TRUE(closed_and_consistent(t)) << c.name;
    EXPECT_NEAR(volume(t), c.volume, 0.01 * c.volume) << c.name;
  }
}

TEST(Shapes, SpacingControlsSize) {
  size_t coarse = make_shape("sphere", {{"spacing", 0.1}}).tris.size();
  size_t fine = make_shape("sphere", {{"spacing", 0.05}}).tris.size();
  EXPECT_NEAR(static_cast<double>(fine) / coarse, 4.0, 0.6);
}

TEST(Shapes, BadParametersFail) {
  EXPECT_THROW(make_shape("cube", {}), InputError);
  EXPECT_THROW(make_shape("sphere", {{"spacing", -1}}), InputError);
  EXPECT_THROW(make_shape("torus", {{"R", 1}, {"r", 2}}), InputError);
}

// Every key known and in range, and the body's size known before any point is made: these
// wrote NaN coordinates, 16.5M triangles or ran out of memory, all with exit 0.
TEST(Shapes, KeysRangesAndSizeAreCheckedFirst) {
  auto error = [](const std::string& name, const std::map<std::string, double>& p) {
    try {
      make_shape(name, p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("sphere", {{"radus", 1}}),
            "radus: unknown key for shape 'sphere' (valid: radius, spacing)");
  for (double bad : {1e308, HUGE_VAL, -1.0, 0.0})
    EXPECT_EQ(error("sphere", {{"radius", bad}}), "radius: must be positive and at most 1e6")
        << bad;
  EXPECT_EQ(error("hemisphere_cylinder", {{"growth", -1}}), "growth: must be from 0 to 1e6");
  EXPECT_EQ(error("sphere", {{"spacing", 1e-300}}),
            "sphere: would have some inf triangles (more than 2e+07): raise spacing");
  EXPECT_EQ(error("sphere", {{"spacing", 1e-5}}),
            "sphere: would have some 6.28e+10 triangles (more than 2e+07): raise spacing");
  EXPECT_NE(error("box_hole", {{"spacing", 1e-4}}).find("box_hole: would have some"),
            std::string::npos);
  // A spacing coarser than the body still gives a closed body (a ring between the poles).
  const Triangulation coarse = make_shape("sphere", {{"spacing", 100}});
  EXPECT_TRUE(closed_and_consistent(coarse));
  EXPECT_GT(volume(coarse), 0);
}

}  // namespace prismesh
