// prismesh — alternating digital tree.
#include "core/geometry/adt.h"

#include <algorithm>

namespace prismesh {

AlternatingDigitalTree::AlternatingDigitalTree(const Box& bounds) : lo_(bounds.lo) {
  const Vec3 ext = bounds.hi - bounds.lo;
  for (int d = 0; d < 3; ++d) scale_[d] = ext[d] > 0 ? 1.0 / ext[d] : 1.0;
}

std::array<double, 6> AlternatingDigitalTree::normalise(const Box& b) const {
  std::array<double, 6> x;
  for (int d = 0; d < 3; ++d) {
    x[d] = (b.lo[d] - lo_[d]) * scale_[d];
    x[d + 3] = (b.hi[d] - lo_[d]) * scale_[d];
  }
  return x;
}

void AlternatingDigitalTree::insert(const Box& b, int id) {
  Node n;
  n.x = normalise(b);
  n.sub = n.x;
  n.id = id;
  if (nodes_.empty()) {
    nodes_.push_back(n);
    return;
  }
  std::array<double, 6> lo{}, hi;
  hi.fill(1.0);
  int cur = 0;
  for (int level = 0;; ++level) {
    std::array<double, 6>& sub = nodes_[cur].sub;
    for (int k = 0; k < 3; ++k)
      sub[k] = std::min(sub[k], n.x[k]), sub[k + 3] = std::max(sub[k + 3], n.x[k + 3]);
    const int d = level % 6;
    const double mid = 0.5 * (lo[d] + hi[d]);
    const int side = std::clamp(n.x[d], 0.0, 1.0) < mid ? 0 : 1;
    (side == 0 ? hi[d] : lo[d]) = mid;
    if (nodes_[cur].child[side] < 0) {
      nodes_[cur].child[side] = static_cast<int>(nodes_.size());
      nodes_.push_back(n);
      return;
    }
    cur = nodes_[cur].child[side];
  }
}

void AlternatingDigitalTree::query(const Box& q, std::vector<int>& out) const {
  if (nodes_.empty()) return;
  // In 6-D the hits are the points with lo <= q.hi and hi >= q.lo.
  std::array<double, 6> want_lo, want_hi;
  const auto x = normalise(q);
  for (int d = 0; d < 3; ++d) {
    want_lo[d] = -1e300, want_hi[d] = x[d + 3];
    want_lo[d + 3] = x[d], want_hi[d + 3] = 1e300;
  }
  struct Item {
    int node, level;
    std::array<double, 6> lo, hi;
  };
  thread_local std::vector<Item> stack;  // reused: queries come by the million
  stack.clear();
  Item root{0, 0, {}, {}};
  root.hi.fill(1.0);
  // Points outside [0,1] (clamped on insertion) belong to the boundary regions.
  stack.push_back(root);
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    const Node& n = nodes_[it.node];
    bool near = true;
    for (int k = 0; k < 3 && near; ++k) near = n.sub[k] <= x[k + 3] && n.sub[k + 3] >= x[k];
    if (!near) continue;
    bool hit = true;
    for (int d = 0; d < 6 && hit; ++d) hit = n.x[d] >= want_lo[d] && n.x[d] <= want_hi[d];
    if (hit) out.push_back(n.id);
    const int d = it.level % 6;
    const double mid = 0.5 * (it.lo[d] + it.hi[d]);
    for (int side = 0; side < 2; ++side) {
      if (n.child[side] < 0) continue;
      Item c = it;
      c.node = n.child[side];
      c.level = it.level + 1;
      (side == 0 ? c.hi[d] : c.lo[d]) = mid;
      // Region of the child, widened to infinity at the unit box's faces (clamped points).
      const double rlo = c.lo[d] <= 0 ? -1e300 : c.lo[d], rhi = c.hi[d] >= 1 ? 1e300 : c.hi[d];
      if (rhi < want_lo[d] || rlo > want_hi[d]) continue;
      stack.push_back(c);
    }
  }
}

}  // namespace prismesh
