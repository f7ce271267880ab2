// prismesh tests — the validator fails on each kind of broken mesh.
#include "core/mesh_check.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/fixtures/volume_fixture.h"

namespace prismesh {

namespace {
bool has(const CheckResult& r, const std::string& s) {
  for (const auto& f : r.failures)
    if (f.find(s) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(MeshCheck, ValidMeshPasses) {
  VolumeMesh m = testing::two_prism_cube();
  CheckResult r = check_mesh(m);
  EXPECT_TRUE(r.ok) << (r.failures.empty() ? "" : r.failures[0]);
  EXPECT_NEAR(r.cell_volume, 1.0, 1e-14);
  EXPECT_NEAR(r.boundary_volume, 1.0, 1e-14);
  EXPECT_EQ(r.interior_faces, 1u);
  EXPECT_EQ(r.exposed_faces, 4u + 4u);  // 2+2 triangles, 4 quads
}

TEST(MeshCheck, InvertedCellFails) {
  VolumeMesh m = testing::two_prism_cube();
  std::swap(m.prisms[0][1], m.prisms[0][2]);
  std::swap(m.prisms[0][4], m.prisms[0][5]);
  CheckResult r = check_mesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r, "prism 0 has a non-positive corner volume"));
}

TEST(MeshCheck, FoldedCornerFails) {
  VolumeMesh m = testing::two_prism_cube();
  m.points[4] = Vec3(0.9, 0.9, 0.05);  // top corner pulled below the others: one bad corner
  EXPECT_FALSE(check_mesh(m).ok);
}

TEST(MeshCheck, MissingBoundaryFaceFails) {
  VolumeMesh m = testing::two_prism_cube();
  m.tris.pop_back();
  m.tri_tags.pop_back();
  CheckResult r = check_mesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r, "is not a listed boundary face"));
}

TEST(MeshCheck, BoundaryFaceWoundWrongFails) {
  VolumeMesh m = testing::two_prism_cube();
  std::swap(m.tris[0][1], m.tris[0][2]);
  EXPECT_TRUE(has(check_mesh(m), "is not wound into the domain"));
}

TEST(MeshCheck, QuadAgainstTwoTrianglesFails) {
  VolumeMesh m = testing::hex_against_triangles();
  CheckResult r = check_mesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r, "faces two triangles (non-conformal interface)"));
}

TEST(MeshCheck, OverlappingCellsFail) {
  VolumeMesh m = testing::two_prism_cube();
  m.prisms.push_back(m.prisms[0]);  // same cell twice: faces used three times
  m.info[static_cast<int>(CellType::prism)].push_back({});
  EXPECT_FALSE(check_mesh(m).ok);
}

TEST(MeshCheck, SurfaceComparison) {
  VolumeMesh m = testing::two_prism_cube();
  std::vector<std::array<Vec3, 3>> wall;
  for (const auto& t : m.tris) wall.push_back({m.points[t[0]], m.points[t[1]], m.points[t[2]]});
  CheckOptions opt;
  opt.surface = &wall;
  CheckResult r = check_mesh(m, opt);
  EXPECT_FALSE(r.ok);  // the wall tag also has quads, which the input has not
  EXPECT_TRUE(has(r, "wall has a quad face"));
  wall.pop_back();
  EXPECT_TRUE(has(check_mesh(m, opt), "wall faces differ from the input surface"));
}

}  // namespace prismesh

