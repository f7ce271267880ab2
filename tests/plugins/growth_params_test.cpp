// prismesh tests — resolving h1, r, N, H.
#include "plugins/layers/growth_params.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace prismesh {

TEST(GrowthParams, DefaultsFromChord) {
  ResolvedGrowth g = resolve_growth({}, 2.0);
  EXPECT_DOUBLE_EQ(g.law.h1, 2e-4);
  EXPECT_NEAR(g.law.total(), 0.02, 1e-10);
  EXPECT_NEAR(g.law.r, 1.2, 0.05);
  EXPECT_GE(g.law.n, 10);
}

TEST(GrowthParams, AnyThreeDetermineTheFourth) {
  GrowthRequest q;
  q.h1 = 1e-3, q.r = 1.1, q.n = 10;
  EXPECT_NEAR(resolve_growth(q, 1).law.total(), 1e-3 * (std::pow(1.1, 10) - 1) / 0.1, 1e-15);
  GrowthRequest q2;
  q2.h1 = 1e-3, q2.n = 10, q2.H = 0.05;
  ResolvedGrowth g2 = resolve_growth(q2, 1);
  EXPECT_NEAR(g2.law.total(), 0.05, 1e-10);
  EXPECT_DOUBLE_EQ(g2.law.h1, 1e-3);
  GrowthRequest q3;
  q3.r = 1.3, q3.n = 8, q3.H = 0.1;
  ResolvedGrowth g3 = resolve_growth(q3, 1);
  EXPECT_NEAR(g3.law.total(), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(g3.law.r, 1.3);
}

TEST(GrowthParams, ContradictionsFail) {
  GrowthRequest all;
  all.h1 = 1e-3, all.r = 1.1, all.n = 10, all.H = 1;
  EXPECT_THROW(resolve_growth(all, 1), InputError);
  GrowthRequest thin;
  thin.h1 = 0.1, thin.H = 0.05;
  EXPECT_THROW(resolve_growth(thin, 1), InputError);
  // r = 1.2 by default and N = 10000: 1.2^10000 overflows, named rather than grown to infinity.
  GrowthRequest overflow;
  overflow.n = 10000;
  try {
    resolve_growth(overflow, 1);
    FAIL() << "an infinite total height was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("infinite total height"), std::string::npos) << e.what();
  }
  overflow.n = 3000;  // 1.2^3000 = 1e237 is finite: the farfield check is what stops it
  EXPECT_NO_THROW(resolve_growth(overflow, 1));
}

// A growth law that cannot give what was asked is an error naming h1, r, N and H, never one
// layer of h1 (lround of an infinite or NaN layer count used to give N = 1, exit 0).
TEST(GrowthParams, AnUnreachableHeightIsNamed) {
  auto error = [](GrowthRequest q) {
    try {
      resolve_growth(q, 1);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  GrowthRequest shrinking;
  shrinking.r = 0.5;
  EXPECT_EQ(error(shrinking),
            "layers: layers growing by r = 0.5 from h1 = 0.0001 never reach H = 0.01 (they "
            "approach h1 / (1 - r) = 0.0002): raise r or h1, or lower H");
  GrowthRequest tall;
  tall.H = 1e308;
  EXPECT_NE(error(tall).find("give an infinite total height"), std::string::npos) << error(tall);
  GrowthRequest slow;
  slow.r = 1, slow.h1 = 1e-12;
  EXPECT_EQ(error(slow),
            "layers: reaching H = 0.01 from h1 = 1e-12 at r = 1 takes more than 10000 layers: "
            "raise h1 or r, or lower H");
  GrowthRequest one;
  one.n = 1, one.H = 1;
  EXPECT_EQ(error(one),
            "layers: no growth ratio up to 10 reaches H from h1 in N layers (h1 = 0.0001, r = 10, "
            "N = 1, H = 1): lower H or raise h1 or N");
  // What is met is met exactly.
  GrowthRequest ok;
  ok.r = 1.15, ok.H = 0.02;
  EXPECT_NEAR(resolve_growth(ok, 1).law.total(), 0.02, 1e-12);
}

}  // namespace prismesh
