// prismesh tests — half models against a symmetry plane (issue 19, item 1): an open wall whose
// boundary lies on y = 0 meshes to a valid half (prismesh check, meshcheck) whose symmetry patch
// is exactly planar, with about half the whole body's cells; mirrored back, the half is a valid
// mesh of the whole body whose layers are those of meshing the whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <vector>

#include "core/io/mesh_file.h"
#include "core/io/surface_file.h"
#include "core/mesh_check.h"
#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

std::string shape(const std::string& dir, const std::string& name, const std::string& args) {
  const std::string stl = dir + "/" + name + ".stl";
  EXPECT_EQ(testing::run_command(testing::prismesh_bin() + " shape " + args + " --output " + stl)
                .exit_code,
            0);
  return stl;
}

int tag_of(const VolumeMesh& m, BoundaryKind k) {
  for (const auto& t : m.tags)
    if (t.kind == k) return t.id;
  return -1;
}

// Every corner of the symmetry patch's faces, and how many of them are not exactly on y = 0.
struct Plane {
  size_t corners = 0, off = 0, quads = 0;
};
Plane plane_of(const VolumeMesh& m) {
  const int tag = tag_of(m, BoundaryKind::symmetry_y);
  Plane p;
  auto take = [&](const int* v, int n) {
    for (int k = 0; k < n; ++k) ++p.corners, p.off += m.points[v[k]].y() != 0.0;
  };
  for (size_t f = 0; f < m.tris.size(); ++f)
    if (m.tri_tags[f] == tag) take(m.tris[f].data(), 3);
  for (size_t f = 0; f < m.quads.size(); ++f)
    if (m.quad_tags[f] == tag) take(m.quads[f].data(), 4), ++p.quads;
  return p;
}

// The half mesh and its mirror image about y = 0, joined at the plane's points; the symmetry
// patch becomes interior.
VolumeMesh mirrored_whole(const VolumeMesh& h) {
  VolumeMesh w = h;
  const int sym = tag_of(h, BoundaryKind::symmetry_y);
  std::vector<int> image(h.points.size());
  for (size_t i = 0; i < h.points.size(); ++i) {
    if (h.points[i].y() == 0.0) {
      image[i] = static_cast<int>(i);
      continue;
    }
    image[i] = static_cast<int>(w.points.size());
    Vec3 p = h.points[i];
    p.y() = -p.y();
    w.points.push_back(p);
  }
  // A mirror image reverses orientation: each cell's nodes are reordered to stay positive.
  const std::map<CellType, std::vector<int>> order = {{CellType::tet, {0, 2, 1, 3}},
                                                      {CellType::pyramid, {0, 3, 2, 1, 4}},
                                                      {CellType::prism, {0, 2, 1, 3, 5, 4}},
                                                      {CellType::hex, {0, 3, 2, 1, 4, 7, 6, 5}}};
  for (const auto& [t, o] : order)
    for (size_t c = 0; c < h.count(t); ++c) {
      const int* v = h.cell(t, c);
      std::array<int, 8> n{};
      for (size_t k = 0; k < o.size(); ++k) n[k] = image[v[o[k]]];
      const auto& info = h.info[static_cast<int>(t)];
      w.add(t, n.data(), c < info.size() ? info[c] : CellInfo{});
    }
  w.tris.clear(), w.tri_tags.clear(), w.quads.clear(), w.quad_tags.clear();
  for (size_t f = 0; f < h.tris.size(); ++f) {
    if (h.tri_tags[f] == sym) continue;
    const auto& t = h.tris[f];
    w.tris.push_back(t), w.tri_tags.push_back(h.tri_tags[f]);
    w.tris.push_back({image[t[0]], image[t[2]], image[t[1]]}), w.tri_tags.push_back(h.tri_tags[f]);
  }
  for (size_t f = 0; f < h.quads.size(); ++f) EXPECT_EQ(h.quad_tags[f], sym);
  return w;
}

// The layer prisms' points, sorted, for comparing two meshes' layers.
std::vector<std::array<double, 3>> prism_points(const VolumeMesh& m) {
  std::vector<char> used(m.points.size(), 0);
  for (const auto& c : m.prisms)
    for (int v : c) used[v] = 1;
  std::vector<std::array<double, 3>> p;
  for (size_t i = 0; i < used.size(); ++i)
    if (used[i]) p.push_back({m.points[i].x(), m.points[i].y(), m.points[i].z()});
  std::sort(p.begin(), p.end());
  return p;
}

