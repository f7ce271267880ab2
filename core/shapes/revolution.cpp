// prismesh — surfaces of revolution.
#include "core/shapes/revolution.h"

#include <cmath>

#include "core/errors.h"

namespace prismesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Samples one piece at a spacing that follows h, by arc length over a dense pre-sampling.
std::vector<Eigen::Vector2d> sample_piece(const ProfilePiece& f, const Spacing& h) {
  const int dense = 4000;
  std::vector<Eigen::Vector2d> p(dense + 1);
  std::vector<double> s(dense + 1, 0.0);  // "arc length in units of local spacing"
  for (int i = 0; i <= dense; ++i) p[i] = f(static_cast<double>(i) / dense);
  for (int i = 1; i <= dense; ++i) {
    Eigen::Vector2d m = 0.5 * (p[i] + p[i - 1]);
    s[i] = s[i - 1] + (p[i] - p[i - 1]).norm() / h(m.x(), m.y());
  }
  // Two segments at least: a piece from pole to pole (a sphere coarser than its radius) keeps a
  // ring between its poles.
  const int n = std::max(2, static_cast<int>(std::lround(s[dense])));
  std::vector<Eigen::Vector2d> out;
  int j = 0;
  for (int k = 0; k <= n; ++k) {
    double target = s[dense] * k / n;
    while (j + 1 < dense && s[j + 1] < target) ++j;  // s[dense] n / n may round above s[dense]
    double w = s[j + 1] > s[j] ? (target - s[j]) / (s[j + 1] - s[j]) : 0.0;
    w = std::min(1.0, std::max(0.0, w));
    out.push_back(k == n ? p[dense]
                         : Eigen::Vector2d((1 - w) * p[j] + w * p[std::min(j + 1, dense)]));
  }
  return out;
}

}  // namespace

double revolved_triangles(const std::vector<ProfilePiece>& pieces, const Spacing& h) {
  const int coarse = 1000;
  double count = 0;
  for (const auto& f : pieces) {
    Eigen::Vector2d a = f(0);
    for (int i = 1; i <= coarse; ++i) {
      const Eigen::Vector2d b = f(static_cast<double>(i) / coarse), m = 0.5 * (a + b);
      const double hm = h(m.x(), m.y());
      count += 2 * (b - a).norm() / hm * std::max(3.0, 2 * kPi * m.y() / hm);
      a = b;
    }
  }
  return count;
}

Triangulation revolve(const std::vector<ProfilePiece>& pieces, const Spacing& h, bool closed,
                      bool half) {
  if (half && closed) throw GeometryError("a half revolution of a closed profile");
  std::vector<Eigen::Vector2d> prof;
  for (const auto& piece : pieces) {
    auto s = sample_piece(piece, h);
    if (!prof.empty()) s.erase(s.begin());  // shared corner
    prof.insert(prof.end(), s.begin(), s.end());
  }
  if (closed) prof.pop_back();  // last == first
  const double axis_tol = 1e-12;
  Triangulation T;
  struct Ring {
    int first, n;
    double phase;
  };
  std::vector<Ring> rings;
  for (size_t i = 0; i < prof.size(); ++i) {
    const double x = prof[i].x(), rho = prof[i].y();
    Ring r{static_cast<int>(T.points.size()), 1, 0.0};
    if (rho <= axis_tol) {
      if (closed || (i != 0 && i + 1 != prof.size()))
        throw GeometryError("profile touches the axis away from its ends");
      T.points.emplace_back(x, 0, 0);
    } else if (half) {
      // Half a ring: n segments from theta = -pi/2 to pi/2, its ends exactly at y = 0.
      r.n = std::max(2, static_cast<int>(std::lround(kPi * rho / h(x, rho))));
      for (int k = 0; k <= r.n; ++k) {
        const double th = kPi * (static_cast<double>(k) / r.n - 0.5);
        T.points.emplace_back(x, k == 0 || k == r.n ? 0.0 : rho * std::cos(th),
                              k == 0     ? -rho
                              : k == r.n ? rho
                                         : rho * std::sin(th));
      }
    } else {
      r.n = std::max(3, static_cast<int>(std::lround(2 * kPi * rho / h(x, rho))));
      r.phase = (i % 2) * 0.5;
      for (int k = 0; k < r.n; ++k) {
        double th = 2 * kPi * (k + r.phase) / r.n;
        T.points.emplace_back(x, rho * std::cos(th), rho * std::sin(th));
      }
    }
    rings.push_back(r);
  }
  auto angle = [&](const Ring& r, int k) { return 2 * kPi * (k + r.phase) / r.n; };
  // Half rings: their n + 1 points merged by angle fraction, no wrap round.
  auto stitch_half = [&](const Ring& A, const Ring& B) {
    if (A.n == 1 || B.n == 1) {
      const Ring& R = A.n == 1 ? B : A;
      const int pole = A.n == 1 ? A.first : B.first;
      for (int j = 0; j < R.n; ++j)
        T.tris.push_back(A.n == 1 ? std::array<int, 3>{pole, R.first + j + 1, R.first + j}
                                  : std::array<int, 3>{R.first + j, R.first + j + 1, pole});
      return;
    }
    int i = 0, j = 0;
    while (i < A.n || j < B.n) {
      const bool advance_a = j == B.n || (i < A.n && static_cast<double>(i + 1) / A.n <=
                                                         static_cast<double>(j + 1) / B.n);
      if (advance_a) {
        T.tris.push_back({A.first + i, A.first + i + 1, B.first + j});
        ++i;
      } else {
        T.tris.push_back({A.first + i, B.first + j + 1, B.first + j});
        ++j;
      }
    }
  };
  // Ring A to ring B by merging their angle sequences; a pole is a ring of one point.
  auto stitch = [&](const Ring& A, const Ring& B) {
    if (half) return stitch_half(A, B);
    if (A.n == 1) {
      for (int j = 0; j < B.n; ++j)
        T.tris.push_back({A.first, B.first + (j + 1) % B.n, B.first + j});
      return;
    }
    if (B.n == 1) {
      for (int i = 0; i < A.n; ++i)
        T.tris.push_back({A.first + i, A.first + (i + 1) % A.n, B.first});
      return;
    }
    int i = 0, j = 0;
    while (i < A.n || j < B.n) {
      const bool advance_a = j == B.n || (i < A.n && angle(A, i + 1) <= angle(B, j + 1));
      const int a0 = A.first + i % A.n, b0 = B.first + j % B.n;
      if (advance_a) {
        T.tris.push_back({a0, A.first + (i + 1) % A.n, b0});
        ++i;
      } else {
        T.tris.push_back({a0, B.first + (j + 1) % B.n, b0});
        ++j;
      }
    }
  };
  for (size_t i = 0; i + 1 < rings.size(); ++i) stitch(rings[i], rings[i + 1]);
  if (closed) stitch(rings.back(), rings.front());
  double vol = 0;
  for (const auto& t : T.tris) vol += T.points[t[0]].dot(T.points[t[1]].cross(T.points[t[2]]));
  if (vol < 0)
    for (auto& t : T.tris) std::swap(t[1], t[2]);
  return T;
}

}  // namespace prismesh
