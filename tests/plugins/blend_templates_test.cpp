// prismesh tests — blend templates on in-code fixtures: groups and fan normals per node, the
// elements each template emits (exact counts on the cube), and a valid, conformal layer mesh.
#include <gtest/gtest.h>

#include <map>

#include "core/errors.h"
#include "core/geometry/node_normal.h"
#include "core/pipeline.h"
#include "tests/fixtures/fan_fixture.h"
#include "tests/fixtures/layer_run.h"

namespace prismesh {
namespace {

std::map<CellKind, std::array<long, cell_type_count>> census(const VolumeMesh& M) {
  std::map<CellKind, std::array<long, cell_type_count>> c;
  for (int t = 0; t < cell_type_count; ++t)
    for (const auto& i : M.info[t]) c[i.kind][t]++;
  return c;
}

// Groups a template of this class gives a node (Sec. 3).
int expected_groups(NodeClass c, int convex) {
  switch (c) {
    case NodeClass::convex_convex_ridge:
    case NodeClass::dual_convex_corner:
    case NodeClass::non_lipschitz:
    case NodeClass::mostly_concave_corner:
      return 2;
    case NodeClass::pure_convex_corner:
      return convex;
    case NodeClass::complex_corner:
      return 2;  // two convex ridges share the fan
    default:
      return 1;  // single normal; a cusp may split to 2 when one is not visible
  }
}

}  // namespace

class CubeTemplates : public ::testing::TestWithParam<std::string> {};

// Unit cube, 4x4 quads per face, N = 3: every count follows from the fan size.
TEST_P(CubeTemplates, ExactElementCounts) {
  const std::string ridge = GetParam();
  Context ctx = testing::run_layers(testing::cube(4), "cube_" + ridge, "{h1: 0.004, N: 3, H: 0.3}",
                                    "{convex_convex_ridge: " + ridge + "}");
  ASSERT_EQ(testing::layer_mesh_problem(ctx), "");
  const Json* chains = ctx.report.find("layers")->find("fans")->find("chains_by_segments");
  ASSERT_EQ(chains->size(), 1u) << "one fan size along all 12 ridge chains";
  const int seg = std::stoi(chains->members()[0].first);
  EXPECT_EQ(chains->members()[0].second.number(), 12);
  if (ridge == "single_hex") {
    EXPECT_EQ(seg, 1);
  } else {
    EXPECT_EQ(seg, 2);  // 90 degrees x H 0.3 / edge ~0.29
  }
  const int N = 3, ridge_edges = 48, corners = 8;
  auto c = census(ctx.mesh);
  const int P = static_cast<int>(CellType::prism), X = static_cast<int>(CellType::hex),
            Y = static_cast<int>(CellType::pyramid), T = static_cast<int>(CellType::tet);
  EXPECT_EQ(c[CellKind::layer][P], 6 * 32 * N);
  // Ridge stacks: per fan segment a prism in layer 1, hexes above, the layer-N hexes kept.
  EXPECT_EQ(c[CellKind::ridge_blend][P], ridge_edges * seg);
  EXPECT_EQ(c[CellKind::ridge_blend][X], ridge_edges * seg * (N - 1));
  // Corner caps: the polygon has 3 fans of seg segments: 3 seg triangles from the centroid.
  EXPECT_EQ(c[CellKind::corner_blend][T], corners * 3 * seg);
  EXPECT_EQ(c[CellKind::corner_blend][P], corners * 3 * seg * (N - 1));
  // Each layer-N hex's exposed quad capped by a pyramid: none split into 5 pyramids and 2 tets.
  EXPECT_EQ(c[CellKind::outer_split][Y], ridge_edges * seg);
  EXPECT_EQ(c[CellKind::outer_split][T], 0);
  // Normals: 1 group on faces, 2 on ridges, 3 at corners; fan curves seg - 1 per ridge node.
  auto set =
      OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(ctx.surface, prop::normal_set);
  auto cls =
      OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(ctx.surface, prop::node_class);
  std::vector<int> curves_at(ctx.surface.n_vertices(), 0);
  for (int b : ctx.curves.base) curves_at[b]++;
  for (auto v : ctx.surface.vertices()) {
    const int groups = static_cast<int>(set[v].curves.size());
    if (cls[v] == NodeClass::normal) {
      EXPECT_EQ(curves_at[v.idx()], 1);
    }
    if (cls[v] == NodeClass::convex_convex_ridge) {
      EXPECT_EQ(groups, 2);
      EXPECT_EQ(curves_at[v.idx()], 2 + (seg - 1));
    }
    if (cls[v] == NodeClass::pure_convex_corner) {
      EXPECT_EQ(groups, 3);
      EXPECT_EQ(curves_at[v.idx()], 3 + 3 * (seg - 1) + 1);  // groups, 3 fans, cap centre
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Ridges, CubeTemplates, ::testing::Values("fan", "single_hex"));

// A template's own keys (normals.templates.<class>): the fan's width halves the outer blend
// cells' width, so the cube's chains get finer fans, still one size along all 12 and valid.
TEST(TemplateParameters, FanWidthRefinesTheFans) {
  int segments[2] = {0, 0};
  int k = 0;
  for (const char* width : {"1", "0.5"}) {
    Context ctx = testing::run_layers(
        testing::cube(4), std::string("cube_width_") + width, "{h1: 0.004, N: 3, H: 0.3}",
        std::string("{convex_convex_ridge: {template: fan, width: ") + width + "}}");
    ASSERT_EQ(testing::layer_mesh_problem(ctx), "") << width;
    const Json* chains = ctx.report.find("layers")->find("fans")->find("chains_by_segments");
    ASSERT_EQ(chains->size(), 1u) << width;
    segments[k++] = std::stoi(chains->members()[0].first);
  }
  EXPECT_EQ(segments[0], 2);
  EXPECT_GE(segments[1], 3);
  EXPECT_LE(segments[1], 4);
}

// Fans are capped where the first-layer blend cells would be slivers: on cube edges 0.25 long
// at h1 = 5e-4 such a cell's aspect ratio is above 1600 at any segment angle, so a bound of 500
// leaves one segment across 90 degrees (the nearest to the best angle), while the outer layer
// alone asks for two.
TEST(FanAspect, CapsTheFanWhereFirstLayerBlendsWouldBeSlivers) {
  for (const char* aspect : {"500", "1e6"}) {
    Context ctx =
        testing::run_layers(testing::cube(4), std::string("cube_aspect_") + aspect,
                            std::string("{h1: 0.0005, N: 5, H: 0.3, fan_aspect: ") + aspect + "}");
    ASSERT_EQ(testing::layer_mesh_problem(ctx), "") << aspect;
    const Json* fans = ctx.report.find("layers")->find("fans");
    const Json* chains = fans->find("chains_by_segments");
    ASSERT_EQ(chains->size(), 1u) << "one fan size on all 12 ridge chains";
    const bool capped = std::string(aspect) == "500";
    EXPECT_EQ(chains->members()[0].first, capped ? "1" : "2") << aspect;
    EXPECT_EQ(fans->find("chains_capped_for_aspect")->number(), capped ? 12 : 0) << aspect;
  }
}

// Each node-class fixture made a closed body: the layer mesh over it is valid and conformal, and
// the centre node has the groups its class's template gives.
TEST(PlateauFixtures, EveryHandledClassGivesAValidConformalLayerMesh) {
  std::set<NodeClass> seen;
  for (const auto& f : testing::class_fixtures()) {
    SurfaceMesh m = testing::plateau(f.z);
    const std::string nm = std::string("plateau_") + name(f.cls);
    Context ctx;
    try {
      ctx = testing::run_layers(m, nm, "{h1: 0.001, N: 4, H: 0.02}");
    } catch (const Error& e) {
      ADD_FAILURE() << name(f.cls) << ": " << e.what();
      continue;
    }
    EXPECT_EQ(testing::layer_mesh_problem(ctx), "") << name(f.cls);
    auto set =
        OpenMesh::getProperty<OpenMesh::VertexHandle, NormalSet>(ctx.surface, prop::normal_set);
    auto cls =
        OpenMesh::getProperty<OpenMesh::VertexHandle, NodeClass>(ctx.surface, prop::node_class);
    auto kind = OpenMesh::getProperty<OpenMesh::EdgeHandle, EdgeKind>(ctx.surface, prop::edge_kind);
    for (auto v : ctx.surface.vertices()) {
      seen.insert(cls[v]);
      int cx = 0;
      for (auto e : ctx.surface.ve_range(v)) cx += kind[e] == EdgeKind::convex_ridge;
      const int groups = static_cast<int>(set[v].curves.size());
      const int want = expected_groups(cls[v], cx);
      // Two groups whose directions barely differ become one where it sees every face.
      const bool may_merge = cls[v] == NodeClass::convex_cusp ||
                             cls[v] == NodeClass::convex_concave_ridge || want == 2;
      if (may_merge && groups == 1) {
        std::vector<Vec3> fn;
        for (auto f : ctx.surface.vf_range(v))
          fn.push_back(face_normal(ctx.surface, f).normalized());
        EXPECT_GE(visibility(set[v].directions[0], fn), 0.1) << name(cls[v]) << " in " << nm;
      } else {
        EXPECT_EQ(groups, want) << name(cls[v]) << " in " << nm;
      }
    }
  }
  // The fixtures exercise every class (the cube adds the pure convex corner).
  for (NodeClass c :
       {NodeClass::complex_corner, NodeClass::normal, NodeClass::convex_cusp,
        NodeClass::concave_cusp, NodeClass::convex_convex_ridge, NodeClass::convex_concave_ridge,
        NodeClass::concave_concave_ridge, NodeClass::pure_concave_corner,
        NodeClass::mostly_concave_corner, NodeClass::dual_convex_corner, NodeClass::non_lipschitz})
    EXPECT_TRUE(seen.count(c)) << name(c);
}

// The one table of defaults names a registered template of the right class for every class,
// and a registered template is either some class's default or an alternative to it.
TEST(TemplateChoice, EveryClassHasARegisteredDefault) {
  std::vector<std::pair<std::string, Params>> none;
  const TemplateChoice t = choose_templates(none);
  for (int c = 0; c < node_class_count; ++c) {
    const NodeClass cls = static_cast<NodeClass>(c);
    const auto* e = template_registry().find(default_template(cls));
    ASSERT_NE(e, nullptr) << name(cls);
    EXPECT_EQ(e->make.cls, cls) << e->name;
    EXPECT_NE(t.of(cls), nullptr) << name(cls);
    EXPECT_EQ(t.names[c], e->name);
  }
  for (const auto* e : template_registry().sorted())
    EXPECT_EQ(e->name.rfind(std::string(name(e->make.cls)) + "/", 0), 0u) << e->name;
}

TEST(TemplateChoice, UnknownTemplateOrClassFailsAtLoad) {
  auto err = [](const std::string& t) {
    try {
      Pipeline::parse(
          "stages:\n  - read_surface: {input: x.stl}\n  - classify\n  - normals: {templates: " + t +
              "}\n",
          "p.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // The error lists the class's templates as registered.
  std::string valid;
  for (const auto* e : template_registry().sorted())
    if (e->make.cls == NodeClass::convex_convex_ridge)
      valid += e->name.substr(std::string("convex_convex_ridge/").size()) + ", ";
  EXPECT_NE(valid.find("fan, "), std::string::npos);
  EXPECT_NE(
      err("{convex_convex_ridge: spline}")
          .find("no blend template 'spline' for convex_convex_ridge (valid: " + valid + "refuse)"),
      std::string::npos);
  EXPECT_NE(err("{ridge: fan}").find("unknown node class 'ridge'"), std::string::npos);
  // A template's keys are checked like a stage's, with the file line.
  const std::string typo = err("{convex_convex_ridge: {template: fan, widht: 2}}");
  EXPECT_NE(typo.find("p.yaml:4"), std::string::npos) << typo;
  EXPECT_NE(typo.find("unknown key 'widht'"), std::string::npos) << typo;
  EXPECT_NE(typo.find("valid: template, width, max_segments"), std::string::npos) << typo;
  EXPECT_NE(err("{convex_convex_ridge: {width: -1}}")
                .find("normals.templates.convex_convex_ridge.width must be between 0.01 and 100"),
            std::string::npos);
}

}  // namespace prismesh

namespace prismesh {

// Wide fans (H large against the edge): the sphere cap lays rings of points inside the polygon
// instead of one centroid fan; both caps are valid and conformal and emit a tet per triangle.
TEST(CornerCaps, SphereCapRingsVersusCentroidFan) {
  long tets[2] = {0, 0};
  int k = 0;
  for (const char* cap : {"centroid_cap", "sphere_cap"}) {
    Context ctx = testing::run_layers(testing::cube(4), std::string("cube_cap_") + cap,
                                      "{h1: 0.1, N: 3, H: 0.9}",
                                      std::string("{pure_convex_corner: ") + cap + "}");
    ASSERT_EQ(testing::layer_mesh_problem(ctx), "") << cap;
    const Json* chains = ctx.report.find("layers")->find("fans")->find("chains_by_segments");
    const int seg = std::stoi(chains->members()[0].first);
    EXPECT_GE(seg, 4);
    auto caps = OpenMesh::getProperty<OpenMesh::VertexHandle, Cap>(ctx.surface, prop::cap);
    long triangles = 0;
    for (auto v : ctx.surface.vertices()) triangles += static_cast<long>(caps[v].triangles.size());
    for (const auto& i : ctx.mesh.info[static_cast<int>(CellType::tet)])
      tets[k] += i.kind == CellKind::corner_blend;
    EXPECT_EQ(tets[k], triangles) << cap;
    if (k == 0) {
      EXPECT_EQ(triangles, 8 * 3 * seg);
    }
    ++k;
  }
  EXPECT_GT(tets[1], tets[0]) << "the sphere cap has inner rings";
}

}  // namespace prismesh

namespace prismesh {
namespace {

// A sharp wedge along y (apex edge at x = 0, 8 deg included angle, back face at x = 1), its long
// faces split in n strips: the apex ridge turns 172 deg, the end caps' ridges 90 deg.
SurfaceMesh wedge(int n) {
  std::vector<Vec3> p;
  const double t = std::tan(4 * M_PI / 180);
  for (int j = 0; j <= n; ++j) {
    const double y = double(j) / n;
    p.push_back({0, y, 0}), p.push_back({1, y, t}), p.push_back({1, y, -t});
  }
  std::vector<std::array<int, 3>> f;
  for (int j = 0; j < n; ++j) {
    const int a = 3 * j, b = 3 * (j + 1);
    for (int s = 0; s < 3; ++s) {  // sides apex-top, top-bottom (back), bottom-apex
      const int u = s, w = (s + 1) % 3;
      f.push_back({a + u, b + u, b + w}), f.push_back({a + u, b + w, a + w});
    }
  }
  f.push_back({0, 1, 2}), f.push_back({3 * n, 3 * n + 2, 3 * n + 1});
  return testing::from_triangulation(p, f);
}

}  // namespace

// A corner whose polygon of fans is very uneven (the apex ridge's fan in many segments, the end
// caps' in one): the sphere cap's rings must keep every corner of the polygon, or a ring cuts
// across one inside the next ring's point there and the corner's tets overlap (the catalog
// wing's trailing-edge root at fan_aspect 5000 did; here the old rings gave 40-120 inverted
// cells, which reduction could not mend, and the corners lost their layers).
TEST(CornerCaps, UnevenFansGiveAFoldFreeCap) {
  for (const char* aspect : {"1200", "1800", "2400"}) {
    Context ctx =
        testing::run_layers(wedge(10), std::string("wedge_cap_") + aspect,
                            std::string("{h1: 0.001, N: 20, H: 5, fan_aspect: ") + aspect + "}");
    EXPECT_EQ(testing::layer_mesh_problem(ctx), "") << "fan_aspect " << aspect;
    const Json* chains = ctx.report.find("layers")->find("fans")->find("chains_by_segments");
    int most = 0;
    for (const auto& [seg, n] : chains->members()) most = std::max(most, std::stoi(seg));
    EXPECT_GE(most, 8) << "the apex fan is fine";
    long corner_tets = 0;
    for (const auto& i : ctx.mesh.info[static_cast<int>(CellType::tet)])
      corner_tets += i.kind == CellKind::corner_blend;
    EXPECT_GT(corner_tets, 4 * most) << "the caps have rings";
    const Json& coll = *ctx.report.find("collisions");
    EXPECT_EQ(coll.find("invalid_cells_first_round")->number(), 0) << "fan_aspect " << aspect;
    EXPECT_EQ(coll.find("nodes_stopped")->number(), 0) << "fan_aspect " << aspect;
  }
}

}  // namespace prismesh
