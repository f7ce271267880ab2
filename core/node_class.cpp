// prismesh — node class table (paper Table 1).
#include "core/node_class.h"

#include <stdexcept>

namespace prismesh {

NodeClass classify_counts(int cx, int cc) {
  if (cx == 0) {
    if (cc == 0) return NodeClass::normal;
    if (cc == 1) return NodeClass::concave_cusp;
    if (cc == 2) return NodeClass::concave_concave_ridge;
    return NodeClass::pure_concave_corner;
  }
  if (cx == 1) {
    if (cc == 0) return NodeClass::convex_cusp;
    if (cc == 1) return NodeClass::convex_concave_ridge;
    return NodeClass::mostly_concave_corner;
  }
  if (cx == 2) return cc == 0 ? NodeClass::convex_convex_ridge : NodeClass::dual_convex_corner;
  return cc == 0 ? NodeClass::pure_convex_corner : NodeClass::complex_corner;
}

const char* name(NodeClass c) {
  switch (c) {
    case NodeClass::normal:
      return "normal";
    case NodeClass::convex_cusp:
      return "convex_cusp";
    case NodeClass::concave_cusp:
      return "concave_cusp";
    case NodeClass::convex_convex_ridge:
      return "convex_convex_ridge";
    case NodeClass::convex_concave_ridge:
      return "convex_concave_ridge";
    case NodeClass::concave_concave_ridge:
      return "concave_concave_ridge";
    case NodeClass::pure_concave_corner:
      return "pure_concave_corner";
    case NodeClass::mostly_concave_corner:
      return "mostly_concave_corner";
    case NodeClass::dual_convex_corner:
      return "dual_convex_corner";
    case NodeClass::pure_convex_corner:
      return "pure_convex_corner";
    case NodeClass::complex_corner:
      return "complex_corner";
    case NodeClass::non_lipschitz:
      return "non_lipschitz";
  }
  return "unknown";
}

const char* name(EdgeKind k) {
  switch (k) {
    case EdgeKind::normal:
      return "normal";
    case EdgeKind::convex_ridge:
      return "convex_ridge";
    case EdgeKind::concave_ridge:
      return "concave_ridge";
  }
  return "unknown";
}

NodeClass node_class_from_name(const std::string& s) {
  for (int i = 0; i < node_class_count; ++i)
    if (s == name(static_cast<NodeClass>(i))) return static_cast<NodeClass>(i);
  throw std::out_of_range("unknown node class '" + s + "'");
}

}  // namespace prismesh
