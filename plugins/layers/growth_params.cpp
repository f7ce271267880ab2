// prismesh — growth function resolution.
#include "plugins/layers/growth_params.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace prismesh {
namespace {

double total(double h1, double r, int n) { return GrowthLaw{h1, r, n}.total(); }

// r with total(h1, r, n) = H: total is increasing in r, bisection on [1e-6, 10].
double solve_ratio(double h1, int n, double H) {
  double lo = 1e-6, hi = 10;
  if (total(h1, hi, n) < H) throw InputError("layers", "no growth ratio up to 10 reaches H");
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    (total(h1, mid, n) < H ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

ResolvedGrowth resolve_growth(const GrowthRequest& q, double chord) {
  const int given = q.h1.has_value() + q.r.has_value() + q.H.has_value() + q.n.has_value();
  if (given == 4)
    throw InputError("layers", "give at most three of h1, r, N, H (the fourth follows)");
  std::ostringstream d;
  double h1 = q.h1.value_or(1e-4 * chord);
  if (!q.h1) d << "h1 = 1e-4 chord; ";
  if (q.H && *q.H <= h1) throw InputError("layers", "H must be larger than h1");
  int n = 0;
  double r = 0;
  if (q.n && q.H) {
    n = *q.n;
    if (q.r) {  // r, N, H given: h1 follows
      r = *q.r;
      h1 = *q.H / total(1, r, n);
      d.str("");
      d << "h1 from r, N, H; ";
    } else {
      r = solve_ratio(h1, n, *q.H);
      d << "r solved for H; ";
    }
  } else if (q.n) {
    n = *q.n;
    r = q.r.value_or(1.2);
    if (!q.r) d << "r = 1.2; ";
    d << "H follows; ";
  } else {
    r = q.r.value_or(1.2);
    if (!q.r) d << "r = 1.2; ";
    const double H = q.H.value_or(0.01 * chord);
    if (!q.H) d << "H = 0.01 chord; ";
    // N from h1, r, H, then r adjusted so the total height is H exactly.
    double x = std::abs(r - 1) < 1e-12 ? H / h1 : std::log1p(H * (r - 1) / h1) / std::log(r);
    n = std::max(1, static_cast<int>(std::lround(x)));
    if (n > 1) r = solve_ratio(h1, n, H);
    d << "N from H; ";
  }
  if (n < 1 || n > 10000) throw InputError("layers", "N must be between 1 and 10000");
  if (!(r > 0) || !(h1 > 0)) throw InputError("layers", "growth function is not positive");
  if (!std::isfinite(total(h1, r, n))) {
    std::ostringstream e;
    e << "h1 = " << h1 << ", r = " << r << ", N = " << n
      << " give an infinite total height (r^N overflows): lower N or r";
    throw InputError("layers", e.str());
  }
  std::string s = d.str();
  if (s.size() > 2) s.resize(s.size() - 2);
  return {GrowthLaw{h1, r, n}, s};
}

}  // namespace prismesh
