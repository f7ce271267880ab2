// prismesh — a part of the fill cut by a plane (plane_cut.h).
#include "plugins/tetgen_fill/plane_cut.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

#include "core/geometry/box_pairs.h"
#include "core/geometry/intersect.h"
#include "plugins/tetgen_fill/constrained_delaunay.h"

namespace prismesh {
namespace {

// The smallest angle the cut face may make with the boundary at the seam: a thinner wedge
// leaves TetGen only slivers there.
constexpr double seam_angle_deg = 10;
// The face's points: a quadtree cell is split while wider than this times the target at its
// centre, so its points lie about one target apart, as the shells' do.
constexpr double cell_per_target = 1.4;

uint64_t edge_key(int a, int b) {
  return (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b));
}

struct Frame {  // the plane and its in-plane axes
  int axis, u, v;
  double at;
  Vec2 flat(const Vec3& p) const { return Vec2(p[u], p[v]); }
  Vec3 lift(const Vec2& q) const {
    Vec3 p;
    p[axis] = at, p[u] = q.x(), p[v] = q.y();
    return p;
  }
};

// The boundary's triangles with their neighbours across edge k = (v[k], v[k+1]); false where an
// edge is not shared by exactly two.
bool neighbours(const std::vector<std::array<int, 3>>& T, std::vector<std::array<int, 3>>& nb) {
  std::vector<std::pair<uint64_t, int>> e;
  e.reserve(3 * T.size());
  for (size_t t = 0; t < T.size(); ++t)
    for (int k = 0; k < 3; ++k)
      e.push_back({edge_key(T[t][k], T[t][(k + 1) % 3]), static_cast<int>(3 * t + k)});
  std::sort(e.begin(), e.end());
  nb.assign(T.size(), {-1, -1, -1});
  for (size_t i = 0; i < e.size(); i += 2) {
    if (i + 1 >= e.size() || e[i + 1].first != e[i].first) return false;
    if (i + 2 < e.size() && e[i + 2].first == e[i].first) return false;
    const int a = e[i].second, b = e[i + 1].second;
    nb[a / 3][a % 3] = b / 3, nb[b / 3][b % 3] = a / 3;
  }
  return true;
}

// The plane's exact section of the boundary: closed polylines through the points where it
// crosses edges, each crossed triangle a segment of one (its loop and index).
struct Section {
  std::vector<std::vector<Vec2>> loops;
  std::vector<std::vector<double>> length;  // cumulative, per point, the loop's total last
  std::vector<int> loop, segment;           // per triangle, -1 where it is not crossed
  Vec2 at(int l, double s) const {
    const auto& c = length[l];
    const double L = c.back();
    s = std::fmod(s, L);
    if (s < 0) s += L;
    const size_t i = std::min<size_t>(std::upper_bound(c.begin(), c.end(), s) - c.begin() - 1,
                                      loops[l].size() - 1);
    const Vec2 &a = loops[l][i], &b = loops[l][(i + 1) % loops[l].size()];
    const double d = c[i + 1] - c[i];
    return d > 0 ? a + (b - a) * ((s - c[i]) / d) : a;
  }
};

Section section(const std::vector<Vec3>& P, const std::vector<std::array<int, 3>>& T,
                const std::vector<std::array<int, 3>>& nb, const Frame& F) {
  Section S;
  S.loop.assign(T.size(), -1), S.segment.assign(T.size(), -1);
  auto below = [&](int v) { return P[v][F.axis] < F.at; };
  auto crossed = [&](int t, int k) { return below(T[t][k]) != below(T[t][(k + 1) % 3]); };
  auto point = [&](int t, int k) {
    const Vec3 &a = P[T[t][k]], &b = P[T[t][(k + 1) % 3]];
    return F.flat(a + (b - a) * ((F.at - a[F.axis]) / (b[F.axis] - a[F.axis])));
  };
  for (size_t t0 = 0; t0 < T.size(); ++t0) {
    if (S.loop[t0] >= 0) continue;
    int k0 = -1;
    for (int k = 0; k < 3; ++k)
      if (crossed(static_cast<int>(t0), k)) k0 = k;
    if (k0 < 0) continue;
    const int l = static_cast<int>(S.loops.size());
    S.loops.emplace_back(), S.length.emplace_back(1, 0.0);
    int t = static_cast<int>(t0), k = k0;
    while (S.loop[t] < 0) {
      S.loop[t] = l, S.segment[t] = static_cast<int>(S.loops[l].size());
      S.loops[l].push_back(point(t, k));
      int out = -1;
      for (int j = 0; j < 3; ++j)
        if (j != k && crossed(t, j)) out = j;
      const int u = nb[t][out];
      const int a = T[t][out], b = T[t][(out + 1) % 3];
      t = u;
      for (int j = 0; j < 3; ++j)
        if (edge_key(T[u][j], T[u][(j + 1) % 3]) == edge_key(a, b)) k = j;
    }
    for (size_t i = 0; i < S.loops[l].size(); ++i)
      S.length[l].push_back(S.length[l].back() +
                            (S.loops[l][(i + 1) % S.loops[l].size()] - S.loops[l][i]).norm());
  }
  return S;
}

// Pool-adjacent-violators: the non-decreasing sequence nearest `u` (least squares).
std::vector<double> nondecreasing(const std::vector<double>& u) {
  std::vector<double> val;
  std::vector<int> cnt;
  for (double x : u) {
    val.push_back(x), cnt.push_back(1);
    while (val.size() > 1 && val[val.size() - 2] > val.back()) {
      const size_t n = val.size();
      val[n - 2] = (val[n - 2] * cnt[n - 2] + val[n - 1] * cnt[n - 1]) / (cnt[n - 2] + cnt[n - 1]);
      cnt[n - 2] += cnt[n - 1];
      val.pop_back(), cnt.pop_back();
    }
  }
  std::vector<double> out;
  for (size_t i = 0; i < val.size(); ++i) out.insert(out.end(), cnt[i], val[i]);
  return out;
}

// Where a seam loop's points sit on the section: each at the nearest point of a section segment
// through a triangle round it, then in the seam's order along the loop, strictly (ties spread to
// the next). False where the seam follows no one section loop once round.
bool seam_places(const std::vector<int>& seam, const Section& S,
                 const std::unordered_map<int, std::vector<int>>& round, const Vec3* P,
                 const Frame& F, std::vector<Vec2>& out) {
  int l = -1;
  std::vector<double> s;
  for (int v : seam) {
    double best = 1e300, at = 0;
    for (int t : round.at(v)) {
      if (S.loop[t] < 0) continue;
      if (l >= 0 && S.loop[t] != l) continue;
      const int i = S.segment[t], m = static_cast<int>(S.loops[S.loop[t]].size());
      const Vec2 &a = S.loops[S.loop[t]][i], &b = S.loops[S.loop[t]][(i + 1) % m];
      const Vec2 q = F.flat(P[v]);
      const double d2 = (b - a).squaredNorm();
      const double f = d2 > 0 ? std::clamp((q - a).dot(b - a) / d2, 0.0, 1.0) : 0;
      const double dist = (a + f * (b - a) - q).norm();
      if (dist < best) best = dist, at = S.length[S.loop[t]][i] + f * std::sqrt(d2), l = S.loop[t];
    }
    if (best == 1e300) return false;
    s.push_back(at);
  }
  const double L = S.length[l].back();
  if (!(L > 0)) return false;
  std::vector<double> u{s[0]};
  double turn = 0;
  for (size_t i = 1; i <= s.size(); ++i) {
    double d = s[i % s.size()] - s[i - 1];
    d -= L * std::round(d / L);
    if (i < s.size()) u.push_back(u.back() + d);
    turn += d;
  }
  const double winds = std::round(turn / L);
  if (std::abs(winds) != 1) return false;
  if (winds < 0)
    for (double& x : u) x = -x;
  std::vector<double> f = nondecreasing(u);
  const double end = f[0] + L;
  for (double& x : f) x = std::min(x, end - 1e-6 * L);
  for (size_t i = 0; i < f.size();) {
    size_t j = i + 1;
    while (j < f.size() && f[j] == f[i]) ++j;
    const double next = j < f.size() ? f[j] : end;
    for (size_t k = i; k < j; ++k)
      f[k] = f[i] + (next - f[i]) * static_cast<double>(k - i) / (j - i);
    i = j;
  }
  for (double x : f) out.push_back(S.at(l, winds < 0 ? -x : x));
  return true;
}

struct FacePoints {
  std::vector<Vec2> points;
  std::vector<double> target;
};

// Quadtree cells split while wider than cell_per_target times the target at their centre; a
// leaf's centre is a point of the face unless a seam segment passes within half its width.
void quadtree(const Vec2& lo, double s, const std::vector<std::array<Vec2, 2>>& seg, const Frame& F,
              const std::function<double(const Vec3&)>& target, double L, int depth,
              FacePoints& out) {
  const Vec2 m = lo + Vec2::Constant(0.5 * s);
  const double h = std::min(target(F.lift(m)), L);
  std::vector<std::array<Vec2, 2>> near;
  const Vec2 a = lo - Vec2::Constant(0.5 * s), b = lo + Vec2::Constant(1.5 * s);
  for (const auto& e : seg) {
    const Vec2 elo = e[0].cwiseMin(e[1]), ehi = e[0].cwiseMax(e[1]);
    if ((elo.array() <= b.array()).all() && (a.array() <= ehi.array()).all()) near.push_back(e);
  }
  if (s > cell_per_target * h && depth < 40) {
    for (int i = 0; i < 4; ++i)
      quadtree(lo + Vec2(i % 2, i / 2) * (0.5 * s), 0.5 * s, near, F, target, L, depth + 1, out);
    return;
  }
  if (near.empty()) out.points.push_back(m), out.target.push_back(h);
}

// Cut triangles and the boundary: no two may meet but at shared corners and edges, and at a
// shared edge a cut triangle must open at least seam_angle_deg from a boundary one (and not fold
// onto another cut one). Empty, or what was found.
std::string check_face(const std::vector<Vec3>& P, const std::vector<std::array<int, 3>>& face,
                       const std::vector<std::array<int, 3>>& T, const Frame& F, double offset) {
  std::vector<std::array<int, 3>> tri = face;
  const size_t n_face = face.size();
  const double slack = offset + 1e-9 * (1 + std::abs(F.at));
  for (const auto& t : T) {
    const double lo = std::min({P[t[0]][F.axis], P[t[1]][F.axis], P[t[2]][F.axis]});
    const double hi = std::max({P[t[0]][F.axis], P[t[1]][F.axis], P[t[2]][F.axis]});
    if (lo <= F.at + slack && hi >= F.at - slack) tri.push_back(t);
  }
  std::vector<Box> boxes;
  for (const auto& t : tri) boxes.push_back(Box::of(P[t[0]], P[t[1]], P[t[2]]));
  const double min_cos = std::cos(seam_angle_deg * M_PI / 180);
  for (const auto& [i, j] : overlapping_pairs(boxes)) {
    if (static_cast<size_t>(i) >= n_face) continue;  // two of the boundary's
    const bool both = static_cast<size_t>(j) < n_face;
    const auto &A = tri[i], &B = tri[j];
    int shared = 0, sa = -1, sb = -1;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (A[a] == B[b]) ++shared, sa = a, sb = b;
    const std::array<Vec3, 3> X{P[A[0]], P[A[1]], P[A[2]]}, Y{P[B[0]], P[B[1]], P[B[2]]};
    if (shared == 3) return "the cut face repeats a boundary triangle";
    if (shared < 2) {
      if (triangles_intersect(X, Y, shared ? sa : -1, shared ? sb : -1))
        return both ? "the cut face crosses itself" : "the cut face crosses the boundary";
      continue;
    }
    // The angle between the two half-planes at their shared edge.
    int ca = 0, cb = 0;
    while (std::find(B.begin(), B.end(), A[ca]) != B.end()) ++ca;
    while (std::find(A.begin(), A.end(), B[cb]) != A.end()) ++cb;
    const Vec3 o = P[A[(ca + 1) % 3]], e = (P[A[(ca + 2) % 3]] - o).normalized();
    Vec3 x = P[A[ca]] - o, y = P[B[cb]] - o;
    x -= e * e.dot(x), y -= e * e.dot(y);
    const double c = x.normalized().dot(y.normalized());
    if (!std::isfinite(c)) return "a cut triangle of no area";
    if (both ? c > std::cos(M_PI / 180) : c > min_cos)
      return (both ? "the cut face folds onto itself at "
                   : "the cut face meets the boundary too flat at ") +
             to_string(o);
  }
  return "";
}

// Which of `points` lie within half their target of the face (which leaves the plane by at most
// `offset`, to meet the seam).
std::vector<char> near_face(const PointPool& pool, const std::vector<int>& points,
                            const std::vector<std::array<int, 3>>& face, const Frame& F,
                            double offset) {
  std::vector<char> near(points.size(), 0);
  std::vector<Box> boxes;
  std::vector<int> what;  // >= 0: an index in `points`; < 0: face triangle -1 - f
  for (size_t k = 0; k < points.size(); ++k) {
    const Vec3& x = pool.points[points[k]];
    const double r = 0.5 * pool.target[points[k]];
    if (std::abs(x[F.axis] - F.at) >= r + offset) continue;
    boxes.push_back({x - Vec3::Constant(r), x + Vec3::Constant(r)});
    what.push_back(static_cast<int>(k));
  }
  if (boxes.empty()) return near;
  for (size_t f = 0; f < face.size(); ++f) {
    const auto& t = face[f];
    boxes.push_back(Box::of(pool.points[t[0]], pool.points[t[1]], pool.points[t[2]]));
    what.push_back(-1 - static_cast<int>(f));
  }
  for (const auto& [i, j] : overlapping_pairs(boxes)) {
    if ((what[i] < 0) == (what[j] < 0)) continue;
    const int k = std::max(what[i], what[j]), f = -1 - std::min(what[i], what[j]);
    if (near[k]) continue;
    const int v = points[k];
    const auto& t = face[f];
    if (std::find(t.begin(), t.end(), v) != t.end()) continue;
    const Vec3& x = pool.points[v];
    const Vec3 c = closest_on_triangle(x, pool.points[t[0]], pool.points[t[1]], pool.points[t[2]]);
    near[k] = (c - x).norm() < 0.5 * pool.target[v];
  }
  return near;
}

}  // namespace

