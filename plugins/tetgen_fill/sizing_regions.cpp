// prismesh — sizing regions (sizing_regions.h).
//
// Why surfaces and not clouds: TetGen's refinement meets every target it is given inside a
// surface of equal targets, and a graded cloud of free points costs fill quality
// (tetgen_fill.cpp); the halos state the grading outside as the sizing shells do round the wall.
#include "plugins/tetgen_fill/sizing_regions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace prismesh {

const char* const regions_doc =
    "target edge lengths in parts of the fill, graded out at `grading`, in model units: a list "
    "of {box: [x0, y0, z0, x1, y1, z1], size: s}, {cylinder: [x0, y0, z0, x1, y1, z1, radius], "
    "size: s} (the axis' two ends) and {wake: {direction: [1, 0, 0], length: l, size: s, "
    "growth: g}} (from the envelope's downstream end across its extent, the size growing by g "
    "per unit length)";

namespace {

double required_length(Params& p, const std::string& key, const std::string& doc) {
  const std::optional<double> v = p.number_or_auto(key, doc, Range::positive());
  if (!v) p.fail(key, "is required (a positive length in model units)");
  return *v;
}

RegionSpec read_box(Params& e, RegionSpec r) {
  r.kind = RegionKind::box;
  r.coords = e.numbers("box", 6, "the box's corners: x0, y0, z0, x1, y1, z1");
  for (int k = 0; k < 3; ++k)
    if (!(r.coords[k + 3] > r.coords[k])) e.fail("box", "must have x1 > x0, y1 > y0 and z1 > z0");
  r.size = required_length(e, "size", "target edge length inside");
  return r;
}

RegionSpec read_cylinder(Params& e, RegionSpec r) {
  r.kind = RegionKind::cylinder;
  r.coords = e.numbers("cylinder", 7, "the axis' ends x0, y0, z0, x1, y1, z1 and the radius");
  const Vec3 a(r.coords[0], r.coords[1], r.coords[2]), b(r.coords[3], r.coords[4], r.coords[5]);
  if (!((b - a).norm() > 0) || !(r.coords[6] > 0))
    e.fail("cylinder", "must have two distinct axis ends and a positive radius");
  r.size = required_length(e, "size", "target edge length inside");
  return r;
}

RegionSpec read_wake(Params& e, RegionSpec r) {
  r.kind = RegionKind::wake;
  Params w = e.block("wake", "direction, length, size, growth");
  const std::vector<double> d = w.numbers("direction", 3, "downstream; default [1, 0, 0]");
  if (!d.empty()) {
    r.direction = Vec3(d[0], d[1], d[2]);
    if (!(r.direction.norm() > 0)) w.fail("direction", "must not be zero");
    r.direction.normalize();
  }
  r.length = required_length(w, "length", "how far downstream the wake reaches");
  r.size = required_length(w, "size", "target edge length at the wake's start");
  r.growth = w.number("growth", 0, "size added per unit length downstream", Range::non_negative());
  w.done();
  return r;
}

// An orthonormal u, v across unit w (Eigen's, as polygon.cpp's: fixed for a given w).
void frame(const Vec3& w, Vec3& u, Vec3& v) { u = w.unitOrthogonal(), v = w.cross(u); }

// Stations along w over [-d, length + d], spaced by the target there (plus `extra`), the last
// at the end: the steps shrink a little so that they fit.
std::vector<double> stations(const SizingRegion& r, double d, double extra) {
  const double end = r.length + d;
  std::vector<double> s{-d};
  while (s.back() < end) s.push_back(s.back() + r.target(s.back()) + extra);
  const double scale = (end + d) / (s.back() + d);
  for (double& x : s) x = -d + (x + d) * scale;
  s.back() = end;
  return s;
}

int steps(double length, double t) {
  return std::max(1, static_cast<int>(std::lround(length / t)));
}

// The box (or wake) grown by d: at each station a ring round its cross-section, full grids at
// the two ends.
void sample_box(const SizingRegion& r, double d, double extra, std::vector<Vec3>& points,
                std::vector<double>& target) {
  const std::vector<double> s = stations(r, d, extra);
  const double A = r.a + 2 * d, B = r.b + 2 * d;
  for (size_t k = 0; k < s.size(); ++k) {
    const double t = r.target(s[k]) + extra;
    const int nu = steps(A, t), nv = steps(B, t);
    const bool cap = k == 0 || k + 1 == s.size();
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv;) {
        points.push_back(r.o + (-d + A * i / nu) * r.u + (-d + B * j / nv) * r.v + s[k] * r.w);
        target.push_back(t);
        j = cap || i == 0 || i == nu || j == nv ? j + 1 : nv;  // inside a ring: its two sides
      }
  }
}

// A ring of radius rho at station s, its points spaced about t.
void ring(const SizingRegion& r, double rho, double s, double t, std::vector<Vec3>& points,
          std::vector<double>& target) {
  const int n = std::max(6, steps(2 * M_PI * rho, t));
  for (int i = 0; i < n; ++i) {
    const double phi = 2 * M_PI * i / n;
    points.push_back(r.o + rho * (std::cos(phi) * r.u + std::sin(phi) * r.v) + s * r.w);
    target.push_back(t);
  }
}

