// prismesh — resolving the growth function from what the user gave (ALGORITHM.md Sec. 0: any
// two or three of h1, r, N, H; the rest derived, defaults from the reference length: h1 = 1e-4,
// r = 1.2, H = 0.01 of it).
#pragma once
#include <optional>
#include <string>

#include "core/growth.h"

namespace prismesh {

struct GrowthRequest {
  std::optional<double> h1, r, H;
  std::optional<int> n;
};

struct ResolvedGrowth {
  GrowthLaw law;
  std::string derived;  // which values were derived, e.g. "h1 = 1e-4 reference length; r solved"
};

// Throws InputError("layers", ...) when the values contradict each other. An h1 not given is
// 1e-4 reference length, raised to `h1_floor` (the least height at which the first cells keep their
// aspect ratio bound, first_height.h) but to no more than a quarter of H, or H / N.
ResolvedGrowth resolve_growth(const GrowthRequest& q, double ref, double h1_floor = 0);

}  // namespace prismesh
