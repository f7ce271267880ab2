// prismesh — the vocabulary of edge kinds and node classes (paper Table 1, ALGORITHM.md Sec. 1-2).
#pragma once
#include <string>

namespace prismesh {

enum class EdgeKind : int { normal = 0, convex_ridge = 1, concave_ridge = 2 };

// The 11 classes of Table 1, plus the non-Lipschitz (saddle) refinement of the dual convex corner
// with cc = 2 and alternating ridges (Sec. II-D-3), which needs its own template.
enum class NodeClass : int {
  normal = 0,
  convex_cusp,
  concave_cusp,
  convex_convex_ridge,
  convex_concave_ridge,
  concave_concave_ridge,
  pure_concave_corner,
  mostly_concave_corner,
  dual_convex_corner,
  pure_convex_corner,
  complex_corner,
  non_lipschitz,
};
inline constexpr int node_class_count = 12;

// Table 1 by the number of incident convex (cx) and concave (cc) ridges.
NodeClass classify_counts(int cx, int cc);
const char* name(NodeClass c);
const char* name(EdgeKind k);
// Inverse of name(NodeClass); throws std::out_of_range for an unknown name.
NodeClass node_class_from_name(const std::string& s);

}  // namespace prismesh
