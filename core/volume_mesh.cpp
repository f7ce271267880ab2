// prismesh — volume mesh element tables and geometry.
#include "core/volume_mesh.h"

#include <algorithm>
#include <limits>

namespace prismesh {

int cell_nodes(CellType t) {
  static const int n[] = {4, 5, 6, 8};
  return n[static_cast<int>(t)];
}

const char* name(CellType t) {
  static const char* n[] = {"tet", "pyramid", "prism", "hex"};
  return n[static_cast<int>(t)];
}

const char* name(CellKind k) {
  static const char* n[] = {"layer",        "ridge_blend", "cusp_blend",
                            "corner_blend", "outer_split", "inviscid"};
  return n[static_cast<int>(k)];
}

void VolumeMesh::clear() {
  points.clear(), tets.clear(), pyramids.clear(), prisms.clear(), hexes.clear();
  for (auto& i : info) i.clear();
  tris.clear(), tri_tags.clear(), quads.clear(), quad_tags.clear(), tags.clear();
}

size_t VolumeMesh::count(CellType t) const {
  switch (t) {
    case CellType::tet:
      return tets.size();
    case CellType::pyramid:
      return pyramids.size();
    case CellType::prism:
      return prisms.size();
    case CellType::hex:
      return hexes.size();
  }
  return 0;
}

const int* VolumeMesh::cell(CellType t, size_t i) const {
  switch (t) {
    case CellType::tet:
      return tets[i].data();
    case CellType::pyramid:
      return pyramids[i].data();
    case CellType::prism:
      return prisms[i].data();
    case CellType::hex:
      return hexes[i].data();
  }
  return nullptr;
}

void VolumeMesh::add(CellType t, const int* v, CellInfo ci) {
  switch (t) {
    case CellType::tet:
      tets.push_back({v[0], v[1], v[2], v[3]});
      break;
    case CellType::pyramid:
      pyramids.push_back({v[0], v[1], v[2], v[3], v[4]});
      break;
    case CellType::prism:
      prisms.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
      break;
    case CellType::hex:
      hexes.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
      break;
  }
  info[static_cast<int>(t)].push_back(ci);
}

const std::vector<Corner>& corners(CellType t) {
  static const std::vector<Corner> tet = {{0, 1, 2, 3}};
  static const std::vector<Corner> pyr = {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}};
  static const std::vector<Corner> pri = {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                          {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
  static const std::vector<Corner> hex = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                          {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
  static const std::array<const std::vector<Corner>*, cell_type_count> all = {&tet, &pyr, &pri,
                                                                              &hex};
  return *all[static_cast<int>(t)];
}

const std::vector<std::array<int, 4>>& faces(CellType t) {
  static const std::vector<std::array<int, 4>> tet = {
      {0, 2, 1, -1}, {0, 1, 3, -1}, {1, 2, 3, -1}, {0, 3, 2, -1}};
  static const std::vector<std::array<int, 4>> pyr = {
      {0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}};
  static const std::vector<std::array<int, 4>> pri = {
      {0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  static const std::vector<std::array<int, 4>> hex = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                      {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  static const std::array<const std::vector<std::array<int, 4>>*, cell_type_count> all = {
      &tet, &pyr, &pri, &hex};
  return *all[static_cast<int>(t)];
}

static double corner_det(const std::vector<Vec3>& p, const int* n, const Corner& c, double* scale) {
  const Vec3& o = p[n[c.v]];
  Vec3 a = p[n[c.a]] - o, b = p[n[c.b]] - o, d = p[n[c.c]] - o;
  double det = a.dot(b.cross(d));
  if (scale) *scale = a.norm() * b.norm() * d.norm();
  return det;
}

// A tet's one corner (corners(tet)) without the corner loop, and its volume as that corner's
// determinant / 6 (the divergence sum's value, without its four faces): TetGen's tets are most
// cells the check judges, so their pass is kept lean.
static double tet_det(const std::vector<Vec3>& p, const int* n, double* scale) {
  const Vec3& o = p[n[0]];
  const Vec3 a = p[n[1]] - o, b = p[n[2]] - o, c = p[n[3]] - o;
  if (scale) *scale = a.norm() * b.norm() * c.norm();
  return a.dot(b.cross(c));
}

CornerQuality corner_quality(const std::vector<Vec3>& p, CellType t, const int* nodes) {
  if (t == CellType::tet) {
    double s = 0;
    const double det = tet_det(p, nodes, &s);
    return {det, s > 0 ? det / s : -1.0};
  }
  CornerQuality q{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (const Corner& c : corners(t)) {
    double s = 0;
    const double det = corner_det(p, nodes, c, &s);
    q.min_det = std::min(q.min_det, det);
    q.min_scaled = std::min(q.min_scaled, s > 0 ? det / s : -1.0);
  }
  return q;
}

double min_scaled_jacobian(const std::vector<Vec3>& p, CellType t, const int* nodes) {
  return corner_quality(p, t, nodes).min_scaled;
}

double min_corner_det(const std::vector<Vec3>& p, CellType t, const int* nodes) {
  double worst = std::numeric_limits<double>::infinity();
  for (const Corner& c : corners(t)) worst = std::min(worst, corner_det(p, nodes, c, nullptr));
  return worst;
}

double face_volume(const std::vector<Vec3>& p, const int* f, int n, const Vec3& ref) {
  auto tri = [&](int a, int b, int c) {
    return (p[a] - ref).dot((p[b] - ref).cross(p[c] - ref)) / 6.0;
  };
  if (n == 3) return tri(f[0], f[1], f[2]);
  int s = static_cast<int>(std::min_element(f, f + 4) - f);
  int a = f[s], b = f[(s + 1) % 4], c = f[(s + 2) % 4], d = f[(s + 3) % 4];
  return tri(a, b, c) + tri(a, c, d);
}

double cell_volume(const std::vector<Vec3>& p, CellType t, const int* nodes, const Vec3& ref) {
  if (t == CellType::tet) return tet_det(p, nodes, nullptr) / 6;
  double v = 0;
  for (const auto& f : faces(t)) {
    int n = f[3] < 0 ? 3 : 4;
    int g[4];
    for (int k = 0; k < n; ++k) g[k] = nodes[f[k]];
    v += face_volume(p, g, n, ref);
  }
  return v;
}

namespace {

// Each kind's FUN3D code and name, in the enum's order.
struct KindInfo {
  BoundaryKind kind;
  int code;
  const char* name;
};
constexpr KindInfo kinds[] = {{BoundaryKind::wall, 4000, "wall"},
                              {BoundaryKind::farfield, 5000, "farfield"},
                              {BoundaryKind::inlet, 7011, "inlet"},
                              {BoundaryKind::outlet, 7012, "outlet"},
                              {BoundaryKind::symmetry_x, 6661, "symmetry_x"},
                              {BoundaryKind::symmetry_y, 6662, "symmetry_y"},
                              {BoundaryKind::symmetry_z, 6663, "symmetry_z"}};

const KindInfo& kind_info(BoundaryKind k) { return kinds[static_cast<int>(k)]; }

}  // namespace

int mapbc_code(BoundaryKind k) { return kind_info(k).code; }

const char* name(BoundaryKind k) { return kind_info(k).name; }

BoundaryKind kind_of_mapbc(long long code) {
  for (const KindInfo& k : kinds)
    if (code == k.code) return k.kind;
  return BoundaryKind::wall;
}

BoundaryKind kind_of_name(const std::string& n) {
  for (const KindInfo& k : kinds)
    if (n == k.name) return k.kind;
  return BoundaryKind::wall;
}

}  // namespace prismesh
