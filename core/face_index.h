// prismesh — all faces of a volume mesh grouped by vertex set, in linear time: faces are
// bucketed by their smallest vertex (a counting sort of 4-byte references), and each small
// bucket is expanded and sorted only when it is visited. Used by the validator and by the outer
// split to find shared and exposed faces.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/volume_mesh.h"

namespace prismesh {

struct FaceRec {
  std::array<int, 4> cycle;  // as wound (outward from its cell); cycle[3] = -1 for triangles
  long owner;                // global cell index (tets, pyramids, prisms, hexes in turn), or
                             // -(i + 1) for listed boundary face i (triangles, then quads)
  int face;                  // local face of the cell (0 for a listed face)
  int size() const { return cycle[3] < 0 ? 3 : 4; }
};

// One face: of global cell `id` (local face `face`), or of listed boundary face -(id + 1).
struct FaceRef {
  std::int32_t id;
  std::int32_t face;
};

// Which faces an index holds.
struct FaceSelection {
  bool listed = true;                           // the listed boundary faces too
  const std::vector<char>* only = nullptr;      // just faces whose every vertex v has (*only)[v]
  std::array<size_t, cell_type_count> from{};   // cells of each type from this index on
  size_t from_tri = 0, from_quad = 0;           // listed faces from these on
  const std::vector<FaceRef>* extra = nullptr;  // and these (not among the above)
  // Buckets by smallest vertex modulo this (0: one per point). For an index of few faces in a
  // large mesh, where per-point arrays would be most of its work; the groups come in another
  // (still deterministic) order.
  size_t buckets = 0;
  // Just faces whose smallest vertex is in [lowest[0], lowest[1]): an index of a slab of the
  // vertex ids holds whole groups (a group's faces share their smallest vertex), so slabs one
  // after another visit the groups of one index, in the same order, on a fraction of its memory.
  std::array<long, 2> lowest{0, std::numeric_limits<long>::max()};
};

class FaceIndex {
 public:
  // Faces of every cell, and of the listed boundary faces when `listed` is true; with `only`,
  // just the faces whose every vertex v has (*only)[v] set (a face is kept or dropped for all
  // its cells alike, so the groups of kept faces are complete).
  FaceIndex(const VolumeMesh& m, bool listed, const std::vector<char>* only = nullptr);
  FaceIndex(const VolumeMesh& m, const FaceSelection& s);
  // Calls fn(first, count) for each group of faces with the same vertex set, cells before
  // listed faces and cells in index order, groups in a deterministic order.
  template <class Fn>
  void for_each_group(Fn fn) const {
    for_each_group(fn, 0, buckets());
  }
  // The same for the groups of buckets [b0, b1) only (a bucket holds the faces whose smallest
  // vertex is its index, modulo FaceSelection::buckets if set); calls on disjoint ranges may run
  // on different threads.
  template <class Fn>
  void for_each_group(Fn fn, size_t b0, size_t b1) const {
    Scratch s;
    for (size_t b = b0; b < b1; ++b) {
      if (start_[b + 1] == start_[b]) continue;
      expand(b, s);
      for (size_t i = 0; i < s.recs.size();) {
        size_t j = i + 1;
        while (j < s.recs.size() && same(s.keys[j], s.keys[i])) ++j;
        fn(s.recs.data() + i, static_cast<int>(j - i));
        i = j;
      }
    }
  }
  size_t buckets() const { return start_.size() - 1; }
  // Bucket ranges [r[k], r[k + 1]) of about `faces` faces each (never splitting a bucket), to
  // share the groups out evenly however the faces are spread over the vertex ids.
  std::vector<size_t> bucket_ranges(size_t faces) const;

 private:
  using Ref = FaceRef;
  // A reference as stored: slot << 3 | local face, the slot a cell's global index or, past the
  // cells, a listed face's (half the bytes of a Ref: the index is most of the validator's memory).
  using Packed = std::uint32_t;
  Packed pack(const Ref& r) const;
  Ref unpack(Packed p) const;
  struct Scratch {
    std::vector<FaceRec> raw, recs;
    std::vector<std::array<int, 4>> raw_keys, keys;
    std::vector<int> order;
  };
  static bool same(const std::array<int, 4>& a, const std::array<int, 4>& b) {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3];
  }
  // Counts the kept faces per bucket and places their references (Count: the counters, atomic
  // or plain, reused as each bucket's next free place) in `nb` buckets (smallest vertex - lo,
  // modulo nb when `wrap`); `cells` visits `items` cells, then `listed` the listed faces, then
  // the `extra` ones.
  template <class Count, class Cells, class Listed, class Kept>
  void fill(long lo, long nb, bool wrap, long items, const Cells& cells, const Listed& listed,
            const std::vector<Ref>* extra, const Kept& kept);
  // The faces of bucket b into s.recs, sorted by key (s.keys), cells first in index order.
  void expand(size_t b, Scratch& s) const;
  FaceRec rec(const Ref& r) const;
  const int* where(const Ref& r) const;  // the vertex ids of r's cell or listed face
  // The type of global cell g, by the first global index of each (runs for every face: cell_of
  // would count the arrays each time).
  int type_of(long g) const {
    int t = 0;
    while (g >= first_[t + 1]) ++t;
    return t;
  }
  const VolumeMesh& m_;
  std::array<long, cell_type_count + 1> first_;  // global index of each type's first cell
  std::vector<std::uint32_t> start_;
  std::unique_ptr<Packed[]> refs_;  // every slot is written once: no zero-filling pass
};

// The vertex set of a face as a key: sorted ids, -1 last for a triangle.
std::array<int, 4> face_key(const std::array<int, 4>& cycle);

// The cell type and index within its array of a global cell index.
std::pair<CellType, size_t> cell_of(const VolumeMesh& m, long global);
// True when b is a's cycle read backwards (the two sides of one shared face).
bool opposite(const std::array<int, 4>& a, const std::array<int, 4>& b);

}  // namespace prismesh
