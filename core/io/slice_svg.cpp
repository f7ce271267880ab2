// prismesh — mesh slice pictures.
#include "core/io/slice_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.h"
#include "core/io/atomic_file.h"

namespace prismesh {
namespace {

// Edges of each cell type (vertex pairs), for the plane crossings.
const std::vector<std::array<int, 2>>& edges(CellType t) {
  static const std::vector<std::array<int, 2>> tet = {{0, 1}, {0, 2}, {0, 3},
                                                      {1, 2}, {1, 3}, {2, 3}};
  static const std::vector<std::array<int, 2>> pyr = {{0, 1}, {1, 2}, {2, 3}, {3, 0},
                                                      {0, 4}, {1, 4}, {2, 4}, {3, 4}};
  static const std::vector<std::array<int, 2>> pri = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5},
                                                      {5, 3}, {0, 3}, {1, 4}, {2, 5}};
  static const std::vector<std::array<int, 2>> hex = {{0, 1}, {1, 2}, {2, 3}, {3, 0},
                                                      {4, 5}, {5, 6}, {6, 7}, {7, 4},
                                                      {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  switch (t) {
    case CellType::tet:
      return tet;
    case CellType::pyramid:
      return pyr;
    case CellType::prism:
      return pri;
    case CellType::hex:
      return hex;
  }
  return tet;
}

}  // namespace

long write_slice_svg(const VolumeMesh& m, const SliceOptions& o, const std::string& path) {
  // Drawn axes: the two others in order (x-plane: y right, z up; y-plane: x, z; z-plane: x, y).
  const int u = o.axis == 0 ? 1 : 0, w = o.axis == 2 ? 1 : 2;
  struct Poly {
    int type;
    std::vector<std::array<double, 2>> p;
  };
  std::vector<Poly> polys;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    for (size_t c = 0; c < m.count(ct); ++c) {
      const int* v = m.cell(ct, c);
      Poly poly{t, {}};
      for (const auto& e : edges(ct)) {
        const Vec3 &a = m.points[v[e[0]]], &b = m.points[v[e[1]]];
        const double da = a[o.axis] - o.value, db = b[o.axis] - o.value;
        if ((da < 0) == (db < 0) || da == db) continue;
        const Vec3 x = a + (b - a) * (da / (da - db));
        poly.p.push_back({x[u], x[w]});
      }
      if (poly.p.size() < 3) continue;
      // The section of a cell is convex for planar faces: order by angle about the centre.
      double cx = 0, cy = 0;
      for (const auto& q : poly.p) cx += q[0], cy += q[1];
      cx /= poly.p.size(), cy /= poly.p.size();
      std::sort(poly.p.begin(), poly.p.end(), [&](const auto& a, const auto& b) {
        return std::atan2(a[1] - cy, a[0] - cx) < std::atan2(b[1] - cy, b[0] - cx);
      });
      bool inside = !o.has_window;
      for (const auto& q : poly.p) {
        if (o.has_window)
          inside |= q[0] >= o.window[0] && q[0] <= o.window[1] && q[1] >= o.window[2] &&
                    q[1] <= o.window[3];
      }
      if (!inside) continue;
      for (const auto& q : poly.p)
        for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
      polys.push_back(std::move(poly));
    }
  }
  if (polys.empty()) throw InputError(path, "no cell crosses the slice plane");
  if (o.has_window)
    lo[0] = o.window[0], hi[0] = o.window[1], lo[1] = o.window[2], hi[1] = o.window[3];
  const double sx = o.width_px / (hi[0] - lo[0]);
  const int height = static_cast<int>(std::ceil((hi[1] - lo[1]) * sx));
  // tet, pyramid, prism, hex
  static const char* fill[] = {"#d9d9d9", "#f4a259", "#5b8def", "#4caf50"};
  AtomicFile f(path);
  auto& os = f.stream();
  char buf[128];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\">\n",
                o.width_px, height + 24);
  os << buf
     << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g stroke=\"black\" "
        "stroke-width=\"0.4\">\n";
  std::string points, first;
  for (const auto& poly : polys) {
    // A section smaller than the picture's resolution (a thin layer's, far from the window's
    // scale) prints as one point repeated and draws nothing: left out, the file is smaller.
    points.clear();
    bool visible = false;
    for (const auto& q : poly.p) {
      const int n = std::snprintf(buf, sizeof buf, "%.2f,%.2f ", (q[0] - lo[0]) * sx,
                                  height - (q[1] - lo[1]) * sx);
      if (points.empty()) first.assign(buf, n);
      visible |= first.compare(0, std::string::npos, buf, n) != 0;
      points.append(buf, n);
    }
    if (visible)
      os << "<polygon fill=\"" << fill[poly.type] << "\" points=\"" << points << "\"/>\n";
  }
  os << "</g>\n<g font-family=\"sans-serif\" font-size=\"14\">\n";
  const char* names[] = {"tet", "pyramid", "prism", "hex"};
  for (int t = 0; t < 4; ++t) {
    std::snprintf(
        buf, sizeof buf,
        "<rect x=\"%d\" y=\"%d\" width=\"14\" height=\"14\" fill=\"%s\" stroke=\"black\"/>",
        10 + 110 * t, height + 5, fill[t]);
    os << buf;
    std::snprintf(buf, sizeof buf, "<text x=\"%d\" y=\"%d\">%s</text>\n", 30 + 110 * t, height + 17,
                  names[t]);
    os << buf;
  }
  os << "</g>\n</svg>\n";
  f.commit();
  return static_cast<long>(polys.size());
}

}  // namespace prismesh
