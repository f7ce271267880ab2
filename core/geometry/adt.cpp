// prismesh — alternating digital tree.
#include "core/geometry/adt.h"

#include <algorithm>

namespace prismesh {
namespace {

// Coordinate d of a box as a 6-D point (lo, hi).
double coordinate(const Box& b, int d) { return d < 3 ? b.lo[d] : b.hi[d - 3]; }

}  // namespace

AlternatingDigitalTree::AlternatingDigitalTree(const std::vector<Box>& boxes,
                                               const std::vector<int>& ids) {
  std::vector<int> order(boxes.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  nodes_.reserve(boxes.size());
  build(boxes, ids, order.data(), order.data() + order.size(), 0);
}

// Stores the boxes [first, last) of `order` as the subtree at `level`, in preorder: the median
// along the level's coordinate at its root (ties by index, so the tree is deterministic), the
// lower half on the left, the upper on the right. Returns the root's node.
int AlternatingDigitalTree::build(const std::vector<Box>& boxes, const std::vector<int>& ids,
                                  int* first, int* last, int level) {
  if (first == last) return -1;
  const int d = level % 6;
  int* mid = first + (last - first) / 2;
  std::nth_element(first, mid, last, [&](int a, int b) {
    const double ca = coordinate(boxes[a], d), cb = coordinate(boxes[b], d);
    return ca != cb ? ca < cb : a < b;
  });
  const int at = static_cast<int>(nodes_.size());
  const Box& b = boxes[*mid];
  nodes_.push_back({b, b, ids.empty() ? *mid : ids[*mid]});
  const int left = build(boxes, ids, first, mid, level + 1);
  const int right = build(boxes, ids, mid + 1, last, level + 1);
  Node& n = nodes_[at];
  if (left >= 0) n.left = true, n.sub.extend(nodes_[left].sub);
  if (right >= 0) n.right = right, n.sub.extend(nodes_[right].sub);
  return at;
}

void AlternatingDigitalTree::query(const Box& q, std::vector<int>& out) const {
  if (nodes_.empty()) return;
  // In 6-D the hits are the points with lo <= q.hi and hi >= q.lo; a subtree whose extent
  // misses q holds none.
  thread_local std::vector<int> stack;  // reused: queries come by the million
  stack.clear();
  stack.push_back(0);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const Node& n = nodes_[i];
    if (!n.sub.overlaps(q)) continue;
    if (n.box.overlaps(q)) out.push_back(n.id);
    if (n.right >= 0) stack.push_back(n.right);
    if (n.left) stack.push_back(i + 1);
  }
}

}  // namespace prismesh
