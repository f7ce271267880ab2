// prismesh — the fill's K parts (fill_parts.h).
#include "plugins/tetgen_fill/fill_parts.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>

#include "plugins/tetgen_fill/fill_estimate.h"
#include "plugins/tetgen_fill/plane_cut.h"
#include "plugins/tetgen_fill/target_field.h"

namespace prismesh {
namespace {

// The volume's estimate in octree cells of at most this many targets a side (and this depth):
// its tets lie mostly near the envelope, whose triangles carry their own.
constexpr double cell_per_target = 8;
constexpr int cost_depth = 10;
// A plane that cannot be cut at its quantile is tried at these shares more or less, nearest
// first (the parts' balance stays within them).
constexpr double retry_shift[] = {0, 0.02, -0.02, 0.05, -0.05, 0.08, -0.08};
// Planes meeting more of the boundary than this share at a grazing angle are tried last.
constexpr double grazing_tolerance = 0.05;
// The shell's cut is taken where its parts' largest estimate is within this of the planes':
// it adds no face of its own.
constexpr double shell_preference = 1.1;

struct Sample {
  Vec3 x;
  double w;               // estimated tets
  bool envelope = false;  // an envelope triangle's (else a volume cell's)
};

std::vector<Sample> cost_samples(const TetgenInput& whole, size_t envelope_triangles,
                                 const FillFrame& f) {
  const double g = f.grading > 0 ? f.grading : ungraded_fill_grading;
  std::vector<Sample> s;
  for (size_t t = 0; t < envelope_triangles; ++t) {
    const auto& v = whole.triangles[t];
    const Vec3 &a = whole.points[v[0]], &b = whole.points[v[1]], &c = whole.points[v[2]];
    const double h = (whole.target[v[0]] + whole.target[v[1]] + whole.target[v[2]]) / 3;
    const double area = 0.5 * triangle_normal(a, b, c).norm();
    s.push_back({(a + b + c) / 3, tets_per_graded_cube * area / (h * h) / g, true});
  }
  // The volume in octree cells, split while wider than a few targets at their centre (the
  // target grows with the distance from the wall's box as the shells state it).
  const std::function<void(const Vec3&, const Vec3&, int)> cell = [&](const Vec3& lo,
                                                                      const Vec3& hi, int depth) {
    const Vec3 x = 0.5 * (lo + hi);
    if ((lo.array() >= f.wall.lo.array()).all() && (hi.array() <= f.wall.hi.array()).all())
      return;  // the envelope's triangles hold the wall box's tets
    const double d = std::max(0.0, (f.wall.lo - x).cwiseMax(x - f.wall.hi).maxCoeff());
    const double h = std::min(f.spacing + g * d, f.L);
    if ((hi - lo).maxCoeff() > cell_per_target * h && depth < cost_depth) {
      for (int k = 0; k < 8; ++k) {
        const Vec3 m = 0.5 * (lo + hi);
        const Vec3 a((k & 1) ? m.x() : lo.x(), (k & 2) ? m.y() : lo.y(), (k & 4) ? m.z() : lo.z());
        const Vec3 b((k & 1) ? hi.x() : m.x(), (k & 2) ? hi.y() : m.y(), (k & 4) ? hi.z() : m.z());
        cell(a, b, depth + 1);
      }
      return;
    }
    if (d > 0) s.push_back({x, tets_per_cube * (hi - lo).prod() / (h * h * h)});
  };
  cell(f.farfield.lo, f.farfield.hi, 0);
  return s;
}

// A part being cut: its boundary and points, and the samples of the estimate inside it.
struct Piece {
  CutPart part;
  std::vector<int> samples;
};

double cost(const std::vector<Sample>& S, const std::vector<int>& in) {
  double c = 0;
  for (int i : in) c += S[i].w;
  return c;
}

// The samples of a part along one axis: their weighted quantiles, and the spread of the
// envelope's (the body's extent in the part; the volume's where it has none).
class AlongAxis {
 public:
  AlongAxis(const std::vector<Sample>& S, std::vector<int> in, int axis) : S_(S), axis_(axis) {
    std::sort(in.begin(), in.end(), [&](int a, int b) { return S[a].x[axis] < S[b].x[axis]; });
    in_ = std::move(in);
    double w = 0, mean = 0, var = 0;
    bool body = false;
    for (int i : in_) body |= S[i].envelope;
    for (int i : in_)
      if (S[i].envelope || !body) w += S[i].w, mean += S[i].w * S[i].x[axis];
    mean /= w;
    for (int i : in_)
      if (S[i].envelope || !body) var += S[i].w * (S[i].x[axis] - mean) * (S[i].x[axis] - mean);
    spread_ = std::sqrt(var / w);
    for (int i : in_) total_ += S[i].w;
  }
  double quantile(double q) const {
    double acc = 0;
    for (int i : in_) {
      acc += S_[i].w;
      if (acc >= q * total_) return S_[i].x[axis_];
    }
    return S_[in_.back()].x[axis_];
  }
  double spread() const { return spread_; }

