// prismesh — the cut's plane triangulation (constrained_delaunay.h): Bowyer-Watson insertion in
// a frame triangle, segments recovered by replacing the triangles they cross with the
// constrained Delaunay triangulations of the two pseudo-polygons either side (Anglada 1997),
// the inside marked by the parity of the segments crossed from the frame.
#include "plugins/tetgen_fill/constrained_delaunay.h"

#include <algorithm>
#include <numeric>

#include "plugins/tetgen_fill/exact_predicates.h"

namespace prismesh {
namespace {

constexpr int frame = 3;  // the frame triangle's points come first

// Hilbert-curve index of cell (x, y) of a 2^16 grid: points inserted in this order stay near
// the triangle the walk starts from.
uint64_t hilbert(uint32_t x, uint32_t y) {
  uint64_t d = 0;
  for (uint32_t s = 1u << 15; s > 0; s >>= 1) {
    const uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) x = s - 1 - x, y = s - 1 - y;
      std::swap(x, y);
    }
  }
  return d;
}

}  // namespace

ConstrainedDelaunay::ConstrainedDelaunay(const std::vector<Vec2>& outline,
                                         const std::vector<std::array<int, 2>>& segments) {
  outline_ = outline.size();
  Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
  for (const Vec2& q : outline) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  if (outline.size() < 3 || !(hi - lo).allFinite()) {
    failure_ = "an outline of fewer than three points";
    return;
  }
  const Vec2 c = 0.5 * (lo + hi);
  const double D = std::max((hi - lo).maxCoeff(), 1e-300);
  p_ = {c + Vec2(-20 * D, -10 * D), c + Vec2(20 * D, -10 * D), c + Vec2(0, 20 * D)};
  p_.insert(p_.end(), outline.begin(), outline.end());
  vt_.assign(p_.size(), -1);
  t_.push_back(Tri{{0, 1, 2}, {-1, -1, -1}, {false, false, false}});
  vt_[0] = vt_[1] = vt_[2] = 0;
  std::vector<std::pair<uint64_t, int>> order;
  const double scale = 65535 / D;
  for (size_t k = 0; k < outline.size(); ++k) {
    const Vec2 g = (outline[k] - lo) * scale;
    order.push_back(
        {hilbert(static_cast<uint32_t>(g.x()), static_cast<uint32_t>(g.y())), static_cast<int>(k)});
  }
  std::sort(order.begin(), order.end());
  for (const auto& [key, k] : order)
    if (!insert(k + frame, last_, false)) {
      if (failure_.empty()) failure_ = "outline point " + std::to_string(k) + " repeats another";
      return;
    }
  for (const auto& s : segments)
    if (!recover(s[0] + frame, s[1] + frame)) {
      failure_ = "outline segment " + std::to_string(s[0]) + "-" + std::to_string(s[1]) +
                 " crosses another or runs through a point";
      return;
    }
  if (!mark_inside()) failure_ = "the outline's loops do not bound a region";
}

double ConstrainedDelaunay::orient(int a, int b, int c) const {
  return exact_orient2d(p_[a], p_[b], p_[c]);
}

double ConstrainedDelaunay::incircle(int a, int b, int c, int d) const {
  return exact_incircle(p_[a], p_[b], p_[c], p_[d]);
}

// A visibility walk from `start`; the first edge tested turns with each step, so the walk
// cannot cycle.
int ConstrainedDelaunay::locate(const Vec2& p, int start) const {
  int t = start < 0 || t_[start].dead ? last_ : start;
  for (size_t step = 0; step < 4 * t_.size() + 16; ++step) {
    const Tri& T = t_[t];
    int next = -1;
    bool moved = false;
    for (int j = 0; j < 3 && !moved; ++j) {
      const int k = static_cast<int>((j + step) % 3);
      if (exact_orient2d(p_[T.v[(k + 1) % 3]], p_[T.v[(k + 2) % 3]], p) < 0)
        next = T.n[k], moved = true;
    }
    if (!moved) return t;
    if (next < 0) return -1;  // outside the frame
    t = next;
  }
  return -1;
}

