// prismesh tests — the first height from y+ (core/yplus.h, plugins/layers/yplus.h): White's
// correlation at hand-computed points, the flow given as Re or as velocity, density and viscosity,
// and the combinations that are refused before any meshing.
#include "plugins/layers/yplus.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/pipeline.h"

namespace prismesh {
namespace {

// Re = 1e6: 1e6^(1/7) = 7.1969, Cf = 0.026 / 7.1969 = 3.6127e-3, sqrt(Cf / 2) = 0.042501, so
// y+ = 1 is h1 = 1 / (1e6 x 0.042501) = 2.3529e-5 reference lengths (by hand; the y+
// calculators that use White's formula give the same 2.35e-5 m for a 1 m plate).
TEST(Yplus, WhitesFlatPlateAtHandComputedPoints) {
  EXPECT_NEAR(skin_friction(1e6), 3.6127e-3, 1e-6);
  EXPECT_NEAR(yplus_height(1, 1e6, 1), 2.3529e-5, 2e-9);
  // The RANS wing: Re = 3e6, y+ = 1 is about 1e-5 chord (8.48e-6).
  EXPECT_NEAR(yplus_height(1, 3e6, 1), 8.48e-6, 2e-8);
  // h1 is linear in y+ and in the reference length, and falls as Re^(-13/14): a little slower
  // than 1/Re, as the skin friction falls too.
  EXPECT_NEAR(yplus_height(30, 3e6, 2), 60 * yplus_height(1, 3e6, 1), 1e-18);
  EXPECT_NEAR(yplus_height(1, 6e6, 1) / yplus_height(1, 3e6, 1), std::pow(2.0, -13.0 / 14), 1e-12);
}

Params layer_params(const std::string& yaml) {
  return Params(YAML::Load(yaml), "layers", "p.yaml");
}

TEST(Yplus, FlowAsReynoldsOrAsItsParts) {
  Params a = layer_params("{yplus: 1, reynolds: 3.42e6}");
  const YplusRequest by_re = YplusRequest::read(a, false);
  Params b = layer_params("{yplus: 1, velocity: 50, density: 1.225, viscosity: 1.79e-5}");
  const YplusRequest by_flow = YplusRequest::read(b, false);
  EXPECT_NEAR(by_flow.re(1), 50 * 1.225 / 1.79e-5, 1e-3);
  EXPECT_NEAR(by_flow.re(1), by_re.re(1), 0.01 * by_re.re(1));
  EXPECT_DOUBLE_EQ(by_flow.re(2), 2 * by_flow.re(1));  // per reference length
  EXPECT_NE(by_re.derived(1).find("White's Cf = 0.026 Re^-1/7"), std::string::npos);
}

std::string refusal(const std::string& layers) {
  try {
    Pipeline::parse(
        "stages:\n  - read_surface: {input: x.stl}\n  - classify\n  - normals\n"
        "  - layers: " +
            layers + "\n",
        "p.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Yplus, ContradictionsAreRefusedAtLoad) {
  EXPECT_NE(refusal("{yplus: 1, reynolds: 3e6, h1: 1e-5}").find("both set the first height"),
            std::string::npos);
  EXPECT_NE(refusal("{yplus: 1}").find("needs the flow"), std::string::npos);
  EXPECT_NE(refusal("{yplus: 1, reynolds: 3e6, velocity: 50}").find("give one"), std::string::npos);
  EXPECT_NE(refusal("{yplus: 1, velocity: 50, density: 1}").find("needs all three"),
            std::string::npos);
  EXPECT_NE(refusal("{reynolds: 3e6}").find("only read with layers.yplus"), std::string::npos);
  EXPECT_NE(refusal("{yplus: 1, reynolds: 3e6, r: 1.2, N: 30, H: 0.01}").find("at most two"),
            std::string::npos);
  EXPECT_NE(refusal("{yplus: -1, reynolds: 3e6}").find("layers.yplus must be positive"),
            std::string::npos);
  const std::string line = refusal("{yplus: 1, reynolds: 3e6, h1: 1e-5}");
  EXPECT_NE(line.find("p.yaml:5"), std::string::npos) << line;
  EXPECT_EQ(refusal("{yplus: 1, reynolds: 3e6, N: 30}"), "");
}

}  // namespace
}  // namespace prismesh
