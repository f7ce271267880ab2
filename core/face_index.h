// prismesh — all faces of a volume mesh grouped by vertex set, in linear time: faces are
// bucketed by their smallest vertex (a counting sort), then each small bucket is sorted. Used by
// the validator and by the outer split to find shared and exposed faces.
#pragma once
#include <array>
#include <vector>

#include "core/volume_mesh.h"

namespace prismesh {

struct FaceRec {
  std::array<int, 4> cycle;  // as wound (outward from its cell); cycle[3] = -1 for triangles
  long owner;                // global cell index (tets, pyramids, prisms, hexes in turn), or
                             // -(i + 1) for listed boundary face i (triangles, then quads)
  int size() const { return cycle[3] < 0 ? 3 : 4; }
};

class FaceIndex {
 public:
  // Faces of every cell, and of the listed boundary faces when `listed` is true; with `only`,
  // just the faces whose every vertex v has (*only)[v] set (a face is kept or dropped for all
  // its cells alike, so the groups of kept faces are complete).
  FaceIndex(const VolumeMesh& m, bool listed, const std::vector<char>* only = nullptr);
  // Calls fn(first, count) for each group of faces with the same vertex set, cells before
  // listed faces and cells in index order, groups in a deterministic order.
  template <class Fn>
  void for_each_group(Fn fn) const {
    for (size_t i = 0; i < recs_.size();) {
      size_t j = i + 1;
      while (j < recs_.size() && same_set(recs_[i], recs_[j])) ++j;
      fn(recs_.data() + i, static_cast<int>(j - i));
      i = j;
    }
  }

 private:
  static bool same_set(const FaceRec& a, const FaceRec& b);
  std::vector<FaceRec> recs_;
};

// The vertex set of a face as a key: sorted ids, -1 last for a triangle.
std::array<int, 4> face_key(const std::array<int, 4>& cycle);

// The cell type and index within its array of a global cell index.
std::pair<CellType, size_t> cell_of(const VolumeMesh& m, long global);
// True when b is a's cycle read backwards (the two sides of one shared face).
bool opposite(const std::array<int, 4>& a, const std::array<int, 4>& b);

}  // namespace prismesh
