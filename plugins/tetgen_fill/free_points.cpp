// prismesh — the fill's free points (free_points.h).
#include "plugins/tetgen_fill/free_points.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/parallel.h"

namespace prismesh {
namespace {

constexpr double coarser = lattice_coarser;

// L-infinity distance of x from box b's surface (inside or out).
double surface_gap(const Vec3& x, const Box& b) {
  const Vec3 below = b.lo - x, above = x - b.hi;
  const double out = below.cwiseMax(above).maxCoeff();
  return out > 0 ? out : -out;
}

bool strictly_inside(const Vec3& x, const Box& b) {
  return (x.array() > b.lo.array()).all() && (x.array() < b.hi.array()).all();
}

// Points nearer than a quarter of the finest target to one kept before: regions' surfaces
// that meet, or a halo on a shell. TetGen would merge or reject them.
class NearPoints {
 public:
  explicit NearPoints(double cell) : cell_(cell) {}
  bool add(const Vec3& x, int id, const std::vector<Vec3>& kept) {
    const Key k = key(x);
    for (long long i = -1; i <= 1; ++i)
      for (long long j = -1; j <= 1; ++j)
        for (long long l = -1; l <= 1; ++l) {
          const auto it = cells_.find({k[0] + i, k[1] + j, k[2] + l});
          if (it == cells_.end()) continue;
          for (int q : it->second)
            if ((kept[q] - x).norm() < cell_) return false;
        }
    cells_[k].push_back(id);
    return true;
  }

 private:
  using Key = std::array<long long, 3>;
  struct Hash {
    size_t operator()(const Key& k) const {
      return static_cast<size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  Key key(const Vec3& x) const {
    return {static_cast<long long>(std::floor(x.x() / cell_)),
            static_cast<long long>(std::floor(x.y() / cell_)),
            static_cast<long long>(std::floor(x.z() / cell_))};
  }
  double cell_;
  std::unordered_map<Key, std::vector<int>, Hash> cells_;
};

struct Candidates {
  std::vector<Vec3> points;
  std::vector<double> target;
  std::vector<int> region;  // whose point
  std::vector<char> keep;
};

// The finest size the regions other than `skip` ask at x.
double finest(const std::vector<SizingRegion>& regions, const Vec3& x, double grading, int skip) {
  double h = std::numeric_limits<double>::infinity();
  for (size_t r = 0; r < regions.size(); ++r)
    if (static_cast<int>(r) != skip) h = std::min(h, regions[r].field(x, grading));
  return h;
}

// The regions' points, each kept where it is clear of the envelope, 2 L inside the farfield,
// finer than the wall's grading asks there (the shells state that grading, so a halo point
// no finer adds nothing but a reason not to cut the fill) and not coarser than another region
// asks.
Candidates region_candidates(const std::vector<SizingRegion>& regions,
                             const EnvelopeClearance& envelope, const FreePointFrame& f) {
  Candidates c;
  for (size_t r = 0; r < regions.size(); ++r) {
    sample_region(regions[r], f.grading, f.L, c.points, c.target);
    c.region.resize(c.points.size(), static_cast<int>(r));
  }
  const Box inside{f.farfield.lo + Vec3::Constant(2 * f.L),
                   f.farfield.hi - Vec3::Constant(2 * f.L)};
  auto wall_asks = [&](const Vec3& x) {
    if (!(f.grading > 0)) return f.L;
    const double d = std::max(0.0, (f.wall.lo - x).cwiseMax(x - f.wall.hi).maxCoeff());
    return std::min(f.L, f.spacing + f.grading * d);
  };
  c.keep.assign(c.points.size(), 0);
  parallel_ranges(c.points.size(), 4096, [&](size_t, size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) {
      const Vec3& x = c.points[i];
      const double t = c.target[i];
      c.keep[i] = strictly_inside(x, inside) && t < wall_asks(x) &&
                  t <= coarser * finest(regions, x, f.grading, c.region[i]) &&
                  envelope.clear(x, t, coarser);
    }
  });
  return c;
}

}  // namespace

FreePoints free_points(const std::vector<ShellBox>& shells,
                       const std::vector<SizingRegion>& regions, const EnvelopeClearance* envelope,
                       const FreePointFrame& f) {
  ShellPoints S = shell_points(shells);
  FreePoints out;
  if (regions.empty()) {
    out.points = std::move(S.points), out.target = std::move(S.target);
    out.cut = out.inner = S.first;
    out.cut_faces = std::move(S.first_faces);
    return out;
  }
  const Candidates c = region_candidates(regions, *envelope, f);
  std::vector<char> shell_keep(S.points.size());
  for (size_t i = 0; i < S.points.size(); ++i)
    shell_keep[i] = S.target[i] <= coarser * finest(regions, S.points[i], f.grading, -1);
  bool cut = S.first > 0;
  const Box cut_box = cut ? Box{shells[0].lo, shells[0].hi} : Box::empty();
  for (size_t i = 0; cut && i < S.first; ++i)
    if (!shell_keep[i]) cut = false, out.uncut = "a sizing region asks finer than the first shell";
  for (size_t i = 0; cut && i < c.points.size(); ++i)
    if (c.keep[i] &&
        surface_gap(c.points[i], cut_box) < 2 * std::max(c.target[i], shells[0].target))
      cut = false, out.uncut = "a sizing region reaches the first shell";
  double t_min = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < c.points.size(); ++i)
    if (c.keep[i]) t_min = std::min(t_min, c.target[i]);
  for (double t : S.target) t_min = std::min(t_min, t);
  NearPoints near(0.25 * t_min);
  auto add = [&](const Vec3& x, double t) {
    if (!near.add(x, static_cast<int>(out.points.size()), out.points)) return false;
    out.points.push_back(x), out.target.push_back(t);
    return true;
  };
  auto add_regions = [&](bool in_cut) {
    for (size_t i = 0; i < c.points.size(); ++i)
      if (c.keep[i] && (!cut || strictly_inside(c.points[i], cut_box) == in_cut))
        out.region_points += add(c.points[i], c.target[i]);
  };
  const size_t first = cut ? S.first : 0;
  for (size_t i = 0; i < first; ++i) add(S.points[i], S.target[i]);
  if (cut) {
    out.cut = S.first, out.cut_faces = std::move(S.first_faces);
    add_regions(true);
    out.inner = out.points.size();
  }
  for (size_t i = first; i < S.points.size(); ++i)
    if (shell_keep[i]) add(S.points[i], S.target[i]);
  add_regions(false);
  return out;
}

}  // namespace prismesh
