// prismesh — resolving the growth function from what the user gave (ALGORITHM.md Sec. 0: any
// two or three of h1, r, N, H; the rest derived, defaults from the chord: h1 = 1e-4 chord,
// r = 1.2, H = 1% chord).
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
  std::string derived;  // which values were derived, e.g. "h1 = 1e-4 chord, r solved"
};

// Throws InputError("layers", ...) when the values contradict each other.
ResolvedGrowth resolve_growth(const GrowthRequest& q, double chord);

}  // namespace prismesh
