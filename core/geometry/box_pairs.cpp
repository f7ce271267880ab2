// prismesh — overlapping box pairs.
#include "core/geometry/box_pairs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/geometry/adt.h"
#include "core/parallel.h"

namespace prismesh {
namespace {

constexpr size_t chunk = 4096;

// Every box queried against a tree of all.
std::vector<std::array<int, 2>> tree_pairs(const std::vector<Box>& boxes) {
  const AlternatingDigitalTree adt(boxes);
  std::vector<std::vector<std::array<int, 2>>> parts(range_count(boxes.size(), chunk));
  parallel_ranges(boxes.size(), chunk, [&](size_t k, size_t b, size_t e) {
    std::vector<int> hits;
    for (size_t i = b; i < e; ++i) {
      hits.clear();
      adt.query(boxes[i], hits);
      std::sort(hits.begin(), hits.end());
      for (int j : hits)
        if (j > static_cast<int>(i)) parts[k].push_back({static_cast<int>(i), j});
    }
  });
  std::vector<std::array<int, 2>> pairs;
  for (const auto& p : parts) pairs.insert(pairs.end(), p.begin(), p.end());
  return pairs;
}

}  // namespace

// The grid: cells as wide as the median box's largest extent, each box listed in the cells it
// covers (a counting sort), and a pair reported only in the cell of its overlap's lower corner,
// whose cell coordinates are the larger of the two boxes' lower ones (the cell map is monotone,
// so that cell lies in both boxes' ranges): no pair twice, none missed. On near-uniform walls
// this beats the tree (no build, one pass); boxes spanning many cells go to the tree instead.
std::vector<std::array<int, 2>> overlapping_pairs(const std::vector<Box>& boxes) {
  const size_t n = boxes.size();
  constexpr int widest = 4;  // cells a box may span per axis before the tree is used instead
  if (n < 256) return tree_pairs(boxes);  // too few for a grid to pay
  Box all = Box::empty();
  std::vector<double> extent(n);
  for (size_t i = 0; i < n; ++i) {
    all.extend(boxes[i]);
    extent[i] = (boxes[i].hi - boxes[i].lo).maxCoeff();
  }
  std::nth_element(extent.begin(), extent.begin() + n / 2, extent.end());
  double h = extent[n / 2];
  const Vec3 span = all.hi - all.lo;
  if (!(h > 0) || !std::isfinite(span.sum())) return tree_pairs(boxes);
  // No more cells than 8 a box (a box set much wider than its boxes, in all three axes); where
  // that leaves one axis far too long (clusters of boxes far apart), the tree instead.
  const double per_box = 8.0 * static_cast<double>(n);
  auto cells = [&] { return (span / h).array().ceil().max(1).prod(); };
  if (cells() > per_box) h *= std::cbrt(cells() / per_box);
  if (cells() > 2 * per_box) return tree_pairs(boxes);
  std::array<int, 3> dim;
  for (int d = 0; d < 3; ++d) dim[d] = std::max(1, static_cast<int>(std::ceil(span[d] / h)));
  const double inv = 1 / h;
  auto coord = [&](double x, int d) {
    return std::clamp(static_cast<int>(std::floor((x - all.lo[d]) * inv)), 0, dim[d] - 1);
  };
  std::vector<std::array<int, 6>> range(n);  // lower then upper cell coordinates
  for (size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) {
      range[i][d] = coord(boxes[i].lo[d], d), range[i][d + 3] = coord(boxes[i].hi[d], d);
      if (range[i][d + 3] - range[i][d] >= widest) return tree_pairs(boxes);
    }
  }
  auto cell = [&](int x, int y, int z) {
    return (static_cast<size_t>(z) * dim[1] + y) * dim[0] + x;
  };
  auto for_cells = [&](const std::array<int, 6>& r, auto fn) {
    for (int z = r[2]; z <= r[5]; ++z)
      for (int y = r[1]; y <= r[4]; ++y)
        for (int x = r[0]; x <= r[3]; ++x) fn(cell(x, y, z));
  };
  const size_t n_cells = static_cast<size_t>(dim[0]) * dim[1] * dim[2];
  std::vector<std::uint32_t> start(n_cells + 1, 0);
  for (size_t i = 0; i < n; ++i) for_cells(range[i], [&](size_t c) { ++start[c + 1]; });
  for (size_t c = 0; c < n_cells; ++c) start[c + 1] += start[c];
  std::vector<int> listed(start[n_cells]);
  {
    std::vector<std::uint32_t> at(start.begin(), start.end() - 1);
    for (size_t i = 0; i < n; ++i)
      for_cells(range[i], [&](size_t c) { listed[at[c]++] = static_cast<int>(i); });
  }
  std::vector<std::vector<std::array<int, 2>>> parts(range_count(n, chunk));
  parallel_ranges(n, chunk, [&](size_t k, size_t b, size_t e) {
    std::vector<int> hits;
    for (size_t i = b; i < e; ++i) {
      hits.clear();
      const auto& ri = range[i];
      for_cells(ri, [&](size_t c) {
        for (std::uint32_t s = start[c]; s < start[c + 1]; ++s) {
          const int j = listed[s];
          if (j <= static_cast<int>(i)) continue;
          const auto& rj = range[j];
          if (cell(std::max(ri[0], rj[0]), std::max(ri[1], rj[1]), std::max(ri[2], rj[2])) != c)
            continue;
          if (boxes[i].overlaps(boxes[j])) hits.push_back(j);
        }
      });
      std::sort(hits.begin(), hits.end());
      for (int j : hits) parts[k].push_back({static_cast<int>(i), j});
    }
  });
  std::vector<std::array<int, 2>> pairs;
  for (const auto& p : parts) pairs.insert(pairs.end(), p.begin(), p.end());
  return pairs;
}

}  // namespace prismesh
