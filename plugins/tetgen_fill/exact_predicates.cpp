// prismesh — the exact predicates (exact_predicates.h).
#include "plugins/tetgen_fill/exact_predicates.h"

#include <cmath>
#include <mutex>

// libtet's predicates (tetgen.h declares only exactinit).
void exactinit(int verbose, int noexact, int nofilter, double maxx, double maxy, double maxz);
double orient2d(double* pa, double* pb, double* pc);
double incircle(double* pa, double* pb, double* pc, double* pd);
double orient3dadapt(double* pa, double* pb, double* pc, double* pd, double permanent);

namespace prismesh {
namespace {

double* raw(const Vec2& p) { return const_cast<double*>(p.data()); }
double* raw(const Vec3& p) { return const_cast<double*>(p.data()); }

// exactinit's constants (the machine epsilon, the splitter) are the same whoever calls it; its
// static filter for orient3d is scaled to the bounding box TetGen passes on each run, so libtet's
// orient3d is exact only for points inside the last run's box. exact_orient3d applies
// Shewchuk's own per-determinant bound instead, which needs no box.
void init() {
  static std::once_flag once;
  std::call_once(once, [] { ::exactinit(0, 0, 1, 1, 1, 1); });
}

}  // namespace

double exact_orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  init();
  return ::orient2d(raw(a), raw(b), raw(c));
}

double exact_incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  init();
  return ::incircle(raw(a), raw(b), raw(c), raw(d));
}

// Shewchuk's orient3d (positive when d lies below the plane of a, b, c seen counterclockwise,
// the opposite sign of prismesh::orient3d's triple product): the rounded determinant where it
// exceeds its error bound (his o3derrboundA times the permanent), else his adaptive exact one.
double exact_orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  init();
  const Vec3 A = a - d, B = b - d, C = c - d;
  const double bc = B.x() * C.y(), cb = C.x() * B.y(), ca = C.x() * A.y(), ac = A.x() * C.y(),
               ab = A.x() * B.y(), ba = B.x() * A.y();
  const double det = A.z() * (bc - cb) + B.z() * (ca - ac) + C.z() * (ab - ba);
  const double permanent = (std::abs(bc) + std::abs(cb)) * std::abs(A.z()) +
                           (std::abs(ca) + std::abs(ac)) * std::abs(B.z()) +
                           (std::abs(ab) + std::abs(ba)) * std::abs(C.z());
  constexpr double epsilon = 0x1p-53;
  constexpr double bound = (7.0 + 56.0 * epsilon) * epsilon;
  if (std::abs(det) > bound * permanent) return -det;
  return -::orient3dadapt(raw(a), raw(b), raw(c), raw(d), permanent);
}

}  // namespace prismesh