namespace prismesh {
namespace {

// The two-prism cube in two steps: prism 0 with its own boundary faces first, then prism 1 and
// the rest appended (as TetGen's cells are after the layers').
struct TwoSteps {
  VolumeMesh whole = testing::two_prism_cube(), first;
  explicit TwoSteps() {
    first = whole;
    first.prisms.resize(1);
    first.info[static_cast<int>(CellType::prism)].resize(1);
    first.tris.clear(), first.tri_tags.clear(), first.quads.clear(), first.quad_tags.clear();
    for (int pass = 0; pass < 2; ++pass)
      for (size_t i = 0; i < whole.tris.size(); ++i)
        if (in_first(whole.tris[i].data(), 3) == (pass == 0)) later_tris.push_back(i);
    for (int pass = 0; pass < 2; ++pass)
      for (size_t i = 0; i < whole.quads.size(); ++i)
        if (in_first(whole.quads[i].data(), 4) == (pass == 0)) later_quads.push_back(i);
    for (size_t i : later_tris)
      if (in_first(whole.tris[i].data(), 3))
        first.tris.push_back(whole.tris[i]), first.tri_tags.push_back(whole.tri_tags[i]);
    for (size_t i : later_quads)
      if (in_first(whole.quads[i].data(), 4))
        first.quads.push_back(whole.quads[i]), first.quad_tags.push_back(whole.quad_tags[i]);
  }
  // Appends what the second step adds: prism 1 and the faces not of prism 0.
  void grow(VolumeMesh& m) const {
    m.add(CellType::prism, whole.prisms[1].data(), {});
    for (size_t i : later_tris)
      if (!in_first(whole.tris[i].data(), 3))
        m.tris.push_back(whole.tris[i]), m.tri_tags.push_back(whole.tri_tags[i]);
    for (size_t i : later_quads)
      if (!in_first(whole.quads[i].data(), 4))
        m.quads.push_back(whole.quads[i]), m.quad_tags.push_back(whole.quad_tags[i]);
  }
  bool in_first(const int* v, int n) const {
    for (int k = 0; k < n; ++k)
      if (std::find(whole.prisms[0].begin(), whole.prisms[0].end(), v[k]) == whole.prisms[0].end())
        return false;
    return true;
  }
  static std::vector<char> open(std::initializer_list<int> points) {
    std::vector<char> o(8, 0);
    for (int v : points) o[v] = 1;
    return o;
  }
  std::vector<size_t> later_tris, later_quads;
};

}  // namespace

TEST(MeshCheckInTwoParts, AgreesWithTheWholeCheck) {
  TwoSteps s;
  for (auto open : {TwoSteps::open({0, 2, 4, 6}), TwoSteps::open({0, 1, 2, 3, 4, 5, 6, 7})}) {
    VolumeMesh m = s.first;
    CheckPart part = check_first(m, open);
    EXPECT_TRUE(part.result.ok) << part.result.failures[0];
    s.grow(m);
    const CheckResult two = check_rest(m, std::move(part)), whole = check_mesh(m);
    EXPECT_TRUE(two.ok) << (two.failures.empty() ? "" : two.failures[0]);
    EXPECT_TRUE(whole.ok);
    EXPECT_EQ(two.interior_faces, whole.interior_faces);
    EXPECT_EQ(two.exposed_faces, whole.exposed_faces);
    EXPECT_NEAR(two.cell_volume, 1.0, 1e-14);
    EXPECT_NEAR(two.boundary_volume, 1.0, 1e-14);
  }
}

TEST(MeshCheckInTwoParts, FaceOnAClosedPointIsJudgedAtOnce) {
  TwoSteps s;
  CheckPart part = check_first(s.first, TwoSteps::open({0, 2, 4}));  // 6 closed
  EXPECT_TRUE(has(part.result, "is not a listed boundary face"));
  // Prism 1 then attaches at the closed point: the part's premise fails, so the whole mesh is
  // checked, and it is valid.
  VolumeMesh m = s.first;
  s.grow(m);
  EXPECT_TRUE(check_rest(m, std::move(part)).ok);
  EXPECT_TRUE(check_mesh(m).ok);
}

TEST(MeshCheckInTwoParts, LaterCellOnAClosedPointIsCheckedWhole) {
  VolumeMesh m = testing::two_prism_cube();
  CheckPart part = check_first(m, {});  // complete and closed
  EXPECT_TRUE(part.result.ok);
  const int tet[4] = {0, 1, 2, 4};  // inside prism 0
  m.add(CellType::tet, tet, {});
  const CheckResult two = check_rest(m, std::move(part)), whole = check_mesh(m);
  EXPECT_FALSE(two.ok);
  EXPECT_EQ(two.failures, whole.failures);  // the whole check, as the tet touches closed points
}

TEST(MeshCheckInTwoParts, LaterCellOnAHandedOnFaceFails) {
  VolumeMesh m = testing::two_prism_cube();
  CheckPart part = check_first(m, std::vector<char>(8, 1));  // every face handed on
  EXPECT_EQ(part.result.interior_faces + part.result.exposed_faces, 0u);
  m.add(CellType::prism, m.prisms[0].data(), {});  // prism 0 again: its faces used thrice
  const CheckResult r = check_rest(m, std::move(part));
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r, "cells") || has(r, "interior face"));
}

