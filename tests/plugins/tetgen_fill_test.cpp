// prismesh tests — the fill stage with the layer cells checked beside TetGen: on a cube of six
// tets inside a farfield box, the check finished over TetGen's cells agrees with a whole check;
// an envelope TetGen rejects is a clean error while the check is still running; TetGen started
// ahead gives the same mesh as started in run(), and is started again when the envelope changed;
// the reported smallest dihedral angle is that of the tets; TetGen's neighbour claims pair faces
// in the final check but never decide its verdict.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/mesh_check.h"
#include "core/stage.h"

namespace prismesh {
namespace {

std::unique_ptr<Stage> make(const std::string& stage, const std::string& yaml) {
  Params p(YAML::Load(yaml), stage, "test");
  return stage_registry().find(stage)->make(p);
}

// The unit cube at `lo` as the six tets round its main diagonal; its once-used faces, wound out
// of the cube, appended to the envelope.
void add_cube(Context& ctx, const Vec3& lo) {
  VolumeMesh& M = ctx.mesh;
  const int base = static_cast<int>(M.points.size());
  for (int k = 0; k < 8; ++k) M.points.push_back(lo + Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
  for (auto [a, b] : {std::pair{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}}) {
    int t[4] = {base, base + a, base + b, base + 7};
    if (orient3d(M.points[t[0]], M.points[t[1]], M.points[t[2]], M.points[t[3]]) < 0)
      std::swap(t[2], t[3]);
    M.add(CellType::tet, t, {1, CellKind::layer, -1});
  }
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> seen;
  for (size_t i = M.tets.size() - 6; i < M.tets.size(); ++i)
    for (const auto& f : faces(CellType::tet)) {
      std::array<int, 3> c = {M.tets[i][f[0]], M.tets[i][f[1]], M.tets[i][f[2]]}, k = c;
      std::sort(k.begin(), k.end());
      seen[k].first++, seen[k].second = c;
    }
  for (const auto& [k, e] : seen)
    if (e.first == 1) ctx.envelope.push_back(e.second);
  ctx.holes.push_back(lo + Vec3::Constant(0.5));
}

Context cube_in_box(const std::string& farfield = "{D: 1, L: 0.5}") {
  Context ctx;
  std::ostringstream quiet;
  ctx.log = &quiet;
  add_cube(ctx, Vec3(0, 0, 0));
  ctx.reference_length = 1, ctx.bbox_lo = Vec3(0, 0, 0), ctx.bbox_hi = Vec3(1, 1, 1);
  make("farfield", farfield)->run(ctx);
  ctx.log = &std::cerr;
  return ctx;
}

}  // namespace

TEST(TetgenFill, CheckBesideTetgenAgreesWithAWholeCheck) {
  Context ctx = cube_in_box();
  std::ostringstream log;
  ctx.log = &log;
  make("tetgen_fill", "{}")->run(ctx);
  ASSERT_TRUE(ctx.checked.started);
  EXPECT_GT(ctx.mesh.tets.size(), 6u);
  const CheckResult whole = check_mesh(ctx.mesh);
  const CheckResult two = check_rest(ctx.mesh, std::move(ctx.checked));
  ASSERT_TRUE(whole.ok) << whole.failures[0];
  EXPECT_TRUE(two.ok) << (two.failures.empty() ? "" : two.failures[0]);
  EXPECT_EQ(two.interior_faces, whole.interior_faces);
  EXPECT_EQ(two.exposed_faces, whole.exposed_faces);
  EXPECT_NEAR(two.cell_volume, 27.0, 1e-9);  // the box [-1, 2]^3
  EXPECT_NEAR(two.boundary_volume, 27.0, 1e-9);
  EXPECT_GT(two.neighbour_pairs, 0u);                  // TetGen's neighbours paired its faces
  EXPECT_LT(two.neighbour_pairs, two.interior_faces);  // the envelope's faces were indexed
}

// TetGen's neighbour claims only save the final check work: claims that are wrong, or a mesh
// they no longer fit, give check_mesh's verdict and messages.
TEST(TetgenFill, NeighbourClaimsNeverDecideTheVerdict) {
  Context ctx = cube_in_box();
  std::ostringstream log;
  ctx.log = &log;
  make("tetgen_fill", "{}")->run(ctx);
  const CheckResult whole = check_mesh(ctx.mesh);
  ASSERT_TRUE(whole.ok);
  const CheckPart part = ctx.checked;
  auto& nb0 = part.tet_neighbours;
  ASSERT_EQ(nb0.size(), ctx.mesh.tets.size() - 6);
  // A pair of tets (i, corner k) and (j, its corner facing i).
  size_t i = 0;
  int k = 0;
  while (nb0[i][k] < 0) k = (k + 1) % 4, i += k == 0;
  const int j = nb0[i][k];
  int back = 0;
  while (nb0[j][back] != static_cast<int>(i)) ++back;

  {  // a claim pointing at the wrong tet: no pairing at all, the same verdict and counts
    CheckPart wrong = part;
    wrong.tet_neighbours[i][k] = (j + 1) % static_cast<int>(nb0.size());
    const CheckResult r = check_rest(ctx.mesh, wrong);
    EXPECT_TRUE(r.ok) << r.failures[0];
    EXPECT_EQ(r.neighbour_pairs, 0u);
    EXPECT_EQ(r.interior_faces, whole.interior_faces);
  }
  {  // a shared face claimed by neither side: judged with the boundary faces, still interior
    CheckPart unclaimed = part;
    unclaimed.tet_neighbours[i][k] = -1, unclaimed.tet_neighbours[j][back] = -1;
    const CheckResult r = check_rest(ctx.mesh, unclaimed);
    EXPECT_TRUE(r.ok) << r.failures[0];
    EXPECT_GT(r.neighbour_pairs, 0u);
    EXPECT_EQ(r.interior_faces, whole.interior_faces);
    EXPECT_EQ(r.exposed_faces, whole.exposed_faces);
  }
  {  // claims that fit, and an interior face they pair listed as boundary: check_mesh's failure
    VolumeMesh open = ctx.mesh;
    const auto& t = open.tets[6 + i];
    std::array<int, 3> face;
    for (int c = 0, n = 0; c < 4; ++c)
      if (c != k) face[n++] = t[c];
    open.tris.push_back(face), open.tri_tags.push_back(open.tri_tags.back());
    const CheckResult r = check_rest(open, part), w = check_mesh(open);
    ASSERT_FALSE(w.ok);
    ASSERT_FALSE(r.ok);
    EXPECT_EQ(r.failures, w.failures);
  }
  {  // a tet taken away after the claims were made: check_mesh's failure, word for word
    VolumeMesh broken = ctx.mesh;
    broken.tets.erase(broken.tets.begin() + 6 + static_cast<long>(j));
    broken.info[static_cast<int>(CellType::tet)].pop_back();
    CheckPart stale = part;
    stale.tet_neighbours.pop_back();
    const CheckResult r = check_rest(broken, stale), w = check_mesh(broken);
    ASSERT_FALSE(w.ok);
    ASSERT_FALSE(r.ok);
    EXPECT_EQ(r.failures, w.failures);
  }
}

// A tet's smallest dihedral angle in degrees, edge by edge: the angle between the two other
// vertices projected off the edge.
double smallest_dihedral(const std::vector<Vec3>& P, const std::array<int, 4>& t) {
  double best = 180;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      std::vector<int> o;
      for (int m = 0; m < 4; ++m)
        if (m != i && m != j) o.push_back(m);
      const Vec3 e = (P[t[j]] - P[t[i]]).normalized();
      Vec3 u = P[t[o[0]]] - P[t[i]], v = P[t[o[1]]] - P[t[i]];
      u -= e * e.dot(u), v -= e * e.dot(v);
      best = std::min(best, std::acos(u.dot(v) / (u.norm() * v.norm())) * 180 / M_PI);
    }
  return best;
}

TEST(TetgenFill, ReportsTheSmallestDihedralAngleOfItsTets) {
  Context ctx = cube_in_box();
  std::ostringstream log;
  ctx.log = &log;
  make("tetgen_fill", "{min_dihedral: 20}")->run(ctx);
  double worst = 180;
  long below = 0;
  for (size_t i = 6; i < ctx.mesh.tets.size(); ++i) {  // after the cube's own six
    const double d = smallest_dihedral(ctx.mesh.points, ctx.mesh.tets[i]);
    worst = std::min(worst, d), below += d < 20;
  }
  EXPECT_LT(worst, 60.0);
  EXPECT_NEAR(std::stod(ctx.report["fill"]["min_dihedral_deg"].dump()), worst, 1e-6);
  EXPECT_NE(log.str().find("(" + std::to_string(below) + " below 20"), std::string::npos)
      << log.str();
}

namespace {

// The fill's error on `ctx`, or "" if it filled.
std::string fill_error(Context& ctx) {
  std::ostringstream log;
  ctx.log = &log;
  try {
    make("tetgen_fill", "{}")->run(ctx);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TetgenFill, RejectedEnvelopeIsACleanErrorWhileTheCheckRuns) {
  Context ctx = cube_in_box();
  add_cube(ctx, Vec3(0.5, 0.5, 0.5));  // a second cube through the first
  const std::string e = fill_error(ctx);
  EXPECT_NE(e.find("TetGen failed"), std::string::npos) << "filled round crossing cubes: " << e;
}

namespace {

// The cube in a box 20 out (L = 2) filled by the stage with `yaml`, its log in `log`; the first
// shell point's mesh id (after the cube's and the box's points) in `first_shell`.
Context filled_box(const std::string& yaml, std::ostringstream& log, size_t& first_shell) {
  Context ctx = cube_in_box("{D: 20, L: 2}");
  ctx.log = &log;
  first_shell = 8 + ctx.farfield.points.size();
  make("tetgen_fill", yaml)->run(ctx);
  return ctx;
}

// The final check of a filled box: valid, and the box [-20, 21]^3 whole.
CheckResult check_box(Context& ctx) {
  CheckResult c = check_rest(ctx.mesh, std::move(ctx.checked));
  EXPECT_TRUE(c.ok) << c.failures[0];
  EXPECT_NEAR(c.cell_volume, 41.0 * 41 * 41, 1e-6);
  return c;
}

}  // namespace

// The sizing shells are mesh points TetGen fills round, numbered after the farfield box's; without
// them (grading 0) it fills the same region from the envelope and the box alone. Both are
// whole, valid meshes of the box.
TEST(TetgenFill, SizingShellsBecomeMeshPoints) {
  for (const char* grading : {"0.9", "0"}) {
    std::ostringstream log;
    size_t first_shell = 0;
    Context ctx = filled_box(std::string("{grading: ") + grading + "}", log, first_shell);
    ASSERT_TRUE(check_box(ctx).ok);
    const long shells = static_cast<long>(ctx.report["fill"]["shell_points"].number());
    if (std::string(grading) == "0") {
      EXPECT_EQ(shells, 0);
      continue;
    }
    // Mean envelope edge about 1.2, so one shell about 4 x 1.2 / 0.9 = 5.4 out (the next, 21.6,
    // is past the box): every one of its points that far from the cube, on a face of its box.
    ASSERT_GT(shells, 8);
    // Those too near a cut face are left out of the mesh (plane_cut.h).
    const long kept =
        shells - static_cast<long>(ctx.report["fill"]["dropped_free_points"].number());
    ASSERT_GT(kept, 8);
    // The smoothing after TetGen may move a few off it to mend a tet (fill_smoothing.h).
    std::map<long, long> d;
    for (long k = 0; k < kept; ++k) {
      const Vec3& p = ctx.mesh.points[first_shell + k];
      const Vec3 out = (ctx.bbox_lo - p).cwiseMax(p - ctx.bbox_hi);
      ++d[std::lround(out.maxCoeff() * 1e6)];
    }
    const auto shell = std::max_element(
        d.begin(), d.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    EXPECT_GT(shell->second, 0.9 * static_cast<double>(kept));
    EXPECT_GT(shell->first, 4000000);
    EXPECT_LT(shell->first, 7000000);
    EXPECT_LE(kept - shell->second,
              static_cast<long>(ctx.report["fill"]["smoothed_points"].number()));
  }
}

// With a sizing shell the fill is two TetGen calls at once (cut by a plane here, which balances
// them better than the first shell, fill_parts.h), the shell's points corners of tets on both of
// its sides; the two fills meet face to face (one valid mesh of the box). Without the split, one
// call: a valid mesh of the same box.
TEST(TetgenFill, TwoPartsMakeOneValidMesh) {
  for (const char* split : {"true", "false"}) {
    std::ostringstream log;
    size_t first_shell = 0;
    Context ctx = filled_box(std::string("{grading: 0.9, split: ") + split + "}", log, first_shell);
    const bool two = std::string(split) == "true";
    EXPECT_EQ(ctx.report["fill"]["tetgen_parts_s"].size(), two ? 2u : 1u);
    EXPECT_EQ(log.str().find("in 2 parts") != std::string::npos, two) << log.str();
    // Tets inside and outside the shell's box (about 5.4 out) at one of its points.
    const Vec3& p = ctx.mesh.points[first_shell];
    const double d = ((ctx.bbox_lo - p).cwiseMax(p - ctx.bbox_hi)).maxCoeff();
    int inside = 0, outside = 0;
    for (size_t i = 6; i < ctx.mesh.tets.size(); ++i) {
      const auto& t = ctx.mesh.tets[i];
      if (std::find(t.begin(), t.end(), static_cast<int>(first_shell)) == t.end()) continue;
      Vec3 c = Vec3::Zero();
      for (int v : t) c += ctx.mesh.points[v] / 4;
      (((ctx.bbox_lo - c).cwiseMax(c - ctx.bbox_hi)).maxCoeff() < d ? inside : outside)++;
    }
    EXPECT_GT(inside, 0);
    EXPECT_GT(outside, 0);
    const CheckResult c = check_box(ctx);
    ASSERT_TRUE(c.ok);
    EXPECT_EQ(c.exposed_faces, ctx.farfield.triangles.size()) << "the cut left no face open";
  }
}

// The shipped default grades the fill with shells (0.2: the first about 4 x 1.2 / 0.2 = 24 out,
// inside a box 40 out): a valid mesh with shell points, where grading 0 has none.
TEST(TetgenFill, SizingShellsAreOnByDefault) {
  Context ctx = cube_in_box("{D: 40, L: 5}");
  std::ostringstream log;
  ctx.log = &log;
  make("tetgen_fill", "{}")->run(ctx);
  const CheckResult c = check_rest(ctx.mesh, std::move(ctx.checked));
  ASSERT_TRUE(c.ok) << c.failures[0];
  EXPECT_GT(ctx.report["fill"]["shell_points"].number(), 8);
}

// Layers through the farfield are named for what they are, not as TetGen's self-intersection.
TEST(TetgenFill, AnEnvelopeThroughTheFarfieldIsNamed) {
  Context ctx = cube_in_box();         // the box is [-1, 2]^3
  add_cube(ctx, Vec3(1.5, 1.5, 1.5));  // a second cube out through its corner
  const std::string e = fill_error(ctx);
  EXPECT_NE(e.find("reaches the farfield box"), std::string::npos) << e;
}

// A farfield so far out that TetGen's default tolerance (1e-8 of its box) would merge the cube's
// corners: the fill lowers TetGen's -T and meshes the whole box valid.
TEST(TetgenFill, AFarfieldFarFromTheWallKeepsTheEnvelopesPoints) {
  Context ctx = cube_in_box("{D: 5e7, L: 2e7}");
  std::ostringstream log;
  ctx.log = &log;
  make("tetgen_fill", "{}")->run(ctx);
  EXPECT_NE(ctx.report["fill"]["switches"].dump().find('T'), std::string::npos);
  const CheckResult c = check_rest(ctx.mesh, std::move(ctx.checked));
  ASSERT_TRUE(c.ok) << c.failures[0];
  EXPECT_NEAR(c.cell_volume / std::pow(1e8 + 1, 3), 1, 1e-12);  // the box [-5e7, 5e7 + 1]^3
}

// Values that would have TetGen run out of memory or never end are refused up front.
TEST(TetgenFill, FillsTooFineForTetgenAreRefused) {
  EXPECT_THROW(make("tetgen_fill", "{size_scale: 0.1}"), InputError);
  EXPECT_NO_THROW(make("tetgen_fill", "{size_scale: 0.5}"));
  Context ctx = cube_in_box();
  std::ostringstream log;
  ctx.log = &log;
  try {
    make("farfield", "{D: 1, L: 0.005}")->run(ctx);  // 600^3 cells of L^3
    FAIL() << "a farfield this fine was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("L = 0.005 is too small for the box"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(make("farfield", "{D: 1, L: 0.05}")->run(ctx));  // 60^3
}

namespace {

// The cube shrunk about its centre: the same envelope faces on moved points.
void shrink(Context& ctx) {
  for (auto& p : ctx.mesh.points) p = Vec3::Constant(0.5) + 0.9 * (p - Vec3::Constant(0.5));
}

void expect_same_mesh(const Context& a, const Context& b) {
  EXPECT_EQ(a.mesh.points, b.mesh.points);
  EXPECT_EQ(a.mesh.tets, b.mesh.tets);
  EXPECT_EQ(a.mesh.tris, b.mesh.tris);
}

}  // namespace

TEST(TetgenFill, StartedAheadGivesTheSameMesh) {
  Context plain = cube_in_box(), ahead = cube_in_box();
  std::ostringstream log;
  plain.log = ahead.log = &log;
  make("tetgen_fill", "{}")->run(plain);
  auto stage = make("tetgen_fill", "{}");
  stage->ahead(ahead);
  stage->run(ahead);
  EXPECT_NE(log.str().find("(started ahead)"), std::string::npos) << log.str();
  EXPECT_EQ(ahead.report["fill"]["started_ahead"].dump(), "true");
  EXPECT_GT(ahead.mesh.tets.size(), 6u);
  expect_same_mesh(ahead, plain);
}

TEST(TetgenFill, AnEnvelopeChangedAfterTheStartIsFilledAgain) {
  Context plain = cube_in_box(), ahead = cube_in_box();
  std::ostringstream log;
  plain.log = ahead.log = &log;
  shrink(plain);
  make("tetgen_fill", "{}")->run(plain);
  auto stage = make("tetgen_fill", "{}");
  stage->ahead(ahead);
  shrink(ahead);
  stage->run(ahead);
  EXPECT_NE(log.str().find("(restarted: the envelope changed"), std::string::npos) << log.str();
  EXPECT_EQ(ahead.report["fill"]["started_ahead"].dump(), "false");
  expect_same_mesh(ahead, plain);
  const CheckResult whole = check_mesh(ahead.mesh);
  ASSERT_TRUE(whole.ok) << whole.failures[0];
  EXPECT_NEAR(whole.cell_volume, 27.0, 1e-9);
}

}  // namespace prismesh
