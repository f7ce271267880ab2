// prismesh — input files and patch types.
#include "plugins/read_surface/input_patches.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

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
  // The rest, patches renumbered in order.
  std::vector<int> id(raw.patch_names.size(), -1);
  std::vector<std::string> names;
  for (size_t p = 0; p < raw.patch_names.size(); ++p)
    if (!symmetric[p]) id[p] = static_cast<int>(names.size()), names.push_back(raw.patch_names[p]);
  size_t n = 0;
  for (size_t t = 0; t < raw.tris.size(); ++t) {
    if (symmetric[raw.patch[t]]) continue;
    raw.tris[n] = raw.tris[t];
    raw.patch[n] = id[raw.patch[t]];
    raw.source[n] = raw.source[t];
    if (!raw.file.empty()) raw.file[n] = raw.file[t];
    ++n;
  }
  if (n == 0) throw InputError(raw.where(0), "every patch is typed symmetry: no wall is left");
  raw.tris.resize(n), raw.patch.resize(n), raw.source.resize(n);
  if (!raw.file.empty()) raw.file.resize(n);
  raw.patch_names = names;
  return P;
}

}  // namespace prismesh