 private:
  const std::vector<Sample>& S_;
  int axis_;
  std::vector<int> in_;
  double total_ = 0, spread_ = 0;
};

// The middle of the gap between the part's boundary coordinates round `at`, so no point lies on
// the plane (its section would have an edge of no length there).
double off_the_points(const PointPool& pool, const CutPart& part, int axis, double at) {
  double below = -1e300, above = 1e300;
  for (const auto& t : part.triangles)
    for (int v : t) {
      const double x = pool.points[v][axis];
      if (x <= at) below = std::max(below, x);
      if (x > at) above = std::min(above, x);
    }
  return below > -1e300 && above < 1e300 ? 0.5 * (below + above) : at;
}

// The share of the boundary's area the plane crosses that it meets at less than 45 degrees.
double grazing_share(const PointPool& pool, const CutPart& part, int axis, double at) {
  double all = 0, grazed = 0;
  for (const auto& t : part.triangles) {
    const Vec3 &a = pool.points[t[0]], &b = pool.points[t[1]], &c = pool.points[t[2]];
    const int below = (a[axis] < at) + (b[axis] < at) + (c[axis] < at);
    if (below == 0 || below == 3) continue;
    const Vec3 n = triangle_normal(a, b, c);
    const double area = n.norm();
    all += area;
    if (std::abs(n[axis]) > M_SQRT1_2 * area) grazed += area;
  }
  return all > 0 ? grazed / all : 0;
}

// The part as TetGen's input: its boundary's points in order of first use, then its free ones.
FillPart fill_part(const PointPool& pool, const CutPart& c) {
  FillPart P;
  std::map<int, int> local;
  auto use = [&](int v) {
    const auto [it, fresh] = local.try_emplace(v, static_cast<int>(P.whole.size()));
    if (fresh) {
      P.whole.push_back(v);
      P.in.points.push_back(pool.points[v]);
      P.in.target.push_back(pool.target[v]);
    }
    return it->second;
  };
  for (const auto& t : c.triangles) P.in.triangles.push_back({use(t[0]), use(t[1]), use(t[2])});
  for (int v : c.free) use(v);
  P.in.holes = c.holes;
  P.in.switches = c.switches;
  return P;
}

// A part of the whole's own layout as a part to cut: triangles [lattice_from, ...) are a
// lattice's (the farfield's, the first shell's), the points on none of them free.
CutPart cut_part(const FillPart& P, size_t lattice_from) {
  CutPart c;
  std::vector<char> on(P.whole.size(), 0);
  for (size_t t = 0; t < P.in.triangles.size(); ++t) {
    const auto& v = P.in.triangles[t];
    c.triangles.push_back({P.whole[v[0]], P.whole[v[1]], P.whole[v[2]]});
    c.lattice.push_back(t >= lattice_from);
    on[v[0]] = on[v[1]] = on[v[2]] = 1;
  }
  for (size_t l = 0; l < P.whole.size(); ++l)
    if (!on[l]) c.free.push_back(P.whole[l]);
  c.holes = P.in.holes;
  c.switches = P.in.switches;
  return c;
}

class Cutter {
 public:
  Cutter(PointPool& pool, std::vector<Sample> S, const FillFrame& f)
      : pool_(pool), S_(std::move(S)), f_(f) {}

  // Cuts `p` into k parts (appended to `out` in order), in the ratio of the part counts either
  // side of each cut.
  void split(Piece p, int k, std::vector<Piece>& out) {
    if (k <= 1) {
      out.push_back(std::move(p));
      return;
    }
    const int k_below = k / 2;
    PlaneCut cut;
    if (!plane(p, static_cast<double>(k_below) / k, cut)) {
      out.push_back(std::move(p));
      return;
    }
    Piece below = std::move(below_), above = std::move(above_);
    split(std::move(below), k_below, out);
    split(std::move(above), k - k_below, out);
  }

  // A part's estimated tets.
  double estimate(const Piece& p) const { return cost(S_, p.samples); }

  int planes = 0;
  size_t target_scans = 0;
  std::vector<std::pair<int, double>> plane_at;
  size_t face_triangles = 0;
  std::string failure;

