// prismesh — volume mesh validator.
#include "core/mesh_check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/face_index.h"
#include "core/parallel.h"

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

  // 1. Corner Jacobians; cell volumes by the divergence theorem. In fixed chunks of the global
  // cell order (threads), combined in order: the same sums and messages for any thread count.
  constexpr size_t chunk = 1 << 16;
  const size_t total = m.cell_count();
  struct Part {
    double min_sj = 1, volume = 0;
    std::vector<std::string> failures;
  };
  std::vector<Part> parts(range_count(total, chunk));
  parallel_ranges(total, chunk, [&](size_t c, size_t begin, size_t end_) {
    Part& part = parts[c];
    long g = static_cast<long>(begin);
    const long end = static_cast<long>(end_);
    while (g < end) {
      auto [ct, i] = cell_of(m, g);
      const int nn = cell_nodes(ct);
      for (; i < m.count(ct) && g < end; ++i, ++g) {
        const int* v = m.cell(ct, i);
        bool bad_index = false;
        for (int k = 0; k < nn; ++k) bad_index |= v[k] < 0 || v[k] >= np;
        if (bad_index) {
          if (part.failures.size() < 20)
            part.failures.push_back(cell_name(m, g) + " has a vertex index out of range");
          continue;
        }
        const double sj = min_scaled_jacobian(p, ct, v);
        part.min_sj = std::min(part.min_sj, sj);
        if (!(min_corner_det(p, ct, v) > 0) && part.failures.size() < 20)
          part.failures.push_back(cell_name(m, g) + " has a non-positive corner volume (scaled " +
                                  "Jacobian " + std::to_string(sj) + ")");
        part.volume += cell_volume(p, ct, v, ref);
      }
    }
  });
  double cell_sum = 0;
  for (const Part& part : parts) {
    r.min_scaled_jacobian = std::min(r.min_scaled_jacobian, part.min_sj);
    cell_sum += part.volume;
    for (const auto& f : part.failures) r.fail(f);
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
  // Face groups in fixed chunks of buckets (threads), combined in order like the cells.
  FaceIndex index(m, true);
  struct Faces {
    std::vector<std::array<int, 4>> exposed_quads, exposed_tri_keys;
    double boundary = 0;
    size_t interior = 0, exposed = 0;
    std::vector<std::string> failures;
    void fail(const std::string& s) {
      if (failures.size() < 20) failures.push_back(s);
    }
  };
  std::vector<Faces> face_parts(range_count(index.buckets(), chunk));
  parallel_ranges(index.buckets(), chunk, [&](size_t c, size_t b0, size_t b1) {
    Faces& P = face_parts[c];
    index.for_each_group(
        [&](const FaceRec* f, int count) {
          int cells = 0, listed = 0;
          for (int k = 0; k < count; ++k) (f[k].owner >= 0 ? cells : listed)++;
          const FaceRec& a = f[0];
          if (cells == 2 && listed == 0) {
            ++P.interior;
            if (!opposite(f[0].cycle, f[1].cycle))
              P.fail(face_name(a.cycle) + " shared by " + cell_name(m, f[0].owner) + " and " +
                     cell_name(m, f[1].owner) + " is not wound oppositely (overlap or twist)");
          } else if (cells == 1 && listed == 1) {
            ++P.exposed;
            if (a.size() == 4)
              P.exposed_quads.push_back(a.cycle);
            else
              P.exposed_tri_keys.push_back(face_key(a.cycle));
            const FaceRec& b = f[1];
            if (!opposite(a.cycle, b.cycle))
              P.fail("boundary " + face_name(b.cycle) + " is not wound into the domain");
            P.boundary -= face_volume(p, b.cycle.data(), b.size(), ref);
          } else if (cells == 1 && listed == 0) {
            P.fail("exposed " + face_name(a.cycle) + " of " + cell_name(m, a.owner) +
                   " is not a listed boundary face (boundary not closed)");
            if (a.size() == 4)
              P.exposed_quads.push_back(a.cycle);
            else
              P.exposed_tri_keys.push_back(face_key(a.cycle));
          } else if (cells == 0) {
            P.fail("listed boundary " + face_name(a.cycle) + " belongs to no cell" +
                   (listed > 1 ? " and is listed twice" : ""));
          } else if (cells == 2) {
            P.fail("listed boundary " + face_name(a.cycle) + " is an interior face");
          } else {
            P.fail(face_name(a.cycle) + " is used by " + std::to_string(cells) + " cells");
          }
        },
        b0, b1);
  });
  std::vector<std::array<int, 4>> exposed_quads, exposed_tri_keys;
  double boundary_sum = 0;
  for (const Faces& P : face_parts) {
    r.interior_faces += P.interior, r.exposed_faces += P.exposed, boundary_sum += P.boundary;
    exposed_quads.insert(exposed_quads.end(), P.exposed_quads.begin(), P.exposed_quads.end());
    exposed_tri_keys.insert(exposed_tri_keys.end(), P.exposed_tri_keys.begin(),
                            P.exposed_tri_keys.end());
    for (const auto& f : P.failures) r.fail(f);
  }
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
