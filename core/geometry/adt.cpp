// prismesh — alternating digital tree.
#include "core/geometry/adt.h"

#include <algorithm>

#include "core/parallel.h"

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
  // In 6-D the hits are the points with lo <= q.hi and hi >= q.lo. A subtree whose extent
  // misses q is skipped whole; that also covers the 6-D regions' own pruning (a subtree's
  // extent lies within its region), so no region is carried down.
  const auto x = normalise(q);
  auto near = [&](const std::array<double, 6>& b) {
    return b[0] <= x[3] && b[1] <= x[4] && b[2] <= x[5] && b[3] >= x[0] && b[4] >= x[1] &&
           b[5] >= x[2];
  };
  thread_local std::vector<int> stack;  // reused: queries come by the million
  stack.clear();
  if (near(nodes_[0].sub)) stack.push_back(0);
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    stack.pop_back();
    if (near(n.x)) out.push_back(n.id);
    for (int side = 1; side >= 0; --side)
      if (n.child[side] >= 0 && near(nodes_[n.child[side]].sub)) stack.push_back(n.child[side]);
  }
}

std::vector<std::array<int, 2>> overlapping_pairs(const std::vector<Box>& boxes) {
  Box all = Box::empty();
  for (const Box& b : boxes) all.extend(b);
  AlternatingDigitalTree adt(all);
  for (size_t i = 0; i < boxes.size(); ++i) adt.insert(boxes[i], static_cast<int>(i));
  constexpr size_t chunk = 4096;
  std::vector<std::vector<std::array<int, 2>>> parts(range_count(boxes.size(), chunk));
  parallel_ranges(boxes.size(), chunk, [&](size_t k, size_t b, size_t e) {
    std::vector<int> hits;
    for (size_t i = b; i < e; ++i) {
      hits.clear();
      adt.query(boxes[i], hits);
      std::sort(hits.begin(), hits.end());
      for (int j : hits)
        if (j > static_cast<int>(i)) parts[k].push_back({static_cast<int>(i), j});
    }
  });
  std::vector<std::array<int, 2>> pairs;
  for (const auto& p : parts) pairs.insert(pairs.end(), p.begin(), p.end());
  return pairs;
}

}  // namespace prismesh
