// prismesh — small vector helpers on Eigen types shared by all stages.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <string>

namespace prismesh {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

inline double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a));
}

inline Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b - a).cross(c - a);
}

inline bool finite(const Vec3& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// Spherical interpolation between unit vectors a (t = 0) and b (t = 1).
inline Vec3 slerp(const Vec3& a, const Vec3& b, double t) {
  const double w = std::acos(std::max(-1.0, std::min(1.0, a.dot(b))));
  if (w < 1e-12) return a;
  return ((std::sin((1 - t) * w) * a + std::sin(t * w) * b) / std::sin(w)).normalized();
}

inline std::string to_string(const Vec3& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

}  // namespace prismesh