TEST(MeshCheckInTwoParts, ChangedEarlierPartIsCheckedWhole) {
  TwoSteps s;
  VolumeMesh m = s.first;
  CheckPart part = check_first(m, TwoSteps::open({0, 2, 4, 6}));
  EXPECT_TRUE(part.result.ok);
  std::swap(m.prisms[0][1], m.prisms[0][2]);  // inverted after its check
  std::swap(m.prisms[0][4], m.prisms[0][5]);
  s.grow(m);
  EXPECT_TRUE(has(check_rest(m, std::move(part)), "prism 0 has a non-positive corner volume"));
}

}  // namespace prismesh

namespace prismesh {

TEST(MeshCheck, CellQualityByKind) {
  VolumeMesh m = testing::two_prism_cube();
  m.points[4] = Vec3(0.2, 0.1, 1);  // skews prism 0 only
  auto& info = m.info[static_cast<int>(CellType::prism)];
  info[0].kind = CellKind::layer, info[1].kind = CellKind::ridge_blend;
  const CheckResult r = check_cells(m);
  const auto& k = r.min_scaled_jacobian_by_kind;
  EXPECT_NEAR(k[static_cast<int>(CellKind::layer)],
              min_scaled_jacobian(m.points, CellType::prism, m.cell(CellType::prism, 0)), 1e-15);
  EXPECT_NEAR(k[static_cast<int>(CellKind::ridge_blend)],
              min_scaled_jacobian(m.points, CellType::prism, m.cell(CellType::prism, 1)), 1e-15);
  EXPECT_LT(k[static_cast<int>(CellKind::layer)], k[static_cast<int>(CellKind::ridge_blend)]);
  EXPECT_EQ(k[static_cast<int>(CellKind::inviscid)], 2);  // none
  EXPECT_EQ(r.min_scaled_jacobian, k[static_cast<int>(CellKind::layer)]);
}

TEST(MeshCheckInTwoParts, WallVerdictOfThePartOnlyWhereNothingChanged) {
  VolumeMesh m = testing::two_prism_cube();
  std::vector<std::array<Vec3, 3>> wall;
  for (const auto& t : m.tris) wall.push_back({m.points[t[0]], m.points[t[1]], m.points[t[2]]});
  auto moved = wall;
  moved[0][0] += Vec3(1e-5, 0, 0);  // off the wall at the cube's weld tolerance (1.7e-9)
  CheckOptions opt;
  opt.surface = &moved;
  CheckPart part = check_first(m, {}, opt);
  EXPECT_TRUE(part.wall_judged);
  const CheckResult same = check_rest(m, part, opt), whole = check_mesh(m, opt);
  EXPECT_TRUE(has(same, "wall faces differ from the input surface"));
  EXPECT_EQ(same.failures, whole.failures);
  // Another input: judged again (only the quads differ from it).
  CheckOptions other;
  other.surface = &wall;
  const CheckResult again = check_rest(m, part, other);
  EXPECT_FALSE(has(again, "wall faces differ"));
  EXPECT_TRUE(has(again, "wall has a quad face"));
  // A point far off widens the extent, so the tolerance: 1e-5 now welds (judged again).
  VolumeMesh far = m;
  far.points.push_back(Vec3(1e6, 0, 0));
  const CheckResult wide = check_rest(far, part, opt);
  EXPECT_FALSE(has(wide, "wall faces differ"));
  EXPECT_EQ(wide.failures, check_mesh(far, opt).failures);
  // The wall tag now farfield: no wall left to compare but the input is not empty.
  VolumeMesh retagged = m;
  retagged.tags[0].kind = BoundaryKind::farfield;
  const CheckResult none = check_rest(retagged, part, opt);
  EXPECT_TRUE(has(none, "0 wall vs"));
  EXPECT_FALSE(has(none, "wall has a quad face"));
}

}  // namespace prismesh
