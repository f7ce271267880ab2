// prismesh — surface validation.
#include "plugins/read_surface/surface_checks.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "core/errors.h"
#include "core/geometry/crossing_triangles.h"
#include "core/geometry/intersect.h"
#include "core/union_find.h"

namespace prismesh {
namespace {

// Welds points closer than tol: a hash grid of cells 4 tol wide, a point searched for in the
// cells its tol-ball meets (mostly one to four), its own cell first, each cell's points in
// the order they came (first occurrence wins: deterministic). Repeated vertices (every STL
// vertex comes once per triangle) are found in the own cell at once.
std::vector<int> weld(const std::vector<Vec3>& pts, double tol, std::vector<Vec3>& out) {
  std::vector<int> map(pts.size());
  struct Cell {
    int first, last;  // the cell's points, linked by `next`
  };
  std::unordered_map<long long, Cell> grid;
  std::vector<int> next;
  grid.reserve(pts.size() / 2);
  out.reserve(pts.size() / 2);
  next.reserve(pts.size() / 2);
  const double size = tol > 0 ? 4 * tol : 1.0;  // with tol 0, exact repeats only (any size)
  auto cell = [&](double x) { return static_cast<long long>(std::floor(x / size)); };
  auto key = [](long long i, long long j, long long k) {
    return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
  };
  for (size_t n = 0; n < pts.size(); ++n) {
    const Vec3& p = pts[n];
    const long long ci = cell(p.x()), cj = cell(p.y()), ck = cell(p.z());
    int found = -1;
    auto search = [&](long long i, long long j, long long k) {
      auto it = grid.find(key(i, j, k));
      if (it == grid.end()) return;
      for (int q = it->second.first; q >= 0; q = next[q])
        if ((out[q] - p).norm() <= tol) {
          found = q;
          return;
        }
    };
    search(ci, cj, ck);
    for (long long i = cell(p.x() - tol); i <= cell(p.x() + tol) && found < 0; ++i)
      for (long long j = cell(p.y() - tol); j <= cell(p.y() + tol) && found < 0; ++j)
        for (long long k = cell(p.z() - tol); k <= cell(p.z() + tol) && found < 0; ++k)
          if (i != ci || j != cj || k != ck) search(i, j, k);
    if (found < 0) {
      found = static_cast<int>(out.size());
      out.push_back(p);
      next.push_back(-1);
      auto [it, fresh] = grid.try_emplace(key(ci, cj, ck), Cell{found, found});
      if (!fresh) next[it->second.last] = found, it->second.last = found;
    }
    map[n] = found;
  }
  return map;
}

// Compressed rows: row r holds the items i with row_of(i) == r, in the order of i.
struct Rows {
  std::vector<int> start, item;
  template <class RowOf>
  Rows(int rows, int items, RowOf row_of) : start(rows + 1, 0), item(items) {
    for (int i = 0; i < items; ++i) ++start[row_of(i) + 1];
    for (int r = 0; r < rows; ++r) start[r + 1] += start[r];
    std::vector<int> at(start.begin(), start.end() - 1);
    for (int i = 0; i < items; ++i) item[at[row_of(i)]++] = i;
  }
};

// The triangles of each shell.
std::vector<std::vector<int>> by_shell(const CheckedSurface& S) {
  std::vector<std::vector<int>> out(S.shell_count);
  for (size_t t = 0; t < S.shell.size(); ++t) out[S.shell[t]].push_back(static_cast<int>(t));
  return out;
}

// No physical wall reaches 1e30 in any unit; near 1e100 squared lengths and volumes overflow a
// double, and the weld and area checks with them (a 1e300 vertex was "zero-area").
constexpr double max_coordinate = 1e30;

// Every vertex finite and within max_coordinate; the bounding box of the used vertices.
Box checked_box(const RawSurface& raw) {
  for (size_t t = 0; t < raw.tris.size(); ++t)
    for (int v : raw.tris[t])
      if (!finite(raw.points[v]))
        throw InputError(raw.where(t), "non-finite (NaN or infinite) vertex coordinate");
      else if (raw.points[v].cwiseAbs().maxCoeff() > max_coordinate)
        throw InputError(raw.where(t),
                         "vertex coordinate beyond 1e30 in magnitude (areas and "
                         "volumes would overflow): " +
                             to_string(raw.points[v]));
  Box box = Box::empty();
  for (const auto& t : raw.tris)
    for (int v : t) box.extend(raw.points[v]);
  return box;
}

// The triangles on the welded points (no zero-area one), and into S.points the used points in
// first-use order.
std::vector<std::array<int, 3>> welded_triangles(const RawSurface& raw, double tol, double diag,
                                                 CheckedSurface& S) {
  std::vector<Vec3> welded;
  std::vector<int> map = weld(raw.points, tol, welded);
  std::vector<std::array<int, 3>> tris;
  tris.reserve(raw.tris.size());
  for (size_t t = 0; t < raw.tris.size(); ++t) {
    std::array<int, 3> w = {map[raw.tris[t][0]], map[raw.tris[t][1]], map[raw.tris[t][2]]};
    const double area2 = triangle_normal(welded[w[0]], welded[w[1]], welded[w[2]]).norm();
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2] || !(area2 > 1e-14 * diag * diag))
      throw InputError(raw.where(t),
                       "zero-area (degenerate) triangle at " + to_string(welded[w[0]]));
    tris.push_back(w);
  }
  std::vector<int> used(welded.size(), -1);
  for (auto& t : tris)
    for (int& v : t) {
      if (used[v] < 0) {
        used[v] = static_cast<int>(S.points.size());
        S.points.push_back(welded[v]);
      }
      v = used[v];
    }
  return tris;
}

