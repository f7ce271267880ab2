// prismesh — stage farfield: the outer boundary, given to the fill with target length L at its
// points. A box (paper Sec. II-F): the wall's bounding box grown by D reference lengths, further
// upstream or downstream where asked, each face tiled with a uniform grid of right triangles of
// edge about L. Or a sphere D reference lengths beyond the box's half diagonal, tiled as a
// subdivided icosahedron (near-equilateral triangles of edge about L; a half model's half sphere
// as half an octahedron, whose rim lies on the plane). It needs only the wall,
// and keeps the boundary apart from the mesh (the fill merges it), so it may run before the
// layers change: the fill can then start TetGen ahead.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <map>
#include <utility>

#include "core/errors.h"
#include "core/geometry/box_lattice.h"
#include "core/geometry/intersect.h"
#include "core/stage.h"

namespace prismesh {
namespace {

// TetGen fills the region with tets of about L near the boundary: some five per L^3 cell, at ~300
// bytes each in TetGen 1.5, so 2e7 cells is past 30 GB before the fill near the wall.
constexpr double max_cells = 2e7;

void refuse_cells(double cells, double L, const std::string& what) {
  if (cells <= max_cells) return;
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "L = %.4g is too small for the %s: its fill alone would need some %.2g "
                "tetrahedra (5 per L^3); raise L",
                L, what.c_str(), 5 * cells);
  throw InputError("farfield", buf);
}

// The box's faces as a lattice of squares of about L, two right triangles each, wound into the
// domain (toward the box's centre).
void tile_box(FarfieldBox& F, const Vec3& lo, const Vec3& hi, double L) {
  const Vec3 size = hi - lo;
  // The lattice's steps in floating point first: ceil(size / L) of a tiny L overflows an int.
  double steps[3];
  for (int a = 0; a < 3; ++a) steps[a] = std::max(1.0, std::ceil(size[a] / L - 1e-9));
  char what[96];
  std::snprintf(what, sizeof what, "box (%.4g x %.4g x %.4g)", size.x(), size.y(), size.z());
  refuse_cells(steps[0] * steps[1] * steps[2], L, what);
  const int n[3] = {static_cast<int>(steps[0]), static_cast<int>(steps[1]),
                    static_cast<int>(steps[2])};
  auto lid = [&](int i, int j, int k) {
    return (static_cast<long>(k) * (n[1] + 1) + j) * (n[0] + 1) + i;
  };
  std::vector<int> id(static_cast<size_t>(n[0] + 1) * (n[1] + 1) * (n[2] + 1), -1);
  auto vertex = [&](int i, int j, int k) {
    int& v = id[lid(i, j, k)];
    if (v < 0) {
      v = static_cast<int>(F.points.size());
      F.points.emplace_back(lo.x() + size.x() * i / n[0], lo.y() + size.y() * j / n[1],
                            lo.z() + size.z() * k / n[2]);
    }
    return v;
  };
  F.triangles = box_lattice_triangles(n, vertex);
  for (auto& t : F.triangles) std::swap(t[1], t[2]);
  F.inner = Box{lo, hi};
}

// A polyhedron inscribed in the unit sphere, each face cut into n^2 triangles and projected onto
// the sphere, wound into the domain (toward the centre). A point shared by faces is made once:
// its position on the flat face is summed over the corners in the order of their ids, so both
// faces of an edge compute the same doubles. `stretch`: 1 / the faces' inradius, the most that
// projection stretches a face (at its centre), so steps of edge / n there stay within L.
struct Polyhedron {
  std::vector<Vec3> corners;
  std::vector<std::array<int, 3>> faces;  // outward
  double edge, stretch;
};

// The icosahedron: near-equilateral triangles. Its faces cross every coordinate plane.
Polyhedron icosahedron() {
  const double g = (1 + std::sqrt(5.0)) / 2;
  Polyhedron P;
  P.corners = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
               {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  P.faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  P.edge = 2 / std::sqrt(g * g + 1);
  P.stretch = 1 / 0.79465447229;
  return P;
}

// The octahedron's faces on one side of a coordinate plane: a half sphere whose rim lies on the
// plane (its edges there are the octahedron's, in the plane, so their points stay exactly on it).
Polyhedron half_octahedron(const SymmetryPlane& S) {
  Polyhedron P;
  for (int a = 0; a < 3; ++a)
    for (double s : {1.0, -1.0}) P.corners.push_back(Vec3::Unit(a) * s);
  for (int i : {0, 1})
    for (int j : {2, 3})
      for (int k : {4, 5}) {
        std::array<int, 3> f = {i, j, k};
        const Vec3 n = (P.corners[j] - P.corners[i]).cross(P.corners[k] - P.corners[i]);
        if (n.dot(P.corners[i] + P.corners[j] + P.corners[k]) < 0) std::swap(f[1], f[2]);
        double side = 0;
        for (int v : f) side += P.corners[v][S.axis];
        if (side * S.side > 0) P.faces.push_back(f);
      }
  P.edge = std::sqrt(2.0);
  P.stretch = std::sqrt(3.0);
  return P;
}

void tile_sphere(FarfieldBox& F, const Vec3& c, double R, double L, const Polyhedron& P) {
  refuse_cells(4.0 / 3 * M_PI * R * R * R / (L * L * L), L, "sphere");
  const int n = std::max(1, static_cast<int>(std::ceil(P.stretch * P.edge * R / L - 1e-9)));
  std::map<std::array<double, 3>, int> ids;
  auto vertex = [&](const std::array<int, 3>& f, int i, int j) {
    std::array<std::pair<int, int>, 3> w = {{{f[0], n - i - j}, {f[1], i}, {f[2], j}}};
    std::sort(w.begin(), w.end());
    Vec3 p = Vec3::Zero();
    for (const auto& [v, k] : w) p += P.corners[v] * (static_cast<double>(k) / n);
    const auto [it, fresh] = ids.try_emplace({p.x(), p.y(), p.z()}, F.points.size());
    if (fresh) F.points.push_back(c + R * p.normalized());
    return it->second;
  };
  for (const auto& f : P.faces)
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        const int a = vertex(f, i, j), b = vertex(f, i + 1, j), d = vertex(f, i, j + 1);
        F.triangles.push_back({a, d, b});  // the face's own order is outward
        if (i + j + 1 < n) F.triangles.push_back({b, d, vertex(f, i + 1, j + 1)});
      }
  // Flat triangles of edge L sag about L^2 / (6 R) inside the sphere; L^2 / R is a safe bound.
  const double half = (R - L * L / R) / std::sqrt(3.0);
  F.inner = Box{c - Vec3::Constant(half), c + Vec3::Constant(half)};
}

// A half model's box: its face on the symmetry plane is not the farfield's but the plane's
// (the fill's facet there, plane_facet.h), so its triangles and the points only they used go. The
// inner box stays the whole one, mirrored: what must fit in it is the whole body's.
void open_on_plane(FarfieldBox& F, const SymmetryPlane& P) {
  std::vector<std::array<int, 3>> kept;
  std::vector<int> id(F.points.size(), -1);
  for (const auto& t : F.triangles) {
    bool flat = true;
    for (int v : t) flat &= P.holds(F.points[v]);
    if (!flat) kept.push_back(t);
  }
  std::vector<Vec3> points;
  for (auto& t : kept)
    for (int& v : t) {
      if (id[v] < 0) id[v] = static_cast<int>(points.size()), points.push_back(F.points[v]);
      v = id[v];
    }
  F.points = std::move(points);
  F.triangles = std::move(kept);
  (P.side > 0 ? F.inner.lo : F.inner.hi)[P.axis] =
      2 * P.value - (P.side > 0 ? F.inner.hi : F.inner.lo)[P.axis];
}

// The input's own outer boundary (read_surface.patches), wound into the domain; its target the
// mean edge length unless L is given. Its inner box: the largest cube about the wall box's
// centre inside the ball that reaches its nearest triangle.
void take_input_outer(FarfieldBox& F, const InputOuter& O, const Vec3& centre,
                      const std::optional<double>& L) {
  F.points = O.points;
  F.triangles = O.triangles;
  for (auto& t : F.triangles) std::swap(t[1], t[2]);
  double sum = 0, nearest = std::numeric_limits<double>::infinity();
  for (const auto& t : O.triangles) {
    const Vec3 &a = O.points[t[0]], &b = O.points[t[1]], &c = O.points[t[2]];
    sum += ((b - a).norm() + (c - b).norm() + (a - c).norm()) / 3;
    nearest = std::min(nearest, (closest_on_triangle(centre, a, b, c) - centre).norm());
  }
  F.target = L ? *L : sum / O.triangles.size();
  const double half = nearest / std::sqrt(3.0);
  F.inner = Box{centre - Vec3::Constant(half), centre + Vec3::Constant(half)};
  bool parts = false;
  for (BoundaryKind k : O.kind) parts |= k != BoundaryKind::farfield;
  if (parts) F.part = O.kind;
  F.names = O.name;
}

class Farfield : public Stage {
 public:
  explicit Farfield(Params& p) {
    shape_ = p.choice("shape", "box", {"box", "sphere"},
                      "a box round the wall, or a sphere about its centre");
    d_ = p.number("D", 20,
                  "distance from the wall's bounding box (a sphere: beyond its half diagonal), "
                  "in reference lengths",
                  Range::positive());
    l_ = p.number_or_auto("L", "farfield edge length; auto = D reference length / 8",
                          Range::positive());
    up_ = p.number_or_auto("upstream",
                           "a box's distance upstream of the wall, in reference lengths; auto = D",
                           Range::positive());
    down_ = p.number_or_auto(
        "downstream", "a box's distance downstream of the wall, in reference lengths; auto = D",
        Range::positive());
    flow_ = p.choice("flow", "x", {"x", "-x", "y", "-y", "z", "-z"},
                     "the free stream's direction, for upstream and downstream");
    split_ = p.flag("split", false,
                    "name the boundary by the flow: inlet (the box's upstream face, or the "
                    "sphere's upstream half), outlet (downstream) and farfield (the box's sides)");
    if (shape_ == "sphere" && (up_ || down_))
      p.fail(up_ ? "upstream" : "downstream", "is a box's: a sphere is D from the wall all round");
  }
  std::vector<std::string> needs() const override { return {"surface"}; }
  std::vector<std::string> provides() const override { return {"farfield"}; }