// The cylinder grown by d: a ring at each station, discs of rings at the two ends.
void sample_cylinder(const SizingRegion& r, double d, double extra, std::vector<Vec3>& points,
                     std::vector<double>& target) {
  const std::vector<double> s = stations(r, d, extra);
  const double R = r.a + d;
  for (size_t k = 0; k < s.size(); ++k) {
    const double t = r.target(s[k]) + extra;
    if (k != 0 && k + 1 != s.size()) {
      ring(r, R, s[k], t, points, target);
      continue;
    }
    points.push_back(r.o + s[k] * r.w);
    target.push_back(t);
    const int m = steps(R, t);
    for (int j = 1; j <= m; ++j) ring(r, R * j / m, s[k], t, points, target);
  }
}

}  // namespace

std::vector<RegionSpec> read_regions(Params& p) {
  std::vector<RegionSpec> out;
  for (Params& e : p.sequence("regions", regions_doc)) {
    RegionSpec r;
    r.where = e.where("");
    const int shapes = e.has("box") + e.has("cylinder") + e.has("wake");
    if (shapes != 1)
      throw InputError(r.where, p.stage() +
                                    ".regions: each entry takes one of box, cylinder "
                                    "or wake");
    out.push_back(e.has("box")        ? read_box(e, r)
                  : e.has("cylinder") ? read_cylinder(e, r)
                                      : read_wake(e, r));
    e.done();
  }
  return out;
}

double SizingRegion::target(double s) const { return size + growth * std::clamp(s, 0.0, length); }

double SizingRegion::distance(const Vec3& x, double* s) const {
  const Vec3 p = x - o;
  const double pw = p.dot(w), cw = std::clamp(pw, 0.0, length);
  if (s) *s = cw;
  if (kind == RegionKind::cylinder) {
    const double dr = std::max(0.0, (p - pw * w).norm() - a);
    return std::hypot(pw - cw, dr);
  }
  const double pu = p.dot(u), pv = p.dot(v);
  const Vec3 off(pu - std::clamp(pu, 0.0, a), pv - std::clamp(pv, 0.0, b), pw - cw);
  return off.norm();
}

double SizingRegion::field(const Vec3& x, double grading) const {
  double s = 0;
  const double d = distance(x, &s);
  if (d == 0) return target(s);
  if (!(grading > 0)) return std::numeric_limits<double>::infinity();
  return target(s) + grading * d;
}

double SizingRegion::volume() const {
  return kind == RegionKind::cylinder ? M_PI * a * a * length : a * b * length;
}

double SizingRegion::area() const {
  return kind == RegionKind::cylinder ? 2 * M_PI * a * (length + a)
                                      : 2 * (a * b + (a + b) * length);
}

std::vector<SizingRegion> place_regions(const std::vector<RegionSpec>& specs,
                                        const std::vector<Vec3>& envelope) {
  std::vector<SizingRegion> out;
  for (const RegionSpec& q : specs) {
    SizingRegion r;
    r.kind = q.kind, r.size = q.size, r.growth = q.growth;
    const std::vector<double>& c = q.coords;
    if (q.kind == RegionKind::box) {
      r.o = Vec3(c[0], c[1], c[2]), r.u = Vec3::UnitX(), r.v = Vec3::UnitY(), r.w = Vec3::UnitZ();
      r.a = c[3] - c[0], r.b = c[4] - c[1], r.length = c[5] - c[2];
    } else if (q.kind == RegionKind::cylinder) {
      const Vec3 e0(c[0], c[1], c[2]), e1(c[3], c[4], c[5]);
      r.o = e0, r.length = (e1 - e0).norm(), r.w = (e1 - e0) / r.length, r.a = c[6];
      frame(r.w, r.u, r.v);
    } else {
      r.w = q.direction, r.length = q.length;
      frame(r.w, r.u, r.v);
      double s0 = -1e300, u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
      for (const Vec3& x : envelope) {
        s0 = std::max(s0, x.dot(r.w));
        u0 = std::min(u0, x.dot(r.u)), u1 = std::max(u1, x.dot(r.u));
        v0 = std::min(v0, x.dot(r.v)), v1 = std::max(v1, x.dot(r.v));
      }
      r.o = s0 * r.w + u0 * r.u + v0 * r.v, r.a = u1 - u0, r.b = v1 - v0;
    }
    out.push_back(r);
  }
  return out;
}

void sample_region(const SizingRegion& r, double grading, double L, std::vector<Vec3>& points,
                   std::vector<double>& target) {
  auto surface = [&](double d) {
    const double extra = grading * d;
    if (r.kind == RegionKind::cylinder)
      sample_cylinder(r, d, extra, points, target);
    else
      sample_box(r, d, extra, points, target);
  };
  surface(0);
  if (!(grading > 0)) return;
  for (double d = 4 * r.size / grading; r.size + grading * d < L; d *= 4) surface(d);
}

}  // namespace prismesh
