// prismesh — half models.
#include "plugins/read_surface/half_model.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.h"

namespace prismesh {
namespace {

std::vector<char> boundary_points(const CheckedSurface& S) {
  std::vector<char> on(S.points.size(), 0);
  for (const auto& e : S.open_edges) on[e[0]] = on[e[1]] = 1;
  return on;
}

// The axis plane holding every boundary point, if there is one.
std::optional<SymmetryPlane> find_plane(const CheckedSurface& S, const std::vector<char>& on,
                                        double tol) {
  for (int a = 0; a < 3; ++a) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
    long n = 0;
    for (size_t v = 0; v < S.points.size(); ++v)
      if (on[v])
        lo = std::min(lo, S.points[v][a]), hi = std::max(hi, S.points[v][a]), sum += S.points[v][a],
        ++n;
    if (hi - lo > tol) continue;
    SymmetryPlane p;
    p.axis = a;
    p.value = std::abs(sum / n) <= tol ? 0.0 : sum / n;
    return p;
  }
  return std::nullopt;
}

std::string edge_text(const CheckedSurface& S, size_t k) {
  return to_string(S.points[S.open_edges[k][0]]) + "-" + to_string(S.points[S.open_edges[k][1]]);
}

}  // namespace

SymmetryPlane boundary_plane(const RawSurface& raw, const CheckedSurface& S,
                             const std::optional<SymmetryPlane>& given, double tol) {
  const std::vector<char> on = boundary_points(S);
  const std::string count = std::to_string(S.open_edges.size()) + " boundary edges";
  SymmetryPlane P;
  if (given) {
    P = *given;
    for (size_t k = 0; k < S.open_edges.size(); ++k)
      for (int v : S.open_edges[k])
        if (std::abs(S.points[v][P.axis] - P.value) > tol)
          throw InputError(raw.where(S.open_edge_tri[k]),
                           "surface is open: boundary edge " + edge_text(S, k) +
                               " is not on the symmetry plane " + P.name() + " (" + count + ")");
  } else if (auto found = find_plane(S, on, tol)) {
    P = *found;
  } else {
    throw InputError(raw.where(S.open_edge_tri[0]),
                     "surface is open: " + count + ", e.g. " + edge_text(S, 0) +
                         ", not all on one axis plane (a half model's boundary lies on its "
                         "symmetry plane; read_surface.symmetry names it, e.g. y=0)");
  }
  // The side: that of the point furthest from the plane; every other point on it or on the plane.
  double far = 0;
  for (const Vec3& p : S.points)
    if (std::abs(p[P.axis] - P.value) > std::abs(far)) far = p[P.axis] - P.value;
  P.side = far >= 0 ? 1 : -1;
  for (size_t t = 0; t < S.tris.size(); ++t) {
    int in_plane = 0;
    for (int v : S.tris[t]) {
      const double h = P.height(S.points[v]);
      if (h < -tol)
        throw InputError(raw.where(t), "triangle crosses the symmetry plane " + P.name() +
                                           ": its corner " + to_string(S.points[v]) +
                                           " is on the other side");
      if (h <= tol && !on[v])
        throw InputError(raw.where(t), "vertex " + to_string(S.points[v]) +
                                           " touches the symmetry plane " + P.name() +
                                           " away from the surface's open boundary");
      in_plane += h <= tol;
    }
    if (in_plane == 3)
      throw InputError(raw.where(t), "triangle lies in the symmetry plane " + P.name() +
                                         " (the plane is the half model's open side)");
  }
  return P;
}

RawSurface mirrored_whole(const RawSurface& raw, const CheckedSurface& S, const SymmetryPlane& P,
                          double tol) {
  RawSurface w;
  w.path = raw.path;
  w.patch_names = raw.patch_names;
  w.unit = raw.unit;
  w.files = raw.files;
  w.units = raw.units;
  const size_t n = S.points.size(), nt = S.tris.size();
  std::vector<int> image(n);
  w.points = S.points;
  for (size_t v = 0; v < n; ++v) {
    if (P.height(S.points[v]) <= tol) {
      w.points[v][P.axis] = P.value;
      image[v] = static_cast<int>(v);
    } else {
      image[v] = static_cast<int>(w.points.size());
      w.points.push_back(P.mirror(S.points[v]));
    }
  }
  w.tris = S.tris;
  for (size_t t = 0; t < nt; ++t) {
    const auto& f = S.tris[t];
    w.tris.push_back({image[f[0]], image[f[2]], image[f[1]]});
  }
  for (int pass = 0; pass < 2; ++pass) {
    w.patch.insert(w.patch.end(), raw.patch.begin(), raw.patch.begin() + nt);
    w.source.insert(w.source.end(), raw.source.begin(), raw.source.begin() + nt);
    if (!raw.file.empty()) w.file.insert(w.file.end(), raw.file.begin(), raw.file.begin() + nt);
  }
  return w;
}

}  // namespace prismesh
