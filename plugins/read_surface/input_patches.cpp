// prismesh — input files and patch types.
#include "plugins/read_surface/input_patches.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/geometry/crossing_triangles.h"

namespace prismesh {

RawSurface read_surface_files(const std::vector<std::string>& paths) {
  if (paths.size() == 1) return read_surface_file(paths[0]);
  RawSurface all;
  all.path = paths[0];
  for (size_t k = 0; k < paths.size(); ++k) {
    RawSurface r = read_surface_file(paths[k]);
    const int base = static_cast<int>(all.points.size());
    const int patches = static_cast<int>(all.patch_names.size());
    all.points.insert(all.points.end(), r.points.begin(), r.points.end());
    for (const auto& t : r.tris) all.tris.push_back({t[0] + base, t[1] + base, t[2] + base});
    for (int p : r.patch) all.patch.push_back(p + patches);
    all.patch_names.insert(all.patch_names.end(), r.patch_names.begin(), r.patch_names.end());
    all.source.insert(all.source.end(), r.source.begin(), r.source.end());
    all.file.insert(all.file.end(), r.tris.size(), static_cast<int>(k));
    all.files.push_back(r.path);
    all.units.push_back(r.unit);
  }
  return all;
}

namespace {

// Removes the triangles of the patches flagged in `gone` and renumbers the others in order;
// returns the removed triangles as a surface of their own, its patches renumbered likewise.
RawSurface remove_patches(RawSurface& raw, const std::vector<char>& gone) {
  RawSurface out;
  out.path = raw.path, out.unit = raw.unit, out.files = raw.files, out.units = raw.units;
  out.points = raw.points;
  std::vector<int> id(raw.patch_names.size(), -1);
  std::vector<std::string> kept, taken;
  for (size_t p = 0; p < raw.patch_names.size(); ++p) {
    std::vector<std::string>& names = gone[p] ? taken : kept;
    id[p] = static_cast<int>(names.size());
    names.push_back(raw.patch_names[p]);
  }
  size_t n = 0;
  for (size_t t = 0; t < raw.tris.size(); ++t) {
    const int p = raw.patch[t];
    if (gone[p]) {
      out.tris.push_back(raw.tris[t]);
      out.patch.push_back(id[p]);
      out.source.push_back(raw.source[t]);
      if (!raw.file.empty()) out.file.push_back(raw.file[t]);
      continue;
    }
    raw.tris[n] = raw.tris[t];
    raw.patch[n] = id[p];
    raw.source[n] = raw.source[t];
    if (!raw.file.empty()) raw.file[n] = raw.file[t];
    ++n;
  }
  if (n == 0) throw InputError(raw.where(0), "no patch of the input is left as the wall");
  raw.tris.resize(n), raw.patch.resize(n), raw.source.resize(n);
  if (!raw.file.empty()) raw.file.resize(n);
  raw.patch_names = kept;
  out.patch_names = taken;
  return out;
}

}  // namespace

RawSurface take_outer_patches(RawSurface& raw, const std::vector<PatchType>& types,
                              std::vector<BoundaryKind>& kinds) {
  std::vector<char> outer(raw.patch_names.size(), 0);
  std::vector<BoundaryKind> kind(raw.patch_names.size(), BoundaryKind::farfield);
  for (const PatchType& t : types) {
    const auto it = std::find(raw.patch_names.begin(), raw.patch_names.end(), t.name);
    if (it == raw.patch_names.end() ||
        (t.type != "farfield" && t.type != "inlet" && t.type != "outlet"))
      continue;
    outer[it - raw.patch_names.begin()] = 1;
    kind[it - raw.patch_names.begin()] = kind_of_name(t.type);
  }
  kinds.clear();
  if (std::find(outer.begin(), outer.end(), 1) == outer.end()) return RawSurface{};
  for (size_t p = 0; p < outer.size(); ++p)
    if (outer[p]) kinds.push_back(kind[p]);
  return remove_patches(raw, outer);
}

std::optional<SymmetryPlane> drop_symmetry_patches(RawSurface& raw,
                                                   const std::vector<PatchType>& types,
                                                   double tol) {
  std::vector<char> symmetric(raw.patch_names.size(), 0);
  for (const PatchType& t : types) {
    const auto it = std::find(raw.patch_names.begin(), raw.patch_names.end(), t.name);
    if (it == raw.patch_names.end()) {
      std::string names;
      for (const auto& n : raw.patch_names) names += (names.empty() ? "'" : ", '") + n + "'";
      throw InputError(t.where,
                       "patch '" + t.name + "' is not in the input (its patches: " + names + ")");
    }
    if (t.type == "symmetry") symmetric[it - raw.patch_names.begin()] = 1;
  }
  if (std::find(symmetric.begin(), symmetric.end(), 1) == symmetric.end()) return std::nullopt;
  // The plane: the axis along which every point of the symmetry patches has one coordinate.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  size_t first = raw.tris.size();
  for (size_t t = 0; t < raw.tris.size(); ++t) {
    if (!symmetric[raw.patch[t]]) continue;
    first = std::min(first, t);
    for (int v : raw.tris[t]) lo = lo.cwiseMin(raw.points[v]), hi = hi.cwiseMax(raw.points[v]);
  }
  SymmetryPlane P;
  for (int a = 0; a < 3 && !P.active(); ++a)
    if (hi[a] - lo[a] <= tol) P.axis = a, P.value = std::abs(lo[a]) <= tol ? 0.0 : lo[a];
  if (!P.active())
    throw InputError(raw.where(first),
                     "the patches typed symmetry do not lie on one axis plane "
                     "(they span " +
                         to_string(lo) + " to " + to_string(hi) + ")");
  remove_patches(raw, symmetric);
  return P;
}

InputOuter outer_boundary(const RawSurface& outer, const std::vector<BoundaryKind>& kinds,
                          const RawSurface& wall_raw, const CheckedSurface& wall,
                          const SurfaceCheckOptions& opt) {
  SurfaceCheckOptions closed = opt;
  closed.open_ok = true;
  const CheckedSurface o = check_topology(outer, closed);
  if (!o.open_edges.empty())
    throw InputError(outer.where(o.open_edge_tri[0]),
                     "the patches typed farfield, inlet and outlet are open (" +
                         std::to_string(o.open_edges.size()) +
                         " boundary edges): they must close round the wall");
  if (o.shell_count != 1)
    throw InputError(outer.where(0), "the patches typed farfield, inlet and outlet form " +
                                         std::to_string(o.shell_count) +
                                         " closed surfaces: they must form one, round the wall");
  check_placement(outer, o, closed);
  std::vector<int> all(o.tris.size());
  for (size_t t = 0; t < all.size(); ++t) all[t] = static_cast<int>(t);
  if (std::abs(winding(o.points, o.tris, all, wall.points[0])) < 0.5)
    throw InputError(outer.where(0),
                     "the patches typed farfield, inlet and outlet do not enclose "
                     "the wall (its point " +
                         to_string(wall.points[0]) + " is outside them)");
  if (opt.self_intersection) {
    std::vector<Vec3> P = wall.points;
    std::vector<std::array<int, 3>> T = wall.tris;
    const int base = static_cast<int>(P.size());
    P.insert(P.end(), o.points.begin(), o.points.end());
    for (const auto& t : o.tris) T.push_back({t[0] + base, t[1] + base, t[2] + base});
    const auto pairs = crossing_triangles(P, T, true);
    if (!pairs.empty()) {
      const size_t w = static_cast<size_t>(std::min(pairs[0][0], pairs[0][1]));
      const size_t f = static_cast<size_t>(std::max(pairs[0][0], pairs[0][1])) - wall.tris.size();
      throw InputError(wall_raw.where(w),
                       "the wall crosses the farfield patch triangle at " + outer.where(f));
    }
  }
  InputOuter out;
  out.points = o.points;
  out.triangles = o.tris;
  for (size_t t = 0; t < o.tris.size(); ++t) {
    out.kind.push_back(kinds[outer.patch[t]]);
    out.name.push_back(outer.patch_names[outer.patch[t]]);
  }
  return out;
}

}  // namespace prismesh