  void run(Context& ctx) override {
    const double ref = ctx.reference_length;
    const double L = l_ ? *l_ : d_ * ref / 8;
    FarfieldBox& F = ctx.farfield;
    F = FarfieldBox{};
    F.target = L;
    Json& r = ctx.report["farfield"];
    char buf[200];
    if (!ctx.outer.triangles.empty()) {
      if (split_)
        throw InputError("farfield",
                         "split names the farfield's own box; the input's outer "
                         "boundary is named by read_surface.patches");
      take_input_outer(F, ctx.outer, 0.5 * (ctx.bbox_lo + ctx.bbox_hi), l_);
      r["shape"] = "input";
      r["L"] = Json(F.target);
      r["triangles"] = Json(static_cast<long>(F.triangles.size()));
      std::snprintf(buf, sizeof buf,
                    "the input's outer boundary (read_surface.patches), %zu triangles, L = %.4g%s",
                    F.triangles.size(), F.target, l_ ? "" : " (its mean edge; D and shape unused)");
      ctx.out() << "      " << buf << "\n";
      return;
    }
    if (shape_ == "sphere") {
      const Vec3 c = 0.5 * (ctx.bbox_lo + ctx.bbox_hi);
      const double R = 0.5 * (ctx.bbox_hi - ctx.bbox_lo).norm() + d_ * ref;
      refuse_beyond_precision({c + Vec3::Constant(R), c - Vec3::Constant(R)}, L, ref);
      // A half model's: the half sphere, its centre on the plane (the mirrored wall's box is
      // symmetric about it).
      tile_sphere(F, c, R, L,
                  ctx.symmetry.active() ? half_octahedron(ctx.symmetry) : icosahedron());
      r["radius"] = Json(R);
      std::snprintf(buf, sizeof buf, "sphere of radius %.4g, L = %.4g%s, %zu triangles", R, L,
                    l_ ? "" : " (D reference length / 8)", F.triangles.size());
    } else {
      const int a = flow_.back() - 'x';
      const bool reverse = flow_[0] == '-';
      Vec3 lo = ctx.bbox_lo - Vec3::Constant(d_ * ref), hi = ctx.bbox_hi + Vec3::Constant(d_ * ref);
      const double up = (up_ ? *up_ : d_) * ref, down = (down_ ? *down_ : d_) * ref;
      lo[a] = ctx.bbox_lo[a] - (reverse ? down : up);
      hi[a] = ctx.bbox_hi[a] + (reverse ? up : down);
      refuse_beyond_precision({lo, hi, hi - lo}, L, ref);
      const SymmetryPlane& P = ctx.symmetry;
      if (P.active()) (P.side > 0 ? lo : hi)[P.axis] = P.value;
      tile_box(F, lo, hi, L);
      if (P.active()) open_on_plane(F, P);
      const Vec3 size = hi - lo;
      std::snprintf(buf, sizeof buf, "box %.4g x %.4g x %.4g, L = %.4g%s, %zu triangles", size.x(),
                    size.y(), size.z(), L, l_ ? "" : " (D reference length / 8)",
                    F.triangles.size());
    }
    if (split_) split(F);
    r["shape"] = shape_;
    r["split"] = Json(split_);
    r["D"] = Json(d_);
    r["L"] = Json(L);
    r["triangles"] = Json(static_cast<long>(F.triangles.size()));
    ctx.out() << "      " << buf << "\n";
  }