// Hexes with a face on the plane y = 0 (four corners on it), their first corner past x = x0.
size_t hexes_on_plane(const VolumeMesh& m, double x0) {
  size_t n = 0;
  for (const auto& c : m.hexes) {
    int on = 0;
    for (int v : c) on += m.points[v].y() == 0.0;
    n += on == 4 && m.points[c[0]].x() > x0;
  }
  return n;
}

// The largest distance from a point of `a` to its nearest in `b` (a grid of cells of 1e-3).
double farthest_match(const std::vector<std::array<double, 3>>& a,
                      const std::vector<std::array<double, 3>>& b) {
  constexpr double cell = 1e-3;
  auto key = [](const std::array<double, 3>& x, int dx, int dy, int dz) {
    return std::array<long, 3>{std::lround(std::floor(x[0] / cell)) + dx,
                               std::lround(std::floor(x[1] / cell)) + dy,
                               std::lround(std::floor(x[2] / cell)) + dz};
  };
  std::map<std::array<long, 3>, std::vector<size_t>> grid;
  for (size_t i = 0; i < b.size(); ++i) grid[key(b[i], 0, 0, 0)].push_back(i);
  double worst = 0;
  for (const auto& x : a) {
    double best = 1e300;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(key(x, dx, dy, dz));
          if (it == grid.end()) continue;
          for (size_t j : it->second) {
            double d2 = 0;
            for (int d = 0; d < 3; ++d) d2 += (x[d] - b[j][d]) * (x[d] - b[j][d]);
            best = std::min(best, std::sqrt(d2));
          }
        }
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(HalfModels, HalfSphereIsHalfTheWholeWithAPlanarSymmetryPatch) {
  const std::string dir = testing::temp_dir("half_sphere");
  const std::string half = shape(dir, "half", "sphere half=1 radius=0.5 spacing=0.05");
  const std::string whole = shape(dir, "whole", "sphere radius=0.5 spacing=0.05");
  const YAML::Node h = testing::mesh_and_check(half, dir + "/h.lb8.ugrid", true);
  const YAML::Node w = testing::mesh_and_check(whole, dir + "/w.lb8.ugrid", true);
  ASSERT_TRUE(h && w);
  EXPECT_EQ(h["surface"]["symmetry"]["plane"].as<std::string>(), "y=0");
  EXPECT_TRUE(h["surface"]["symmetry"]["found"].as<bool>());
  const double ratio = h["counts"]["elements"].as<double>() / w["counts"]["elements"].as<double>();
  EXPECT_GT(ratio, 0.45);
  EXPECT_LT(ratio, 0.55);
  EXPECT_DOUBLE_EQ(h["layers"]["area_coverage"].as<double>(), 1.0);
  EXPECT_EQ(testing::read_file(dir + "/h.mapbc"),
            "3\n1 4000 wall\n2 6662 symmetry_y\n3 5000 farfield\n");
  const VolumeMesh m = read_mesh(dir + "/h.lb8.ugrid");
  const Plane p = plane_of(m);
  EXPECT_GT(p.quads, 0u);  // the layers' side faces on the plane
  EXPECT_GT(p.corners, 1000u);
  EXPECT_EQ(p.off, 0u);
  // Nothing of the mesh beyond the plane.
  for (const Vec3& x : m.points) ASSERT_GE(x.y(), 0.0);
}

TEST(HalfModels, MirroredHalfIsTheWholeBodysMesh) {
  const std::string dir = testing::temp_dir("half_mirror");
  const std::string half = shape(dir, "half", "capsule half=1 radius=0.5 length=1 spacing=0.08");
  // The whole body as the half and its mirror image: the same nodes as the half run's own.
  const RawSurface s = read_surface_file(half);
  std::vector<Vec3> pts = s.points;
  std::vector<std::array<int, 3>> tris = s.tris;
  const int n = static_cast<int>(pts.size());
  for (int i = 0; i < n; ++i) pts.push_back(Vec3(pts[i].x(), -pts[i].y(), pts[i].z()));
  for (const auto& t : s.tris) tris.push_back({t[0] + n, t[2] + n, t[1] + n});
  const std::string whole = dir + "/whole.stl";
  write_stl_binary(whole, pts, tris);
  ASSERT_TRUE(testing::mesh_and_check(half, dir + "/h.lb8.ugrid", true));
  const YAML::Node w = testing::mesh_and_check(whole, dir + "/w.lb8.ugrid", true);
  ASSERT_TRUE(w);
  const VolumeMesh joined = mirrored_whole(read_mesh(dir + "/h.lb8.ugrid"));
  const CheckResult r = check_mesh(joined);
  EXPECT_TRUE(r.ok) << (r.failures.empty() ? "" : r.failures[0]);
  // Its layers are the whole run's: the same prism points, but for the curves of the nodes on
  // the plane, which the whole run's normals' solver leaves up to 0.15 deg off it (by node
  // order, not symmetric) and the half's put into it: at most a few thousandths of the layers'
  // height apart.
  const auto a = prism_points(joined), b = prism_points(read_mesh(dir + "/w.lb8.ugrid"));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_LT(farthest_match(a, b), 0.01 * w["layers"]["H"].as<double>());
  EXPECT_EQ(joined.prisms.size(), read_mesh(dir + "/w.lb8.ugrid").prisms.size());
}

// A half sphere's farfield round a half model: its rim on the plane, every point at its radius.
TEST(HalfModels, HalfSphereFarfield) {
  const std::string dir = testing::temp_dir("half_sphere_farfield");
  const std::string half = shape(dir, "half", "sphere half=1 radius=0.5 spacing=0.08");
  const YAML::Node h =
      testing::mesh_and_check(half, dir + "/h.lb8.ugrid", true, "--set farfield.shape=sphere");
  ASSERT_TRUE(h);
  const double R = h["farfield"]["radius"].as<double>();
  const VolumeMesh m = read_mesh(dir + "/h.lb8.ugrid");
  const int far = tag_of(m, BoundaryKind::farfield);
  size_t rim = 0, n = 0;
  for (size_t f = 0; f < m.tris.size(); ++f) {
    if (m.tri_tags[f] != far) continue;
    for (int v : m.tris[f]) {
      const Vec3& x = m.points[v];
      ASSERT_GE(x.y(), 0.0);
      EXPECT_NEAR(x.norm(), R, 1e-9 * R);  // the centre is the body's, at the origin
      rim += x.y() == 0.0, ++n;
    }
  }
  EXPECT_GT(rim, 0u);
  EXPECT_GT(n, 1000u);
  EXPECT_EQ(plane_of(m).off, 0u);
}

// A half box: the convex ridges across the plane (its four edges along y) and the corners of
// its far face; the boundary loop's corners are ridge nodes of the whole box.
TEST(HalfModels, HalfBoxWithRidgesAcrossThePlane) {
  const std::string dir = testing::temp_dir("half_box");
  const std::string stl = shape(dir, "half_box", "box half=1 spacing=0.1");
  const YAML::Node h =
      testing::mesh_and_check(stl, dir + "/h.lb8.ugrid", true, "--set read_surface.symmetry=y=0");
  ASSERT_TRUE(h);
  EXPECT_FALSE(h["surface"]["symmetry"]["found"].as<bool>());
  EXPECT_DOUBLE_EQ(h["layers"]["area_coverage"].as<double>(), 1.0);
  const VolumeMesh m = read_mesh(dir + "/h.lb8.ugrid");
  EXPECT_GT(m.hexes.size(), 0u);  // the ridges' blends
  const Plane p = plane_of(m);
  EXPECT_GT(p.quads, 0u);
  EXPECT_EQ(p.off, 0u);
}

// A half octahedron: four convex ridges lie in the plane (a keel) and four corners of four
// ridges sit on it. The plane cuts their fans and caps along curves it holds: fans of ridges in
// the plane are even (their middle curve in it), and so are the caps' ring sides there.
TEST(HalfModels, HalfOctahedronRidgesAndCornersInThePlane) {
  const std::string dir = testing::temp_dir("half_octahedron");
  const std::string half = shape(dir, "half", "octahedron half=1 spacing=0.04");
  const std::string whole = shape(dir, "whole", "octahedron spacing=0.04");
  // Thick layers: fans of several segments, and caps with rings, at the corners.
  const std::string set = "--set layers.H=0.12 --set layers.fan_aspect=100000";
  const YAML::Node h = testing::mesh_and_check(half, dir + "/h.lb8.ugrid", true, set);
  const YAML::Node w = testing::mesh_and_check(whole, dir + "/w.lb8.ugrid", true, set);
  ASSERT_TRUE(h);
  ASSERT_TRUE(w);
  EXPECT_DOUBLE_EQ(h["layers"]["area_coverage"].as<double>(), 1.0);
  const VolumeMesh m = read_mesh(dir + "/h.lb8.ugrid");
  const Plane p = plane_of(m);
  EXPECT_EQ(p.off, 0u);
  // The in-plane ridges' blend hexes stand on the plane with a face.
  EXPECT_GT(hexes_on_plane(m, -1e300), 0u);
  // Half the whole's layer cells: a little more, as its fans at the plane are even.
  auto layer_cells = [](const YAML::Node& r) {
    return r["counts"]["elements"].as<double>() - r["counts"]["inviscid_tets"].as<double>();
  };
  const double ratio = layer_cells(h) / layer_cells(w);
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 0.52);
  EXPECT_DOUBLE_EQ(w["layers"]["area_coverage"].as<double>(), 1.0);
}

