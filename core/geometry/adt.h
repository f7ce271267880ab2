// prismesh — alternating digital tree (Bonet & Peraire; paper Sec. II-E, Fig. 15): axis-aligned
// boxes stored as 6-D points (lo, hi); level k of the tree halves its region along coordinate
// k mod 6. A box query is the 6-D region lo' <= q.hi, hi' >= q.lo, visited in O(log n + hits)
// for well-spread data. Each node also keeps the extent of its subtree's boxes, so subtrees far
// from the query are skipped whole (the 6-D regions alone prune one side per level only).
#pragma once
#include <array>
#include <vector>

#include "core/geometry/intersect.h"

namespace prismesh {

class AlternatingDigitalTree {
 public:
  // The region all boxes lie in (a box outside it is clamped when descending).
  explicit AlternatingDigitalTree(const Box& bounds);
  void insert(const Box& b, int id);
  // Ids of the stored boxes that overlap q (closed boxes), in no particular order.
  void query(const Box& q, std::vector<int>& out) const;
  size_t size() const { return nodes_.size(); }

 private:
  struct Node {
    std::array<double, 6> x;    // normalised lo, hi
    std::array<double, 6> sub;  // the extent (lo, hi) of all boxes in this subtree
    int id;
    int child[2] = {-1, -1};
  };
  std::array<double, 6> normalise(const Box& b) const;
  std::vector<Node> nodes_;
  Vec3 lo_, scale_;
};

// All pairs (i < j) of boxes that overlap (closed boxes), each once, sorted: every box queried
// against a tree of all (threads over fixed ranges, joined in order).
std::vector<std::array<int, 2>> overlapping_pairs(const std::vector<Box>& boxes);

}  // namespace prismesh