// Bowyer-Watson: the triangles whose circumcircle holds point id, reached without crossing a
// segment, give way to a fan round it. False (nothing changed) where it repeats a point or the
// fan would hold a triangle of no area.
bool ConstrainedDelaunay::insert(int id, int start, bool inside) {
  const Vec2 p = p_[id];
  const int t = locate(p, start);
  if (t < 0) return false;
  for (int v : t_[t].v)
    if (p_[v] == p) return false;
  std::vector<int> cavity{t};
  stamp_.resize(t_.size(), 0);
  const int mark = ++epoch_;
  stamp_[t] = mark;
  auto in = [&](int u) { return stamp_[u] == mark; };
  for (size_t i = 0; i < cavity.size(); ++i) {
    const Tri T = t_[cavity[i]];
    for (int k = 0; k < 3; ++k) {
      const int u = T.n[k];
      if (u < 0 || in(u) || T.fixed[k]) continue;
      const Tri& U = t_[u];
      if (incircle(U.v[0], U.v[1], U.v[2], id) > 0) stamp_[u] = mark, cavity.push_back(u);
    }
  }
  std::vector<std::array<int, 3>> fan;
  for (int c : cavity)
    for (int k = 0; k < 3; ++k) {
      const Tri& T = t_[c];
      if (T.n[k] >= 0 && in(T.n[k])) continue;
      const int a = T.v[(k + 1) % 3], b = T.v[(k + 2) % 3];
      if (!(orient(a, b, id) > 0)) return false;
      fan.push_back({id, a, b});
    }
  if (!replace(cavity, fan, inside)) {
    failure_ = "the triangulation lost its adjacency";
    return false;
  }
  return true;
}

// Triangles `dead` (a region with one boundary loop) become `fresh` (the same region); the
// fresh triangles' edges are paired with each other and with what lies beyond the old boundary.
bool ConstrainedDelaunay::replace(const std::vector<int>& dead,
                                  const std::vector<std::array<int, 3>>& fresh, bool inside) {
  std::vector<Edge> rim;
  for (int d : dead)
    for (int k = 0; k < 3; ++k) {
      const int u = t_[d].n[k];
      if (u >= 0 && std::find(dead.begin(), dead.end(), u) != dead.end()) continue;
      int back = -1;
      if (u >= 0)
        for (int j = 0; j < 3; ++j)
          if (t_[u].n[j] == d) back = j;
      rim.push_back({t_[d].v[(k + 1) % 3], t_[d].v[(k + 2) % 3], u, back, t_[d].fixed[k]});
    }
  std::vector<int> slot(dead.begin(), dead.end());
  for (int s : slot) t_[s].dead = true;
  while (slot.size() < fresh.size()) {
    slot.push_back(static_cast<int>(t_.size()));
    t_.emplace_back();
  }
  for (size_t f = 0; f < fresh.size(); ++f)
    t_[slot[f]] = Tri{fresh[f], {-1, -1, -1}, {false, false, false}, inside, false};
  for (size_t f = fresh.size(); f < slot.size(); ++f) t_[slot[f]].dead = true;
  for (size_t f = 0; f < fresh.size(); ++f) {
    Tri& T = t_[slot[f]];
    for (int k = 0; k < 3; ++k) {
      const int a = T.v[(k + 1) % 3], b = T.v[(k + 2) % 3];
      vt_[T.v[k]] = slot[f];
      bool paired = false;
      for (const Edge& e : rim)
        if (e.a == a && e.b == b) {
          T.n[k] = e.tri, T.fixed[k] = e.fixed, paired = true;
          if (e.tri >= 0) t_[e.tri].n[e.k] = slot[f];
        }
      for (size_t g = 0; g < fresh.size() && !paired; ++g)
        for (int j = 0; j < 3 && !paired; ++j)
          if (fresh[g][(j + 1) % 3] == b && fresh[g][(j + 2) % 3] == a)
            T.n[k] = slot[g], paired = true;
      if (!paired) return false;
    }
  }
  last_ = slot[0];
  return true;
}