// The half y >= 0 of a prism along x (length 2) whose section is the convex-or-not polygon
// `profile` of (y, z) points from the plane's top point to its bottom one: sides split at
// spacing h, flat ends in rings round the section's centroid, as an OBJ file. The order of the
// points and of each triangle's corners is that of the script that found the case below: it is
// part of TetGen's input, and TetGen's failure there depends on it.
std::string profile_prism(const std::string& path, const std::vector<std::array<double, 2>>& pr,
                          double h) {
  const double L = 2;
  std::vector<Vec3> V;
  std::map<std::array<long long, 3>, int> id;
  std::vector<std::array<int, 3>> T;
  auto v = [&](const Vec3& p) {
    const std::array<long long, 3> k = {std::llround(p.x() * 1e12), std::llround(p.y() * 1e12),
                                        std::llround(p.z() * 1e12)};
    auto [it, fresh] = id.emplace(k, static_cast<int>(V.size()));
    if (fresh) V.push_back(p);
    return it->second;
  };
  std::vector<std::array<double, 2>> loop;
  size_t sides = 0;
  for (size_t s = 0; s < pr.size(); ++s) {
    const auto &a = pr[s], &b = pr[(s + 1) % pr.size()];
    const int n =
        std::max(1, static_cast<int>(std::lround(std::hypot(b[0] - a[0], b[1] - a[1]) / h)));
    for (int j = 0; j < n; ++j)
      loop.push_back({a[0] + (b[0] - a[0]) * j / n, a[1] + (b[1] - a[1]) * j / n});
    if (s + 1 < pr.size()) sides += n;
  }
  const int nx = std::max(1, static_cast<int>(std::lround(L / h)));
  for (size_t i = 0; i < sides; ++i) {
    const auto &p = loop[i], &q = loop[(i + 1) % loop.size()];
    for (int k = 0; k < nx; ++k) {
      const double x0 = L * k / nx, x1 = L * (k + 1) / nx;
      const int a = v({x0, p[0], p[1]}), b = v({x1, p[0], p[1]}), c = v({x1, q[0], q[1]}),
                d = v({x0, q[0], q[1]});
      T.push_back({a, b, c});
      T.push_back({a, c, d});
    }
  }
  double cy = 0, cz = 0;
  for (const auto& p : pr) cy += p[0], cz += p[1];
  cy /= pr.size(), cz /= pr.size();
  const int m = std::max(1, static_cast<int>(std::lround(0.5 / h)));
  for (const double x : {0.0, L}) {
    std::vector<std::vector<int>> ring(m);
    for (int r = 0; r < m; ++r)
      for (const auto& p : loop)
        ring[r].push_back(
            v({x, cy + (p[0] - cy) * (1 - double(r) / m), cz + (p[1] - cz) * (1 - double(r) / m)}));
    const int c = v({x, cy, cz});
    auto add = [&](std::array<int, 3> t) {
      if (x == 0) std::swap(t[0], t[2]);
      T.push_back(t);
    };
    const size_t n = loop.size();
    for (int r = 0; r < m; ++r)
      for (size_t i = 0; i < n; ++i) {
        const auto& A = ring[r];
        if (r + 1 == m) {
          add({A[i], A[(i + 1) % n], c});
          continue;
        }
        const auto& B = ring[r + 1];
        add({A[i], A[(i + 1) % n], B[(i + 1) % n]});
        add({A[i], B[(i + 1) % n], B[i]});
      }
  }
  const Vec3 inner(L / 2, cy, cz);  // outward: away from a point inside
  std::ofstream f(path);
  f.precision(17);
  for (const Vec3& p : V) f << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (auto t : T) {
    const Vec3 &a = V[t[0]], &b = V[t[1]], &c = V[t[2]];
    if ((b - a).cross(c - a).dot((a + b + c) / 3 - inner) < 0) std::swap(t[0], t[2]);
    f << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  return path;
}

// A half prism of star-shaped section: TetGen 1.5 fails on its plane facet given outline first
// (an assertion in recoversubfaces) and fills it given the trace first, which the fill tries
// next (split_fill.h). Valid either way, and the report says why it tried again.
TEST(HalfModels, StarProfilePrismFillsWithThePlaneFacetReordered) {
  const std::string dir = testing::temp_dir("half_star_prism");
  const std::string obj =
      profile_prism(dir + "/star.obj", {{0, 1}, {0.3, 0.2}, {1, 0}, {0.3, -0.2}, {0, -1}}, 0.1);
  const YAML::Node h = testing::mesh_and_check(obj, dir + "/h.lb8.ugrid", true);
  ASSERT_TRUE(h);
  EXPECT_DOUBLE_EQ(h["layers"]["area_coverage"].as<double>(), 1.0);
  EXPECT_EQ(plane_of(read_mesh(dir + "/h.lb8.ugrid")).off, 0u);
  EXPECT_NE(h["fill"]["plane_reordered"].as<std::string>(), "");
}

// A half NACA 0012 wing: its sharp trailing edge (a convex ridge, fanned) meets the plane at the
// root, where the fan's curves lie in the plane; a tip cap with its ridges and corners.
TEST(HalfModels, HalfWingTrailingEdgeMeetsThePlane) {
  const std::string dir = testing::temp_dir("half_wing");
  const std::string half = shape(dir, "half", "wing half=1 chord=1 span=1 spacing=0.1");
  const YAML::Node h = testing::mesh_and_check(half, dir + "/h.lb8.ugrid", true,
                                               "--set read_surface.reference_length=1");
  ASSERT_TRUE(h);
  EXPECT_DOUBLE_EQ(h["layers"]["area_coverage"].as<double>(), 1.0);
  const VolumeMesh m = read_mesh(dir + "/h.lb8.ugrid");
  const Plane p = plane_of(m);
  EXPECT_EQ(p.off, 0u);
  // The trailing edge's blend hexes reach the plane: some of the patch's quads are theirs.
  EXPECT_GT(hexes_on_plane(m, 0.9), 0u);
}

// A half wing-body of boxes: the wing's junction with the fuselage, concave ridges, crosses the
// plane; concave and mixed corners where the junction meets the fuselage's sides.
TEST(HalfModels, HalfWingBodyJunctionMeetsThePlane) {
  const std::string dir = testing::temp_dir("half_wing_body");
  const std::string stl = shape(dir, "half", "wing_body half=1 spacing=0.05");
  const YAML::Node h = testing::mesh_and_check(stl, dir + "/h.lb8.ugrid", true);
  ASSERT_TRUE(h);
  EXPECT_GT(h["layers"]["area_coverage"].as<double>(), 0.95);
  const VolumeMesh m = read_mesh(dir + "/h.lb8.ugrid");
  const Plane p = plane_of(m);
  EXPECT_GT(p.quads, 0u);
  EXPECT_EQ(p.off, 0u);
  const YAML::Node classes = h["classification"]["node_classes"];
  EXPECT_GT(classes["concave_concave_ridge"].as<int>(), 0);
}

// Real CAD: the corpus's wing-body is a half model mirrored about y = 0; its half (the triangles
// on y >= 0) meshes valid, at about half the whole's cells, with the same layer coverage.
TEST(HalfModels, RealCadHalfWingBody) {
  const std::string dir = testing::temp_dir("half_realcad");
  const std::string whole = testing::shared_dir() + "/geometry/realcad/18_wing_body.stl";
  const RawSurface s = read_surface_file(whole);
  std::vector<std::array<int, 3>> half;
  for (const auto& t : s.tris) {
    bool below = false, above = false;
    for (int v : t) below |= s.points[v].y()<0, above |= s.points[v].y()> 0;
    if (above && !below) half.push_back(t);
  }
  ASSERT_EQ(2 * half.size(), s.tris.size());
  const std::string stl = dir + "/half.stl";
  write_stl_binary(stl, s.points, half);
  const YAML::Node h = testing::mesh_and_check(stl, dir + "/h.lb8.ugrid", true);
  const YAML::Node w = testing::mesh_and_check(whole, dir + "/w.lb8.ugrid", true);
  ASSERT_TRUE(h && w);
  const double ratio = h["counts"]["elements"].as<double>() / w["counts"]["elements"].as<double>();
  EXPECT_GT(ratio, 0.45);
  EXPECT_LT(ratio, 0.56);
  EXPECT_NEAR(h["layers"]["area_coverage"].as<double>(), w["layers"]["area_coverage"].as<double>(),
              0.005);
  EXPECT_EQ(plane_of(read_mesh(dir + "/h.lb8.ugrid")).off, 0u);
}

}  // namespace
}  // namespace prismesh