 private:
  // Cuts p at share q of its estimate (below_, above_): each axis in turn, at the quantile and
  // a little to either side; false where none cuts cleanly.
  bool plane(const Piece& p, double q, PlaneCut& cut) {
    if (p.samples.empty()) {
      failure = "a part with no estimated tets";
      return false;
    }
    std::vector<AlongAxis> along;
    std::array<int, 3> axes{0, 1, 2};
    for (int a = 0; a < 3; ++a) along.emplace_back(S_, p.samples, a);
    // Planes that cross the boundary steeply first (one grazing it leaves thin wedges), then
    // across the body's longest extent.
    std::array<double, 3> grazing;
    for (int a = 0; a < 3; ++a) grazing[a] = grazing_share(pool_, p.part, a, along[a].quantile(q));
    std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) {
      const bool ga = grazing[a] > grazing_tolerance, gb = grazing[b] > grazing_tolerance;
      if (ga != gb) return gb;
      return ga ? grazing[a] < grazing[b] : along[a].spread() > along[b].spread();
    });
    const FillPart points = fill_part(pool_, p.part);
    TargetField field(points.in.points, points.in.target);
    const auto target = [&](const Vec3& x) { return field.at(x); };
    for (int axis : axes)
      for (double shift : retry_shift) {
        const double x = off_the_points(pool_, p.part, axis, along[axis].quantile(q + shift));
        cut = cut_by_plane(pool_, p.part, axis, x, target, f_.L);
        if (!cut.failure.empty()) {
          if (failure.empty()) failure = cut.failure;
          continue;
        }
        below_ = Piece{std::move(cut.below), {}};
        above_ = Piece{std::move(cut.above), {}};
        for (int i : p.samples) (S_[i].x[axis] < x ? below_ : above_).samples.push_back(i);
        ++planes;
        plane_at.push_back({axis, x});
        face_triangles += cut.face_triangles;
        target_scans += field.scans();
        return true;
      }
    target_scans += field.scans();
    return false;
  }

  PointPool& pool_;
  std::vector<Sample> S_;
  FillFrame f_;
  Piece below_, above_;
};

std::vector<int> range(size_t b, size_t e) {
  std::vector<int> r(e - b);
  std::iota(r.begin(), r.end(), static_cast<int>(b));
  return r;
}

}  // namespace

FillParts fill_parts(const TetgenInput& whole, const FillLayout& L, int K, bool shell, bool planes,
                     const FillFrame& frame) {
  FillParts R;
  const bool shell_cut = shell && K >= 2 && !L.cut.empty();
  if (K <= 1 || (!planes && !shell_cut)) {
    R.parts = whole_part(whole);
    if (K > 1) R.short_by = "the fill cannot be cut";
    return R;
  }
  PointPool pool{whole.points, whole.target};
  std::vector<Sample> S = cost_samples(whole, L.envelope_triangles, frame);
  // The whole, and the shell's two parts (split_fill.h).
  Piece all{cut_part(whole_part(whole)[0], L.envelope_triangles), range(0, S.size())};
  Piece inner, outer;
  std::array<FillPart, 2> two;  // the shell's cut, as split_fill makes it
  if (shell_cut) {
    two = split_fill(whole, L);
    inner.part = cut_part(two[0], L.envelope_triangles);
    outer.part = cut_part(two[1], 0);
    Box cut_box = Box::empty();
    for (size_t v = L.cut_first; v < L.cut_end; ++v) cut_box.extend(whole.points[v]);
    for (size_t i = 0; i < S.size(); ++i) {
      const bool in = (S[i].x.array() > cut_box.lo.array()).all() &&
                      (S[i].x.array() < cut_box.hi.array()).all();
      (in ? inner : outer).samples.push_back(static_cast<int>(i));
    }
  }
  Cutter cutter(pool, S, frame);
  std::vector<Piece> out;
  const double total = cutter.estimate(all);
  const double in_cost = shell_cut ? cutter.estimate(inner) : 0, out_cost = total - in_cost;
  const int k_in =
      shell_cut ? std::clamp(static_cast<int>(std::lround(K * in_cost / total)), 1, K - 1) : 0;
  // A seeded inner part (slender_envelope.h) keeps its switches of its own: the shell's cut then.
  const bool by_shell = shell_cut && (!planes || !L.inner_switches.empty() ||
                                      std::max(in_cost / k_in, out_cost / (K - k_in)) <=
                                          shell_preference * total / K);
  auto split_at_shell = [&] {
    cutter.split(std::move(inner), k_in, out);
    cutter.split(std::move(outer), K - k_in, out);
  };
  if (by_shell && !planes) {
    out.push_back(std::move(inner)), out.push_back(std::move(outer));
  } else if (by_shell) {
    split_at_shell();
  } else {
    cutter.split(std::move(all), K, out);
    if (out.size() == 1 && shell_cut) {  // no plane cuts the whole: the shell's cut still does
      out.clear();
      split_at_shell();
    }
  }
  if (static_cast<int>(out.size()) < K)
    R.short_by = "a plane could not cut a part cleanly (" + cutter.failure + ")";
  for (const Piece& p : out) R.estimate.push_back(cutter.estimate(p));
  R.planes = cutter.planes;
  R.plane_at = cutter.plane_at;
  R.face_triangles = cutter.face_triangles;
  R.target_scans = cutter.target_scans;
  if (R.planes == 0) {  // as the shell's cut has always been made, point for point
    if (out.size() == 2) {
      R.parts = {std::move(two[0]), std::move(two[1])};
    } else {
      R.parts = whole_part(whole);
    }
    return R;
  }
  for (const Piece& p : out) R.parts.push_back(fill_part(pool, p.part));
  R.face_points.assign(pool.points.begin() + static_cast<long>(whole.points.size()),
                       pool.points.end());
  return R;
}

}  // namespace prismesh