// Segment a-b made an edge of the triangulation and marked fixed; false where it crosses a
// fixed edge or runs through a point.
bool ConstrainedDelaunay::recover(int a, int b) {
  if (a == b) return false;
  for (int pass = 0; pass < 2; ++pass) {
    // Round a: its triangles, turning across the edge (a, x) of each.
    const int t0 = vt_[a];
    int t = t0, crossed = -1;
    for (size_t guard = 0; guard < t_.size(); ++guard) {
      Tri& T = t_[t];
      const int k = static_cast<int>(std::find(T.v.begin(), T.v.end(), a) - T.v.begin());
      const int x = T.v[(k + 1) % 3], y = T.v[(k + 2) % 3];
      if (x == b || y == b) {
        const int e = x == b ? (k + 2) % 3 : (k + 1) % 3;  // the edge (a, b) is opposite it
        if (T.n[e] < 0) return false;
        T.fixed[e] = true;
        Tri& U = t_[T.n[e]];
        for (int j = 0; j < 3; ++j)
          if (U.n[j] == t) U.fixed[j] = true;
        return true;
      }
      if (orient(a, x, b) > 0 && orient(a, y, b) < 0) crossed = t;
      if (orient(a, x, b) == 0 && (p_[x] - p_[a]).dot(p_[b] - p_[a]) > 0) return false;
      t = T.n[(k + 2) % 3];
      if (t < 0 || t == t0) break;
    }
    if (pass == 1 || crossed < 0) return false;
    // Through the triangles a-b crosses, keeping the points either side in order.
    std::vector<int> dead{crossed}, left, right;
    const Tri& C = t_[crossed];
    const int k = static_cast<int>(std::find(C.v.begin(), C.v.end(), a) - C.v.begin());
    int r = C.v[(k + 1) % 3], l = C.v[(k + 2) % 3];
    right.push_back(r), left.push_back(l);
    if (C.fixed[k]) return false;
    int cur = C.n[k];
    for (size_t guard = 0;; ++guard) {
      if (cur < 0 || guard > t_.size()) return false;
      dead.push_back(cur);
      const Tri& T = t_[cur];
      int z = -1;
      for (int v : T.v)
        if (v != r && v != l) z = v;
      if (z == b) break;
      const double o = orient(a, b, z);
      if (o == 0) return false;
      const int drop = o > 0 ? l : r;
      (o > 0 ? l : r) = z;
      (o > 0 ? left : right).push_back(z);
      const int j = static_cast<int>(std::find(T.v.begin(), T.v.end(), drop) - T.v.begin());
      if (T.fixed[j]) return false;
      cur = T.n[j];
    }
    std::vector<std::array<int, 3>> fresh;
    triangulate_chain(a, b, left, fresh);
    std::reverse(right.begin(), right.end());
    triangulate_chain(b, a, right, fresh);
    if (!replace(dead, fresh, false)) return false;
  }
  return false;
}

// The constrained Delaunay triangulation of the pseudo-polygon a, b, chain (the chain left of
// a-b, from a's end to b's): the chain point whose circle with a-b holds no other, then each
// side of it in turn.
void ConstrainedDelaunay::triangulate_chain(int a, int b, const std::vector<int>& chain,
                                            std::vector<std::array<int, 3>>& out) const {
  if (chain.empty()) return;
  size_t c = 0;
  for (size_t i = 1; i < chain.size(); ++i)
    if (incircle(a, b, chain[c], chain[i]) > 0) c = i;
  out.push_back({a, b, chain[c]});
  triangulate_chain(a, chain[c], std::vector<int>(chain.begin(), chain.begin() + c), out);
  triangulate_chain(chain[c], b, std::vector<int>(chain.begin() + c + 1, chain.end()), out);
}

// Even-odd from the frame: crossing a segment changes sides. False where the parity disagrees
// with itself or the inside reaches the frame (the segments do not close).
bool ConstrainedDelaunay::mark_inside() {
  std::vector<int> side(t_.size(), -1);
  const int t0 = vt_[0];
  side[t0] = 0;
  std::vector<int> queue{t0};
  for (size_t i = 0; i < queue.size(); ++i) {
    const Tri& T = t_[queue[i]];
    for (int k = 0; k < 3; ++k) {
      const int u = T.n[k];
      if (u < 0) continue;
      const int s = side[queue[i]] ^ (T.fixed[k] ? 1 : 0);
      if (side[u] < 0)
        side[u] = s, queue.push_back(u);
      else if (side[u] != s)
        return false;
    }
  }
  for (size_t t = 0; t < t_.size(); ++t) {
    if (t_[t].dead) continue;
    t_[t].inside = side[t] == 1;
    if (t_[t].inside && *std::min_element(t_[t].v.begin(), t_[t].v.end()) < frame) return false;
  }
  return true;
}

int ConstrainedDelaunay::insert_inside(const Vec2& p) {
  const int t = locate(p, last_);
  if (t < 0 || !t_[t].inside) return -1;
  const int id = static_cast<int>(p_.size());
  p_.push_back(p);
  vt_.push_back(-1);
  if (insert(id, t, true)) return id - frame;
  p_.pop_back();
  vt_.pop_back();
  return -1;
}

std::vector<std::array<int, 3>> ConstrainedDelaunay::inside_triangles() const {
  std::vector<std::array<int, 3>> out;
  for (const Tri& T : t_)
    if (!T.dead && T.inside) out.push_back({T.v[0] - frame, T.v[1] - frame, T.v[2] - frame});
  return out;
}

}  // namespace prismesh
