// prismesh — stage farfield: the wall's bounding box grown by D reference lengths, each face tiled
// with a uniform grid of right triangles of edge about L (paper Sec. II-F); its vertices get target
// length L for the fill. It needs only the wall, and keeps the box apart from the mesh (the fill
// merges it), so it may run before the layers change: the fill can then start TetGen ahead.
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/errors.h"
#include "core/geometry/box_lattice.h"
#include "core/stage.h"

namespace prismesh {
namespace {

class Farfield : public Stage {
 public:
  explicit Farfield(Params& p) {
    d_ = p.number("D", 20, "distance from the wall's bounding box, in reference lengths",
                  Range::positive());
    l_ = p.number_or_auto("L", "farfield edge length; auto = D reference length / 8",
                          Range::positive());
  }
  std::vector<std::string> needs() const override { return {"surface"}; }
  std::vector<std::string> provides() const override { return {"farfield"}; }

  void run(Context& ctx) override {
    const double L = l_ ? *l_ : d_ * ctx.reference_length / 8;
    const Vec3 lo = ctx.bbox_lo - Vec3::Constant(d_ * ctx.reference_length);
    const Vec3 hi = ctx.bbox_hi + Vec3::Constant(d_ * ctx.reference_length);
    const Vec3 size = hi - lo;
    if (!finite(lo) || !finite(hi) || !finite(size) || !std::isfinite(L)) {
      char buf[160];
      std::snprintf(
          buf, sizeof buf,
          "D = %.4g reference lengths of %.4g puts the box beyond double precision: lower "
          "farfield.D",
          d_, ctx.reference_length);
      throw InputError("farfield", buf);
    }
    // The lattice's steps in floating point first: ceil(size / L) of a tiny L overflows an int.
    double steps[3];
    for (int a = 0; a < 3; ++a) steps[a] = std::max(1.0, std::ceil(size[a] / L - 1e-9));
    // TetGen fills the box with tets of about L near it: some five per L^3 cell, at ~300 bytes
    // each in TetGen 1.5, so 2e7 cells is past 30 GB before the fill near the wall.
    const double cells = steps[0] * steps[1] * steps[2];
    if (!(cells <= 2e7)) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "L = %.4g is too small for the box (%.4g x %.4g x %.4g): its fill alone "
                    "would need some %.2g tetrahedra (5 per L^3); raise L",
                    L, size.x(), size.y(), size.z(), 5 * cells);
      throw InputError("farfield", buf);
    }
    const int n[3] = {static_cast<int>(steps[0]), static_cast<int>(steps[1]),
                      static_cast<int>(steps[2])};
    FarfieldBox& F = ctx.farfield;
    F = FarfieldBox{};
    // Lattice points on the box surface only.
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
    // Wound into the domain, toward the box's centre.
    F.triangles = box_lattice_triangles(n, vertex);
    for (auto& t : F.triangles) std::swap(t[1], t[2]);
    F.target = L;
    Json& r = ctx.report["farfield"];
    r["D"] = Json(d_);
    r["L"] = Json(L);
    r["triangles"] = Json(static_cast<long>(F.triangles.size()));
    char buf[160];
    std::snprintf(buf, sizeof buf, "box %.4g x %.4g x %.4g, L = %.4g%s, %zu triangles", size.x(),
                  size.y(), size.z(), L, l_ ? "" : " (D reference length / 8)", F.triangles.size());
    ctx.out() << "      " << buf << "\n";
  }

 private:
  double d_;
  std::optional<double> l_;
};

}  // namespace

PRISMESH_STAGE(Farfield, "farfield",
               "farfield box D reference lengths from the wall, tiled with right triangles of edge "
               "L (Sec. II-F)");

}  // namespace prismesh
