// prismesh tests — the face index: an index in slabs of vertex ids visits the groups of one index.
#include "core/face_index.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/fixtures/volume_fixture.h"

namespace prismesh {
namespace {

// A 5 x 5 x 5 grid of unit hexes, every other one split into two prisms, points numbered in a
// shuffled order (so cells' vertex ids spread over the slabs), boundary closed.
VolumeMesh grid() {
  constexpr int n = 5, side = n + 1;
  std::vector<int> id(side * side * side);
  for (size_t i = 0; i < id.size(); ++i) id[i] = static_cast<int>(i);
  std::shuffle(id.begin(), id.end(), std::mt19937(5));
  VolumeMesh m;
  m.points.resize(id.size());
  for (int z = 0; z < side; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) m.points[id[(z * side + y) * side + x]] = Vec3(x, y, z);
  auto at = [&](int x, int y, int z) { return id[(z * side + y) * side + x]; };
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const int c[8] = {
            at(x, y, z),     at(x + 1, y, z),     at(x + 1, y + 1, z),     at(x, y + 1, z),
            at(x, y, z + 1), at(x + 1, y, z + 1), at(x + 1, y + 1, z + 1), at(x, y + 1, z + 1)};
        if ((x + y + z) % 2) {
          m.add(CellType::hex, c, {});
        } else {
          const int a[6] = {c[0], c[1], c[2], c[4], c[5], c[6]};
          const int b[6] = {c[0], c[2], c[3], c[4], c[6], c[7]};
          m.add(CellType::prism, a, {}), m.add(CellType::prism, b, {});
        }
      }
  testing::close_boundary(m, 1);
  return m;
}

// The groups an index visits: each group's records, in order.
std::vector<std::vector<std::array<long, 6>>> groups(const FaceIndex& index) {
  std::vector<std::vector<std::array<long, 6>>> g;
  index.for_each_group([&](const FaceRec* f, int count) {
    g.emplace_back();
    for (int k = 0; k < count; ++k)
      g.back().push_back(
          {f[k].cycle[0], f[k].cycle[1], f[k].cycle[2], f[k].cycle[3], f[k].owner, f[k].face});
  });
  return g;
}

}  // namespace

TEST(FaceIndex, SlabsVisitTheGroupsOfOneIndexInItsOrder) {
  const VolumeMesh m = grid();
  const long np = static_cast<long>(m.points.size());
  std::vector<char> only(m.points.size(), 0);
  for (size_t v = 0; v < only.size(); ++v) only[v] = m.points[v].z() <= 3;
  const std::vector<char>* none = nullptr;
  for (const std::vector<char>* o : {none, static_cast<const std::vector<char>*>(&only)}) {
    FaceSelection all;
    all.only = o;
    const auto whole = groups(FaceIndex(m, all));
    ASSERT_GT(whole.size(), 300u);
    for (const std::vector<long>& cuts :
         {std::vector<long>{0, np / 3, np / 2, np}, std::vector<long>{0, 1, np - 1, np}}) {
      std::vector<std::vector<std::array<long, 6>>> slabs;
      for (size_t s = 0; s + 1 < cuts.size(); ++s) {
        FaceSelection sel = all;
        sel.lowest = {cuts[s], cuts[s + 1]};
        const auto part = groups(FaceIndex(m, sel));
        for (const auto& g : part) {  // every face of a slab has its smallest vertex there
          const auto& c = g[0];
          const long least = std::min({c[0], c[1], c[2], c[3] < 0 ? c[0] : c[3]});
          EXPECT_TRUE(least >= cuts[s] && least < cuts[s + 1]);
        }
        slabs.insert(slabs.end(), part.begin(), part.end());
      }
      EXPECT_EQ(slabs, whole);
    }
  }
}

}  // namespace prismesh