PlaneCut cut_by_plane(PointPool& pool, const CutPart& part, int axis, double at,
                      const std::function<double(const Vec3&)>& target, double L) {
  PlaneCut R;
  const size_t pool_size = pool.points.size();
  auto fail = [&](const std::string& why) {
    pool.points.resize(pool_size), pool.target.resize(pool_size);
    R.failure = why;
    return R;
  };
  const Frame F{axis, (axis + 1) % 3, (axis + 2) % 3, at};
  const std::vector<Vec3>& P = pool.points;
  const auto& T = part.triangles;
  std::vector<std::array<int, 3>> nb;
  if (!neighbours(T, nb)) return fail("the part's boundary is not closed");
  // Sides by centroid; a triangle with two or three edges on the seam goes over (each such move
  // shortens the seam, so this ends).
  std::vector<char> below(T.size());
  for (size_t t = 0; t < T.size(); ++t) {
    const double x[3] = {P[T[t][0]][axis], P[T[t][1]][axis], P[T[t][2]][axis]};
    const double lo = std::min({x[0], x[1], x[2]}), hi = std::max({x[0], x[1], x[2]});
    const bool lattice = !part.lattice.empty() && part.lattice[t];
    below[t] = lattice && lo < at && at <= hi ? at - lo > hi - at : x[0] + x[1] + x[2] < 3 * at;
  }
  for (bool moved = true; moved;) {
    moved = false;
    for (size_t t = 0; t < T.size(); ++t) {
      int seam = 0;
      for (int k = 0; k < 3; ++k) seam += below[nb[t][k]] != below[t];
      if (seam >= 2) below[t] = !below[t], moved = true;
    }
  }
  // The seam: the edges between the sides, chained into loops (undirected: the boundary's
  // surfaces need not be wound alike).
  std::unordered_map<int, std::vector<int>> seam;
  std::vector<int> starts;
  for (size_t t = 0; t < T.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (below[t] && !below[nb[t][k]]) {
        const int a = T[t][k], b = T[t][(k + 1) % 3];
        seam[a].push_back(b), seam[b].push_back(a);
        starts.push_back(a);
      }
  if (starts.empty()) return fail("the plane misses the part");
  for (const auto& [v, w] : seam)
    if (w.size() != 2) return fail("the seam pinches at a point");
  std::unordered_map<int, std::vector<int>> round;
  for (const auto& [a, w] : seam) round[a];
  for (size_t t = 0; t < T.size(); ++t)
    for (int v : T[t])
      if (auto it = round.find(v); it != round.end()) it->second.push_back(static_cast<int>(t));
  const Section S = section(P, T, nb, F);
  std::vector<Vec2> outline;
  std::vector<int> outline_pool;
  std::vector<std::array<int, 2>> segments;
  std::unordered_map<int, char> seen;
  for (int s : starts) {
    if (seen.count(s)) continue;
    std::vector<int> loop;
    for (int v = s, from = -1; !seen.count(v);) {
      seen[v] = 1, loop.push_back(v);
      const auto& w = seam.at(v);
      const int to = w[0] != from ? w[0] : w[1];
      from = v, v = to;
    }
    if (!seam_places(loop, S, round, P.data(), F, outline))
      return fail("the seam does not follow the plane's section");
    const int first = static_cast<int>(outline_pool.size());
    for (size_t i = 0; i < loop.size(); ++i) {
      outline_pool.push_back(loop[i]);
      segments.push_back(
          {first + static_cast<int>(i), first + static_cast<int>((i + 1) % loop.size())});
      R.seam_offset = std::max(R.seam_offset, std::abs(P[loop[i]][axis] - at));
    }
  }
  ConstrainedDelaunay cdt(outline, segments);
  if (!cdt.failure().empty()) return fail("the cut's outline: " + cdt.failure());
  // The face's own points, spaced by the fill's targets there.
  std::vector<std::array<Vec2, 2>> seg;
  Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
  for (const auto& e : segments) seg.push_back({outline[e[0]], outline[e[1]]});
  for (const Vec2& q : outline) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  FacePoints fp;
  quadtree(lo, (hi - lo).maxCoeff(), seg, F, target, L, 0, fp);
  std::vector<int> id(outline_pool);
  for (size_t k = 0; k < fp.points.size(); ++k) {
    if (cdt.insert_inside(fp.points[k]) < 0) continue;
    id.push_back(static_cast<int>(pool.points.size()));
    pool.points.push_back(F.lift(fp.points[k]));
    pool.target.push_back(fp.target[k]);
  }
  std::vector<std::array<int, 3>> face;
  for (const auto& t : cdt.inside_triangles()) face.push_back({id[t[0]], id[t[1]], id[t[2]]});
  if (const std::string bad = check_face(pool.points, face, T, F, R.seam_offset); !bad.empty())
    return fail(bad);
  // The boundary must stand clear of the face but where the face meets it: the seam and the
  // points one edge from it (a plane grazing the envelope would leave TetGen a sliver-thin gap).
  std::vector<int> off_seam;
  {
    std::vector<char> ring(P.size(), 0);
    for (size_t t = 0; t < T.size(); ++t)
      for (int v : T[t])
        if (round.count(v))
          for (int w : T[t]) ring[w] = 1;
    for (const auto& t : T)
      for (int v : t)
        if (!ring[v]) ring[v] = 2, off_seam.push_back(v);
  }
  const std::vector<char> close = near_face(pool, off_seam, face, F, R.seam_offset);
  if (const auto it = std::find(close.begin(), close.end(), 1); it != close.end())
    return fail("the face passes within half a target of the boundary at " +
                to_string(pool.points[off_seam[it - close.begin()]]));
  // The sides: their boundary triangles and the face (wound each way), the free points and
  // holes clear of the face.
  const bool lattice = !part.lattice.empty();
  for (size_t t = 0; t < T.size(); ++t) {
    CutPart& side = below[t] ? R.below : R.above;
    side.triangles.push_back(T[t]);
    if (lattice) side.lattice.push_back(part.lattice[t]);
  }
  for (const auto& f : face) {
    R.below.triangles.push_back(f);
    R.above.triangles.push_back({f[0], f[2], f[1]});
    if (lattice) R.below.lattice.push_back(0), R.above.lattice.push_back(0);
  }
  const std::vector<char> drop = near_face(pool, part.free, face, F, R.seam_offset);
  for (size_t k = 0; k < part.free.size(); ++k) {
    if (drop[k]) continue;
    const int v = part.free[k];
    (pool.points[v][axis] < at ? R.below : R.above).free.push_back(v);
  }
  for (const Vec3& h : part.holes) (h[axis] < at ? R.below : R.above).holes.push_back(h);
  R.below.switches = R.above.switches = part.switches;
  R.face_triangles = face.size();
  R.face_points = pool.points.size() - pool_size;
  return R;
}

}  // namespace prismesh
