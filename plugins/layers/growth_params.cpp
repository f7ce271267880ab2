// prismesh — growth function resolution.
#include "plugins/layers/growth_params.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace prismesh {
namespace {

double total(double h1, double r, int n) { return GrowthLaw{h1, r, n}.total(); }

std::string law(double h1, double r, int n, double H) {
  std::ostringstream e;
  e.precision(6);
  e << "h1 = " << h1 << ", r = " << r << ", N = " << n << ", H = " << H;
  return e.str();
}

// r with total(h1, r, n) = H: total is increasing in r, bisection on [1e-6, 10].
double solve_ratio(double h1, int n, double H) {
  double lo = 1e-6, hi = 10;
  if (!(total(h1, hi, n) >= H))
    throw InputError("layers", "no growth ratio up to 10 reaches H from h1 in N layers (" +
                                   law(h1, hi, n, H) + "): lower H or raise h1 or N");
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    (total(h1, mid, n) < H ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// N layers from h1 at ratio r to reach H, or an error naming why none does.
int layers_to_reach(double h1, double r, double H) {
  const double a = H * (r - 1) / h1;  // r^N = 1 + a; in logarithms where a overflows
  const double x = std::abs(r - 1) < 1e-12 ? H / h1
                   : std::isinf(a) && r > 1
                       ? (std::log(H) - std::log(h1) + std::log(r - 1)) / std::log(r)
                       : std::log1p(a) / std::log(r);
  if (std::isfinite(x) && x < 10000.5) return std::max(1, static_cast<int>(std::lround(x)));
  std::ostringstream e;
  e.precision(6);
  if (r < 1 && H * (1 - r) >= h1)
    e << "layers growing by r = " << r << " from h1 = " << h1 << " never reach H = " << H
      << " (they approach h1 / (1 - r) = " << h1 / (1 - r) << "): raise r or h1, or lower H";
  else
    e << "reaching H = " << H << " from h1 = " << h1 << " at r = " << r
      << " takes more than 10000 layers: raise h1 or r, or lower H";
  throw InputError("layers", e.str());
}

}  // namespace

ResolvedGrowth resolve_growth(const GrowthRequest& q, double ref, double h1_floor) {
  const int given = q.h1.has_value() + q.r.has_value() + q.H.has_value() + q.n.has_value();
  if (given == 4)
    throw InputError("layers", "give at most three of h1, r, N, H (the fourth follows)");
  std::ostringstream d;
  double h1 = q.h1.value_or(1e-4 * ref);
  if (!q.h1) {
    // Raised for the first cells' aspect ratio, but no higher than leaves layers to grow.
    const double H = q.H.value_or(0.01 * ref);
    const double most = std::min(H / 4, q.n ? H / *q.n : H);
    const double raised = std::min(h1_floor, most);
    if (raised > h1) {
      h1 = raised;
      d << "h1 = " << h1 / ref << " reference length, raised from 1e-4 for the first cells' "
        << "aspect ratio; ";
    } else {
      d << "h1 = 1e-4 reference length; ";
    }
  }
  if (q.H && *q.H <= h1) throw InputError("layers", "H must be larger than h1");
  int n = 0;
  double r = 0;
  std::optional<double> H;  // the total height asked for, which the law must meet
  if (q.n && q.H) {
    n = *q.n;
    H = *q.H;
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
    H = q.H.value_or(0.01 * ref);
    if (!q.H) d << "H = 0.01 reference length; ";
    // N from h1, r, H, then r adjusted so the total height is H exactly.
    n = layers_to_reach(h1, r, *H);
    if (n > 1) r = solve_ratio(h1, n, *H);
    d << "N from H; ";
  }
  if (n < 1 || n > 10000) throw InputError("layers", "N must be between 1 and 10000");
  if (!(r > 0) || !(h1 > 0) || !std::isfinite(h1))
    throw InputError("layers", "the growth law is not positive (" + law(h1, r, n, H.value_or(0)) +
                                   "): r^N overflows or underflows; lower N or bring r nearer 1");
  const double reached = total(h1, r, n);
  if (!std::isfinite(reached)) {
    std::ostringstream e;
    e << "h1 = " << h1 << ", r = " << r << ", N = " << n
      << " give an infinite total height (r^N overflows): lower N or r";
    throw InputError("layers", e.str());
  }
  // What was asked must be what the law gives: one layer of h1 is not H (r^N, rounding of N).
  if (H && std::abs(reached - *H) > 1e-6 * *H) {
    std::ostringstream e;
    e << "the growth law " << law(h1, r, n, reached) << " does not reach the H = " << *H
      << " asked: give h1, r or N that can";
    throw InputError("layers", e.str());
  }
  std::string s = d.str();
  if (s.size() > 2) s.resize(s.size() - 2);
  return {GrowthLaw{h1, r, n}, s};
}

}  // namespace prismesh
