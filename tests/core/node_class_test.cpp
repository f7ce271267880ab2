// prismesh tests — Table 1 by ridge counts.
#include "core/node_class.h"

#include <gtest/gtest.h>

namespace prismesh {

TEST(NodeClass, Table1ByRidgeCounts) {
  EXPECT_EQ(classify_counts(0, 0), NodeClass::normal);
  EXPECT_EQ(classify_counts(1, 0), NodeClass::convex_cusp);
  EXPECT_EQ(classify_counts(0, 1), NodeClass::concave_cusp);
  EXPECT_EQ(classify_counts(2, 0), NodeClass::convex_convex_ridge);
  EXPECT_EQ(classify_counts(1, 1), NodeClass::convex_concave_ridge);
  EXPECT_EQ(classify_counts(0, 2), NodeClass::concave_concave_ridge);
  EXPECT_EQ(classify_counts(0, 3), NodeClass::pure_concave_corner);
  EXPECT_EQ(classify_counts(0, 7), NodeClass::pure_concave_corner);
  EXPECT_EQ(classify_counts(1, 2), NodeClass::mostly_concave_corner);
  EXPECT_EQ(classify_counts(1, 5), NodeClass::mostly_concave_corner);
  EXPECT_EQ(classify_counts(2, 1), NodeClass::dual_convex_corner);
  EXPECT_EQ(classify_counts(2, 4), NodeClass::dual_convex_corner);
  EXPECT_EQ(classify_counts(3, 0), NodeClass::pure_convex_corner);
  EXPECT_EQ(classify_counts(6, 0), NodeClass::pure_convex_corner);
  EXPECT_EQ(classify_counts(3, 1), NodeClass::complex_corner);
  EXPECT_EQ(classify_counts(4, 3), NodeClass::complex_corner);
}

TEST(NodeClass, NamesRoundTrip) {
  for (int i = 0; i < node_class_count; ++i) {
    NodeClass c = static_cast<NodeClass>(i);
    EXPECT_EQ(node_class_from_name(name(c)), c);
  }
  EXPECT_THROW(node_class_from_name("saddle"), std::out_of_range);
}

}  // namespace prismesh
