// prismesh — free points clear of the envelope (envelope_clearance.h).
#include "plugins/tetgen_fill/envelope_clearance.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/intersect.h"

namespace prismesh {
namespace {

std::vector<Box> boxes_of(const std::vector<std::array<Vec3, 3>>& tris) {
  std::vector<Box> b;
  b.reserve(tris.size());
  for (const auto& t : tris) b.push_back(Box::of(t[0], t[1], t[2]));
  return b;
}

// Squared distance from p to triangle abc: the nearest point by its Voronoi region of the
// triangle (corner, edge or face; Ericson, Real-Time Collision Detection, 5.1.5).
double distance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (ap - d1 / (d1 - d3) * ab).squaredNorm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (ap - d2 / (d2 - d6) * ac).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (bp - (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b)).squaredNorm();
  const double den = 1 / (va + vb + vc);
  return (ap - vb * den * ab - vc * den * ac).squaredNorm();
}

}  // namespace

EnvelopeClearance::EnvelopeClearance(const std::vector<Vec3>& points,
                                     const std::vector<double>& target,
                                     const std::vector<std::array<int, 3>>& triangles,
                                     double grading)
    : tris_([&] {
        std::vector<std::array<Vec3, 3>> t;
        t.reserve(triangles.size());
        for (const auto& f : triangles) t.push_back({points[f[0]], points[f[1]], points[f[2]]});
        return t;
      }()),
      grading_(grading),
      box_(Box::empty()),
      adt_(boxes_of(tris_)) {
  for (const auto& t : tris_)
    for (const Vec3& p : t) box_.extend(p);
  for (const auto& f : triangles)
    target_.push_back((target[f[0]] + target[f[1]] + target[f[2]]) / 3);
}

bool EnvelopeClearance::clear(const Vec3& x, double t, double coarser) const {
  // Beyond t / grading no triangle's graded target can be below t.
  const double r = std::max(t, t / grading_);
  const Box near{x - Vec3::Constant(r), x + Vec3::Constant(r)};
  if (!near.overlaps(box_)) return true;
  std::vector<int> cand;
  adt_.query(near, cand);
  for (int k : cand) {
    const double d = std::sqrt(distance2(x, tris_[k][0], tris_[k][1], tris_[k][2]));
    if (d < t || t > coarser * (target_[k] + grading_ * d)) return false;
  }
  return !inside(x);
}

// Parity of the crossings of three rays out of the envelope's box, nearly along the axes (thin
// boxes for the tree) but off them, so that a ray seldom grazes an edge; the majority decides
// where one does.
bool EnvelopeClearance::inside(const Vec3& x) const {
  if (((x.array() < box_.lo.array()) || (x.array() > box_.hi.array())).any()) return false;
  const double reach = 2 * (box_.hi - box_.lo).norm();
  const Vec3 dirs[3] = {Vec3(1, 7.31e-4, 4.17e-4), Vec3(6.13e-4, 1, 2.89e-4),
                        Vec3(3.77e-4, 5.21e-4, 1)};
  int votes = 0;
  std::vector<int> cand;
  for (const Vec3& d : dirs) {
    const Vec3 q = x + reach * d.normalized();
    cand.clear();
    adt_.query(Box{x.cwiseMin(q), x.cwiseMax(q)}, cand);
    int crossings = 0;
    for (int t : cand)
      crossings += segment_crosses_triangle(x, q, tris_[t][0], tris_[t][1], tris_[t][2]);
    votes += crossings % 2;
  }
  return votes >= 2;
}

}  // namespace prismesh
