// prismesh — the symmetry plane's facet.
#include "plugins/tetgen_fill/plane_facet.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace prismesh {
namespace {

using P2 = Eigen::Vector2d;

double segment_distance(const P2& x, const P2& a, const P2& b) {
  const P2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - x).norm();
}

// The plane's points between the outline and the trace: the leaves of a quadtree over the
// outline's box, each split until no larger than the spacing asked at its centre, a point at
// each leaf's centre inside the outline, outside the trace's loops and clear of both.
class PlaneSampler {
 public:
  PlaneSampler(std::vector<std::array<P2, 2>> trace, std::vector<double> seg_target,
               const std::vector<std::array<P2, 2>>& outline, double L, double grading)
      : trace_(std::move(trace)), target_(std::move(seg_target)), L_(L), g_(grading) {
    edges_ = trace_;
    edges_.insert(edges_.end(), outline.begin(), outline.end());
  }

  void sample(const P2& lo, const P2& hi, std::vector<P2>& out, std::vector<double>& size) const {
    const P2 extent = hi - lo;
    const int nu = std::max(1, static_cast<int>(std::ceil(extent.x() / L_ - 1e-9)));
    const int nw = std::max(1, static_cast<int>(std::ceil(extent.y() / L_ - 1e-9)));
    const P2 step(extent.x() / nu, extent.y() / nw);
    for (int j = 0; j < nw; ++j)
      for (int i = 0; i < nu; ++i) {
        const P2 a = lo + P2(i * step.x(), j * step.y());
        split(a, a + step, 0, out, size);
      }
  }

 private:
  // The spacing asked at x: the trace's, grown by the grading with distance, at most L.
  double spacing(const P2& x) const {
    double s = L_;
    for (size_t k = 0; k < trace_.size(); ++k)
      s = std::min(s, target_[k] + g_ * segment_distance(x, trace_[k][0], trace_[k][1]));
    return s;
  }
  double clearance(const P2& x) const {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& s : edges_) d = std::min(d, segment_distance(x, s[0], s[1]));
    return d;
  }
  // In the facet (inside the outline, outside the trace's loops): an odd number of their
  // segments cross the ray from x along +u.
  bool in_facet(const P2& x) const {
    bool in = false;
    for (const auto& s : edges_) {
      const P2 &a = s[0], &b = s[1];
      if ((a.y() > x.y()) == (b.y() > x.y())) continue;
      const double u = a.x() + (x.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (u > x.x()) in = !in;
    }
    return in;
  }
  void split(const P2& a, const P2& b, int depth, std::vector<P2>& out,
             std::vector<double>& size) const {
    constexpr int max_depth = 40;
    const P2 c = 0.5 * (a + b);
    const double h = (b - a).maxCoeff(), s = spacing(c);
    if (h > s && depth < max_depth) {
      const P2 m = c;
      split(a, m, depth + 1, out, size);
      split(P2(m.x(), a.y()), P2(b.x(), m.y()), depth + 1, out, size);
      split(P2(a.x(), m.y()), P2(m.x(), b.y()), depth + 1, out, size);
      split(m, b, depth + 1, out, size);
      return;
    }
    if (!in_facet(c) || clearance(c) < 0.4 * h) return;
    out.push_back(c);
    size.push_back(s);
  }

  std::vector<std::array<P2, 2>> trace_, edges_;  // edges_: the trace's and the outline's
  std::vector<double> target_;
  double L_, g_;
};

// Open edges (used by one triangle) of triangles [begin, end) of `t`, as point pairs, in order.
std::vector<std::array<int, 2>> open_edges(const std::vector<std::array<int, 3>>& t, size_t begin,
                                           size_t end) {
  std::map<std::array<int, 2>, int> uses;
  for (size_t f = begin; f < end; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = t[f][k], b = t[f][(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<std::array<int, 2>> open;
  for (const auto& [e, n] : uses)
    if (n == 1) open.push_back(e);
  return open;
}

}  // namespace

PlaneFacet plane_facet(const SymmetryPlane& P, const TetgenInput& in, size_t envelope_triangles,
                       double L, double grading) {
  const int u = (P.axis + 1) % 3, w = (P.axis + 2) % 3;
  auto flat = [&](const Vec3& x) { return P2(x[u], x[w]); };
  PlaneFacet F;
  const std::vector<std::array<int, 2>> traced = open_edges(in.triangles, 0, envelope_triangles);
  std::vector<std::array<P2, 2>> trace;
  std::vector<double> target;
  for (const auto& e : traced) {
    trace.push_back({flat(in.points[e[0]]), flat(in.points[e[1]])});
    target.push_back(0.5 * (in.target[e[0]] + in.target[e[1]]));
  }
  const std::vector<std::array<int, 2>> outline =
      open_edges(in.triangles, envelope_triangles, in.triangles.size());
  P2 lo = P2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::vector<std::array<P2, 2>> rim;
  for (const auto& e : outline) {
    rim.push_back({flat(in.points[e[0]]), flat(in.points[e[1]])});
    for (const P2& x : rim.back()) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  }
  // The outline first. TetGen's handling of this facet depends on its polygons' order: the half
  // octahedron at layers.H = 0.12 failed with the trace first (an assertion in slocate), a half
  // star-profile prism fails with the outline first (recoversubfaces) and fills with the trace
  // first; finish_fill tries the other order when one fails (bench/RESULTS.md).
  F.segments = outline;
  F.outline = outline.size();
  F.segments.insert(F.segments.end(), traced.begin(), traced.end());
  std::vector<P2> points;
  PlaneSampler(std::move(trace), std::move(target), std::move(rim), L, grading)
      .sample(lo, hi, points, F.target);
  for (const P2& p : points) {
    Vec3 x;
    x[P.axis] = P.value, x[u] = p.x(), x[w] = p.y();
    F.points.push_back(x);
  }
  return F;
}

}  // namespace prismesh