 private:
  void refuse_beyond_precision(std::initializer_list<Vec3> xs, double L, double ref) const {
    bool ok = std::isfinite(L);
    for (const Vec3& x : xs) ok &= finite(x);
    if (ok) return;
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "D = %.4g reference lengths of %.4g puts the %s beyond double precision: "
                  "lower farfield.D",
                  d_, ref, shape_.c_str());
    throw InputError("farfield", buf);
  }

  // Each triangle's patch by its outward normal against the flow: a box's faces along the flow
  // are its inlet and outlet, the others its sides; a sphere's halves.
  void split(FarfieldBox& F) const {
    Vec3 flow = Vec3::Zero();
    flow[flow_.back() - 'x'] = flow_[0] == '-' ? -1 : 1;
    const double cut = shape_ == "sphere" ? 0 : 0.5;
    for (const auto& t : F.triangles) {
      const Vec3 out =
          -triangle_normal(F.points[t[0]], F.points[t[1]], F.points[t[2]]).normalized();
      const double d = out.dot(flow);
      F.part.push_back(d < -cut   ? BoundaryKind::inlet
                       : d >= cut ? BoundaryKind::outlet
                                  : BoundaryKind::farfield);
    }
  }

  std::string shape_, flow_;
  bool split_ = false;
  double d_;
  std::optional<double> l_, up_, down_;
};

}  // namespace

PRISMESH_STAGE(Farfield, "farfield",
               "the outer boundary: a box D reference lengths from the wall (further upstream or "
               "downstream if asked), tiled with right triangles of edge L (Sec. II-F), or a "
               "sphere tiled as a subdivided icosahedron (a half model's: half an octahedron)");

}  // namespace prismesh