struct EdgeUse {
  int a, b, tri;
  bool forward;
};

// Every triangle's edges as (smaller vertex, larger vertex, triangle), in that order: rows by
// the smaller vertex, each row (a vertex's few edges) sorted.
std::vector<EdgeUse> sorted_edge_uses(const std::vector<std::array<int, 3>>& tris, int nv) {
  const int nt = static_cast<int>(tris.size());
  std::vector<EdgeUse> uses(3 * static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      int a = tris[t][k], b = tris[t][(k + 1) % 3];
      uses[3 * t + k] = {std::min(a, b), std::max(a, b), t, a < b};
    }
  const Rows rows(nv, 3 * nt, [&](int u) { return uses[u].a; });
  std::vector<EdgeUse> sorted;
  sorted.reserve(uses.size());
  for (int v = 0; v < nv; ++v) {
    const size_t from = sorted.size();
    for (int r = rows.start[v]; r < rows.start[v + 1]; ++r) sorted.push_back(uses[rows.item[r]]);
    std::sort(sorted.begin() + from, sorted.end(), [](const EdgeUse& x, const EdgeUse& y) {
      return x.b != y.b ? x.b < y.b : x.tri < y.tri;
    });
  }
  return sorted;
}

// Each edge used by exactly two triangles, in opposite directions; joins the triangles across
// each edge in `uf` (the shells).
void check_edges(const RawSurface& raw, CheckedSurface& S, const std::vector<EdgeUse>& uses,
                 UnionFind& uf, bool open_ok) {
  long open = 0;
  size_t first_open = 0;
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    const EdgeUse& e = uses[i];
    auto at = [&] { return to_string(S.points[e.a]) + "-" + to_string(S.points[e.b]); };
    if (j - i == 1) {
      if (open++ == 0) first_open = i;
      if (open_ok) {
        S.open_edges.push_back(e.forward ? std::array<int, 2>{e.a, e.b}
                                         : std::array<int, 2>{e.b, e.a});
        S.open_edge_tri.push_back(e.tri);
      }
    } else if (j - i > 2) {
      throw InputError(raw.where(e.tri), "non-manifold edge " + at() + " shared by " +
                                             std::to_string(j - i) + " triangles");
    } else {
      if (uses[i].forward == uses[i + 1].forward)
        throw InputError(raw.where(uses[i + 1].tri),
                         "inconsistent orientation: this triangle and the one at " +
                             raw.where(e.tri) + " run edge " + at() + " the same way");
      uf.join(uses[i].tri, uses[i + 1].tri);
    }
    i = j;
  }
  if (open > 0 && !open_ok) {
    const EdgeUse& e = uses[first_open];
    throw InputError(raw.where(e.tri), "surface is open: " + std::to_string(open) +
                                           " boundary edges, e.g. " + to_string(S.points[e.a]) +
                                           "-" + to_string(S.points[e.b]));
  }
}

// The link of each vertex must be one cycle (one fan of triangles).
void check_vertex_links(const std::string& path, const CheckedSurface& S,
                        const std::vector<std::array<int, 3>>& tris) {
  const int nv = static_cast<int>(S.points.size()), nt = static_cast<int>(tris.size());
  const Rows corners(nv, 3 * nt, [&](int c) { return tris[c / 3][c % 3]; });
  std::vector<std::array<int, 2>> L;
  for (int v = 0; v < nv; ++v) {
    L.clear();
    for (int r = corners.start[v]; r < corners.start[v + 1]; ++r) {
      const int t = corners.item[r] / 3, k = corners.item[r] % 3;
      L.push_back({tris[t][(k + 1) % 3], tris[t][(k + 2) % 3]});
    }
    std::sort(L.begin(), L.end());
    size_t steps = 0;
    int cur = L[0][0];
    do {
      auto it = std::lower_bound(L.begin(), L.end(), std::array<int, 2>{cur, -1});
      if (it == L.end() || (*it)[0] != cur) break;
      cur = (*it)[1];
      ++steps;
    } while (cur != L[0][0] && steps <= L.size());
    if (steps != L.size())
      throw InputError(path, "non-manifold vertex at " + to_string(S.points[v]) +
                                 " (two or more triangle fans meet there)");
  }
}

