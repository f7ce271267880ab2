// prismesh — alternating digital tree (Bonet & Peraire; paper Sec. II-E, Fig. 15): axis-aligned
// boxes stored as 6-D points (lo, hi); level k of the tree splits its boxes along coordinate
// k mod 6. The set is known when the tree is built (every user builds once, then queries), so
// each level splits at the median box rather than at the midpoint of its region: the tree is
// balanced (depth log2 n), where bisection goes the deeper the finer a graded surface's spacing
// is against its extent.
// Each node keeps the extent of its subtree's boxes, and a query skips every subtree whose
// extent misses it, so the answer does not depend on where the splits fall.
#pragma once
#include <array>
#include <vector>

#include "core/geometry/intersect.h"

namespace prismesh {

class AlternatingDigitalTree {
 public:
  // Box i is stored under ids[i] (under i if ids is empty).
  explicit AlternatingDigitalTree(const std::vector<Box>& boxes, const std::vector<int>& ids = {});
  // Ids of the stored boxes that overlap q (closed boxes), in no particular order.
  void query(const Box& q, std::vector<int>& out) const;
  size_t size() const { return nodes_.size(); }

 private:
  struct Node {
    Box box;  // the stored box
    Box sub;  // the extent of all boxes in this subtree
    int id;
    int right = -1;  // the left child, if any, is the next node (preorder)
    bool left = false;
  };
  int build(const std::vector<Box>& boxes, const std::vector<int>& ids, int* first, int* last,
            int level);
  std::vector<Node> nodes_;
};

}  // namespace prismesh
