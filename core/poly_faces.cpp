// prismesh — the mesh's faces, OpenFOAM's way.
#include "core/poly_faces.h"

#include <algorithm>
#include <map>
#include <string>

#include "core/errors.h"
#include "core/face_index.h"
#include "core/parallel.h"

namespace prismesh {

// From the face index's groups: two cells make an internal face, a cell and a listed boundary
// face a boundary face of that face's patch.
std::vector<PolyFace> poly_faces(const VolumeMesh& m, bool ordered) {
  const bool patches = ordered;
  std::map<int, int> patch_of_tag;
  for (size_t k = 0; k < m.tags.size(); ++k) patch_of_tag[m.tags[k].id] = static_cast<int>(k);
  const FaceIndex index(m, patches);
  const std::vector<size_t> ranges = index.bucket_ranges(1 << 16);
  std::vector<std::vector<PolyFace>> parts(ranges.size() - 1);
  std::vector<std::string> fault(parts.size());
  parallel_for(parts.size(), [&](size_t c) {
    index.for_each_group(
        [&](const FaceRec* f, int n) {
          if (!fault[c].empty()) return;
          if (n == 2 && f[0].owner >= 0 && f[1].owner >= 0) {
            const int a = static_cast<int>(f[0].owner), b = static_cast<int>(f[1].owner);
            parts[c].push_back(
                {a < b ? f[0].cycle : f[1].cycle, std::min(a, b), std::max(a, b), -1});
          } else if (n == 2 && f[0].owner >= 0 && f[1].owner < 0) {
            const long listed = -f[1].owner - 1;
            const size_t nt = m.tris.size();
            const int tag =
                listed < static_cast<long>(nt) ? m.tri_tags[listed] : m.quad_tags[listed - nt];
            const auto it = patch_of_tag.find(tag);
            if (it == patch_of_tag.end())
              fault[c] = "a boundary face has tag " + std::to_string(tag) + ", no patch's";
            else
              parts[c].push_back({f[0].cycle, static_cast<int>(f[0].owner), -1, it->second});
          } else if (n == 1 && !patches && f[0].owner >= 0) {
            parts[c].push_back({f[0].cycle, static_cast<int>(f[0].owner), -1, -1});
          } else {
            fault[c] = "a face is used " + std::to_string(n) +
                       " times, not by two cells or a cell and a boundary face";
          }
        },
        ranges[c], ranges[c + 1]);
  });
  for (const auto& f : fault)
    if (!f.empty()) throw GeometryError("mesh faces: " + f);
  std::vector<PolyFace> faces;
  for (const auto& p : parts) faces.insert(faces.end(), p.begin(), p.end());
  if (!ordered) return faces;
  // Internal faces in upper triangular order, then the boundary by patch; ties by the vertices,
  // so the order never depends on the index's.
  std::sort(faces.begin(), faces.end(), [](const PolyFace& x, const PolyFace& y) {
    const bool xb = x.neighbour < 0, yb = y.neighbour < 0;
    if (xb != yb) return yb;
    if (xb && x.patch != y.patch) return x.patch < y.patch;
    if (x.owner != y.owner) return x.owner < y.owner;
    if (x.neighbour != y.neighbour) return x.neighbour < y.neighbour;
    return x.cycle < y.cycle;
  });
  return faces;
}

size_t internal_faces(const std::vector<PolyFace>& faces) {
  return static_cast<size_t>(
      std::find_if(faces.begin(), faces.end(), [](const PolyFace& f) { return f.neighbour < 0; }) -
      faces.begin());
}

}  // namespace prismesh