// Shells numbered by their first triangle; a shell enclosing negative volume about `ref` is
// inverted and flipped.
void orient_shells(CheckedSurface& S, std::vector<std::array<int, 3>>& tris, UnionFind& uf,
                   const Vec3& ref) {
  const int nt = static_cast<int>(tris.size());
  S.shell.assign(nt, -1);
  std::vector<int> root_shell(nt, -1);
  for (int t = 0; t < nt; ++t) {
    int r = uf.find(t);
    if (root_shell[r] < 0) root_shell[r] = S.shell_count++;
    S.shell[t] = root_shell[r];
  }
  const auto shell_tris = by_shell(S);
  for (int s = 0; s < S.shell_count; ++s) {
    double vol = 0;
    for (int t : shell_tris[s])
      vol += (S.points[tris[t][0]] - ref)
                 .dot((S.points[tris[t][1]] - ref).cross(S.points[tris[t][2]] - ref));
    if (vol < 0) {
      S.flipped_shells.push_back(s);
      for (int t : shell_tris[s]) std::swap(tris[t][1], tris[t][2]);
    }
  }
}

}  // namespace

// By solid angles.
double winding(const std::vector<Vec3>& P, const std::vector<std::array<int, 3>>& T,
               const std::vector<int>& tris, const Vec3& x) {
  double w = 0;
  for (int t : tris) {
    Vec3 a = P[T[t][0]] - x, b = P[T[t][1]] - x, c = P[T[t][2]] - x;
    double la = a.norm(), lb = b.norm(), lc = c.norm();
    double num = a.dot(b.cross(c));
    double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    w += 2 * std::atan2(num, den);
  }
  return w / (4 * M_PI);
}

CheckedSurface check_topology(const RawSurface& raw, const SurfaceCheckOptions& opt) {
  const Box box = checked_box(raw);
  const double diag = (box.hi - box.lo).norm();
  if (!(diag > 0)) throw InputError(raw.path, "all vertices coincide");
  CheckedSurface S;
  std::vector<std::array<int, 3>> tris = welded_triangles(raw, opt.weld_tolerance * diag, diag, S);
  UnionFind uf(static_cast<int>(tris.size()));
  check_edges(raw, S, sorted_edge_uses(tris, static_cast<int>(S.points.size())), uf, opt.open_ok);
  if (!S.open_edges.empty()) {
    S.tris = std::move(tris);
    return S;
  }
  check_vertex_links(raw.path, S, tris);
  orient_shells(S, tris, uf, 0.5 * (box.lo + box.hi));
  S.tris = std::move(tris);
  return S;
}

void check_placement(const RawSurface& raw, const CheckedSurface& S,
                     const SurfaceCheckOptions& opt) {
  const auto shell_tris = by_shell(S);
  // Self-intersections, within and between shells: the first crossing pair is reported.
  if (opt.self_intersection)
    for (const auto& pr : crossing_triangles(S.points, S.tris, true)) {
      std::string what = S.shell[pr[0]] == S.shell[pr[1]]
                             ? "self-intersecting surface"
                             : "shells " + std::to_string(S.shell[pr[0]] + 1) + " and " +
                                   std::to_string(S.shell[pr[1]] + 1) + " intersect";
      throw InputError(raw.where(pr[0]), what + ": this triangle crosses the one at " +
                                             raw.where(pr[1]) + " near " +
                                             to_string(S.points[S.tris[pr[0]][0]]));
    }
  // Nested shells: the flow domain is outside every shell. A few corners of each shell spread
  // through it are tested (winding numbers) against every shell whose box holds them: all inside
  // is nesting, some inside and some outside is an intersection the test above did not see (it
  // is off, or the shells only touch).
  std::vector<Box> box(S.shell_count, Box::empty());
  for (size_t t = 0; t < S.tris.size(); ++t)
    for (int v : S.tris[t]) box[S.shell[t]].extend(S.points[v]);
  auto contains = [](const Box& b, const Vec3& x) {
    return (x.array() >= b.lo.array()).all() && (x.array() <= b.hi.array()).all();
  };
  constexpr size_t samples = 8;
  for (int a = 0; a < S.shell_count; ++a) {
    const std::vector<int>& ta = shell_tris[a];
    for (int b = 0; b < S.shell_count; ++b) {
      if (a == b || !box[b].overlaps(box[a])) continue;
      size_t inside = 0, tested = 0;
      for (size_t k = 0; k < samples && k < ta.size(); ++k, ++tested) {
        const Vec3& x = S.points[S.tris[ta[k * ta.size() / std::min(samples, ta.size())]][0]];
        inside +=
            contains(box[b], x) && std::abs(winding(S.points, S.tris, shell_tris[b], x)) > 0.5;
      }
      if (inside == 0) continue;
      const std::string sa = std::to_string(a + 1), sb = std::to_string(b + 1);
      if (inside < tested)
        throw InputError(raw.where(ta[0]), "shells " + sa + " and " + sb +
                                               " intersect: part of shell " + sa +
                                               " lies inside shell " + sb);
      throw InputError(raw.where(ta[0]), "shell " + sa + " lies inside shell " + sb +
                                             " (nested shells are not a flow domain)");
    }
  }
}

CheckedSurface check_surface(const RawSurface& raw, const SurfaceCheckOptions& opt) {
  CheckedSurface S = check_topology(raw, opt);
  check_placement(raw, S, opt);
  return S;
}

}  // namespace prismesh
