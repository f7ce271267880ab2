// prismesh — volume mesh validator.
#include "core/mesh_check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/face_index.h"

namespace prismesh {
namespace {

std::string cell_name(const VolumeMesh& m, long g) {
  const auto [t, i] = cell_of(m, g);
  return std::string(name(t)) + " " + std::to_string(i);
}

std::string face_name(const std::array<int, 4>& c) {
  std::ostringstream s;
  s << "face (" << c[0] << " " << c[1] << " " << c[2];
  if (c[3] >= 0) s << " " << c[3];
  s << ")";
  return s.str();
}

}  // namespace

CheckResult check_mesh(const VolumeMesh& m, const CheckOptions& opt) {
  CheckResult r;
  const auto& p = m.points;
  const long np = static_cast<long>(p.size());
  if (m.cell_count() == 0) r.fail("mesh has no cells");

  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& x : p) {
    if (!finite(x)) {
      r.fail("non-finite point coordinate");
      return r;
    }
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const Vec3 ref = p.empty() ? Vec3::Zero() : Vec3(0.5 * (lo + hi));

  // 1. Corner Jacobians; cell volumes by the divergence theorem.
  long g = 0;
  double cell_sum = 0;
  for (int t = 0; t < cell_type_count; ++t) {
    CellType ct = static_cast<CellType>(t);
    const int nn = cell_nodes(ct);
    for (size_t i = 0; i < m.count(ct); ++i, ++g) {
      const int* v = m.cell(ct, i);
      bool bad_index = false;
      for (int k = 0; k < nn; ++k) bad_index |= v[k] < 0 || v[k] >= np;
      if (bad_index) {
        r.fail(cell_name(m, g) + " has a vertex index out of range");
        continue;
      }
      double sj = min_scaled_jacobian(p, ct, v);
      r.min_scaled_jacobian = std::min(r.min_scaled_jacobian, sj);
      if (!(min_corner_det(p, ct, v) > 0))
        r.fail(cell_name(m, g) + " has a non-positive corner volume (scaled Jacobian " +
               std::to_string(sj) + ")");
      cell_sum += cell_volume(p, ct, v, ref);
    }
  }
  r.cell_volume = cell_sum;
  if (!r.ok) return r;

  // 2-3. Conformity and boundary: every face is used by one cell and one listed boundary face,
  // or by two cells wound oppositely.
  for (const auto& t : m.tris)
    for (int v : t)
      if (v < 0 || v >= np) {
        r.fail("listed boundary triangle has a vertex index out of range");
        return r;
      }
  for (const auto& q : m.quads)
    for (int v : q)
      if (v < 0 || v >= np) {
        r.fail("listed boundary quad has a vertex index out of range");
        return r;
      }
  std::vector<std::array<int, 4>> exposed_quads;
  std::vector<std::array<int, 4>> exposed_tri_keys;
  double boundary_sum = 0;
  FaceIndex index(m, true);
  index.for_each_group([&](const FaceRec* f, int count) {
    int cells = 0, listed = 0;
    for (int k = 0; k < count; ++k) (f[k].owner >= 0 ? cells : listed)++;
    const FaceRec& a = f[0];
    if (cells == 2 && listed == 0) {
      ++r.interior_faces;
      if (!opposite(f[0].cycle, f[1].cycle))
        r.fail(face_name(a.cycle) + " shared by " + cell_name(m, f[0].owner) + " and " +
               cell_name(m, f[1].owner) + " is not wound oppositely (overlap or twist)");
    } else if (cells == 1 && listed == 1) {
      ++r.exposed_faces;
      if (a.size() == 4)
        exposed_quads.push_back(a.cycle);
      else
        exposed_tri_keys.push_back(face_key(a.cycle));
      const FaceRec& b = f[1];
      if (!opposite(a.cycle, b.cycle))
        r.fail("boundary " + face_name(b.cycle) + " is not wound into the domain");
      boundary_sum -= face_volume(p, b.cycle.data(), b.size(), ref);
    } else if (cells == 1 && listed == 0) {
      r.fail("exposed " + face_name(a.cycle) + " of " + cell_name(m, a.owner) +
             " is not a listed boundary face (boundary not closed)");
      if (a.size() == 4)
        exposed_quads.push_back(a.cycle);
      else
        exposed_tri_keys.push_back(face_key(a.cycle));
    } else if (cells == 0) {
      r.fail("listed boundary " + face_name(a.cycle) + " belongs to no cell" +
             (listed > 1 ? " and is listed twice" : ""));
    } else if (cells == 2) {
      r.fail("listed boundary " + face_name(a.cycle) + " is an interior face");
    } else {
      r.fail(face_name(a.cycle) + " is used by " + std::to_string(cells) + " cells");
    }
  });
  // An exposed quad against two exposed triangles is the non-conformal interface of Fig. 3.
  std::sort(exposed_tri_keys.begin(), exposed_tri_keys.end());
  for (const auto& q : exposed_quads) {
    for (int s = 0; s < 2; ++s) {
      auto t1 = face_key({q[s], q[s + 1], q[(s + 2) % 4], -1});
      auto t2 = face_key({q[s], q[(s + 2) % 4], q[(s + 3) % 4], -1});
      if (std::binary_search(exposed_tri_keys.begin(), exposed_tri_keys.end(), t1) &&
          std::binary_search(exposed_tri_keys.begin(), exposed_tri_keys.end(), t2))
        r.fail("quad " + face_name(q) + " faces two triangles (non-conformal interface)");
    }
  }
  r.boundary_volume = boundary_sum;

  // 4. Volume balance.
  double scale = std::max(std::abs(cell_sum), std::abs(boundary_sum));
  if (!(std::abs(cell_sum - boundary_sum) <= opt.volume_tolerance * scale))
    r.fail("cell volumes sum to " + std::to_string(cell_sum) + " but the boundary encloses " +
           std::to_string(boundary_sum));

  // 5. Wall faces equal the input triangles (after welding within the tolerance).
  if (opt.surface) {
    double tol = opt.surface_tolerance * (hi - lo).norm();
    auto q = [&](const Vec3& x) {
      return std::array<long long, 3>{std::llround(x.x() / tol), std::llround(x.y() / tol),
                                      std::llround(x.z() / tol)};
    };
    using TriKey = std::array<std::array<long long, 3>, 3>;
    auto key = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
      TriKey k = {q(a), q(b), q(c)};
      std::sort(k.begin(), k.end());
      return k;
    };
    std::vector<TriKey> wall, input;
    for (size_t i = 0; i < m.tris.size(); ++i) {
      const BoundaryTag* t = m.tag(m.tri_tags[i]);
      if (t && t->kind == BoundaryKind::wall)
        wall.push_back(key(p[m.tris[i][0]], p[m.tris[i][1]], p[m.tris[i][2]]));
    }
    for (size_t i = 0; i < m.quads.size(); ++i) {
      const BoundaryTag* t = m.tag(m.quad_tags[i]);
      if (t && t->kind == BoundaryKind::wall) r.fail("wall has a quad face; the input has none");
    }
    for (const auto& t : *opt.surface) input.push_back(key(t[0], t[1], t[2]));
    std::sort(wall.begin(), wall.end());
    std::sort(input.begin(), input.end());
    if (wall != input) {
      std::vector<TriKey> diff;
      std::set_symmetric_difference(wall.begin(), wall.end(), input.begin(), input.end(),
                                    std::back_inserter(diff));
      r.fail("wall faces differ from the input surface: " + std::to_string(wall.size()) +
             " wall vs " + std::to_string(input.size()) + " input triangles, " +
             std::to_string(diff.size()) + " unmatched");
    }
  }
  return r;
}

}  // namespace prismesh
