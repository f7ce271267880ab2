// prismesh — calling TetGen 1.5 through its library interface.
#include "plugins/tetgen_fill/tetgen_call.h"

#include <fcntl.h>
#include <tetgen.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "core/io/atomic_file.h"

namespace prismesh {
namespace {

std::string reason(int code) {
  switch (code) {
    case 1:
      return "out of memory";
    case 2:
      return "internal error";
    case 3:
      return "the boundary intersects itself (layer envelope crossing itself or another)";
    case 4:
      return "a very small input feature (envelope faces too close for the sizes asked)";
    case 5:
      return "two very close input facets";
    case 10:
      return "input error";
    default:
      return "error code " + std::to_string(code);
  }
}

// Redirects file descriptor 1 to /dev/null for its lifetime.
class QuietStdout {
 public:
  QuietStdout() {
    std::fflush(stdout);
    saved_ = ::dup(1);
    int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, 1);
      ::close(null);
    }
  }
  ~QuietStdout() {
    std::fflush(stdout);
    if (saved_ >= 0) {
      ::dup2(saved_, 1);
      ::close(saved_);
    }
  }
  QuietStdout(const QuietStdout&) = delete;
  QuietStdout& operator=(const QuietStdout&) = delete;

 private:
  int saved_ = -1;
};

// The symmetry plane's facet: a polygon of two vertices per segment, of one per point.
void add_plane_facet(const TetgenInput& in, tetgenio::facet& F) {
  const size_t n = in.plane_segments.size() + in.plane_points.size();
  F.numberofpolygons = static_cast<int>(n);
  F.polygonlist = new tetgenio::polygon[n];
  size_t k = 0;
  for (const auto& s : in.plane_segments) {
    tetgenio::polygon& p = F.polygonlist[k++];
    p.numberofvertices = 2;
    p.vertexlist = new int[2]{s[0], s[1]};
  }
  for (int v : in.plane_points) {
    tetgenio::polygon& p = F.polygonlist[k++];
    p.numberofvertices = 1;
    p.vertexlist = new int[1]{v};
  }
  F.numberofholes = static_cast<int>(in.plane_holes.size());
  F.holelist = new REAL[3 * in.plane_holes.size()];
  for (size_t h = 0; h < in.plane_holes.size(); ++h)
    for (int d = 0; d < 3; ++d) F.holelist[3 * h + d] = in.plane_holes[h][d];
}

// No boundary face of TetGen's mesh holds a point it added (-Y left no Steiner point on the
// envelope, the farfield or the plane).
bool boundary_kept(const tetgenio& out, int input_points) {
  if (!out.neighborlist || out.numberofcorners != 4) return false;
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    for (int k = 0; k < 4; ++k) {
      if (out.neighborlist[4 * t + k] >= 0) continue;
      for (int j = 0; j < 4; ++j)
        if (j != k && out.tetrahedronlist[4 * t + j] >= input_points) return false;
    }
  return true;
}

}  // namespace

TetgenOutput run_tetgen(const TetgenInput& in, bool phases) {
  tetgenio tin, tout;
  tin.firstnumber = 0;
  tin.numberofpoints = static_cast<int>(in.points.size());
  tin.pointlist = new REAL[3 * in.points.size()];
  for (size_t i = 0; i < in.points.size(); ++i)
    for (int d = 0; d < 3; ++d) tin.pointlist[3 * i + d] = in.points[i][d];
  tin.numberofpointmtrs = 1;
  tin.pointmtrlist = new REAL[in.points.size()];
  for (size_t i = 0; i < in.points.size(); ++i) tin.pointmtrlist[i] = in.target[i];
  const bool plane = !in.plane_segments.empty();
  tin.numberoffacets = static_cast<int>(in.triangles.size() + plane);
  tin.facetlist = new tetgenio::facet[tin.numberoffacets];
  for (size_t f = 0; f < in.triangles.size(); ++f) {
    tetgenio::facet& F = tin.facetlist[f];
    F.numberofpolygons = 1;
    F.polygonlist = new tetgenio::polygon[1];
    F.numberofholes = 0;
    F.holelist = nullptr;
    F.polygonlist[0].numberofvertices = 3;
    F.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) F.polygonlist[0].vertexlist[k] = in.triangles[f][k];
  }
  if (plane) add_plane_facet(in, tin.facetlist[in.triangles.size()]);
  tin.numberofholes = static_cast<int>(in.holes.size());
  tin.holelist = new REAL[3 * in.holes.size()];
  for (size_t h = 0; h < in.holes.size(); ++h)
    for (int d = 0; d < 3; ++d) tin.holelist[3 * h + d] = in.holes[h][d];

  std::string sw = in.switches + (phases ? "nz" : "nQz");
  std::vector<char> buf(sw.begin(), sw.end());
  buf.push_back(0);
  // While recovering a missing boundary edge TetGen flips round it in stars it grows without
  // bound by default; on a sliver envelope (an aerofoil's span-long triangles) a few edges took
  // most of a fill that way. With stars bounded it inserts Steiner points instead, which -Y then
  // suppresses; should one stay on the boundary, or the call fail, TetGen runs again unbounded.
  auto tetgen = [&](int star) {
    tetgenbehavior b;
    if (!b.parse_commandline(buf.data())) throw GeometryError("TetGen: bad switches '" + sw + "'");
    b.flipstarsize = star;
    // TetGen prints its diagnostics to stdout even with -Q; keep them off the user's terminal
    // (the error is reported as one line below).
    std::optional<QuietStdout> quiet;
    if (!phases) quiet.emplace();
    tetrahedralize(&b, &tin, &tout);
  };
  bool kept = false;
  try {
    tetgen(flip_star_limit);
    kept = boundary_kept(tout, tin.numberofpoints);
  } catch (int) {
  }
  if (!kept) {
    tout.deinitialize();
    tout.initialize();
    try {
      tetgen(-1);
    } catch (int code) {
      throw GeometryError("TetGen failed: " + reason(code));
    }
  }
  if (tout.numberofpoints < tin.numberofpoints || tout.numberofcorners != 4)
    throw GeometryError("TetGen returned an unexpected mesh");
  for (int i = 0; i < tin.numberofpoints; ++i)
    for (int d = 0; d < 3; ++d)
      if (tout.pointlist[3 * i + d] != tin.pointlist[3 * i + d])
        throw GeometryError("TetGen moved or reordered input point " + std::to_string(i));
  TetgenOutput out;
  for (int i = tin.numberofpoints; i < tout.numberofpoints; ++i)
    out.new_points.emplace_back(tout.pointlist[3 * i], tout.pointlist[3 * i + 1],
                                tout.pointlist[3 * i + 2]);
  out.tets.resize(tout.numberoftetrahedra);
  std::memcpy(out.tets.data(), tout.tetrahedronlist, sizeof(int) * 4 * out.tets.size());
  if (tout.neighborlist) {
    out.neighbours.resize(out.tets.size());
    std::memcpy(out.neighbours.data(), tout.neighborlist, sizeof(int) * 4 * out.tets.size());
  }
  return out;
}

double merge_tolerance(double shortest, double diagonal) {
  const double T = 1e-3 * shortest / diagonal;
  if (T >= 1e-8) return 0;
  if (T >= 1e-15) return T;
  std::ostringstream e;
  e << "the farfield box's diagonal, " << diagonal << ", is " << diagonal / shortest
    << " times the envelope's shortest edge, " << shortest
    << ": TetGen cannot tell points that close apart in double precision; lower farfield.D";
  throw GeometryError(e.str());
}

void save_tetgen_input(const TetgenInput& in, const std::string& base) {
  auto file = [&](const std::string& ext) {
    auto f = std::make_unique<AtomicFile>(base + ext);
    f->stream().precision(17);
    return f;
  };
  auto node = file(".node"), poly = file(".poly"), mtr = file(".mtr");
  node->stream() << in.points.size() << " 3 0 0\n";
  mtr->stream() << in.points.size() << " 1\n";
  for (size_t i = 0; i < in.points.size(); ++i) {
    const Vec3& p = in.points[i];
    node->stream() << i << " " << p.x() << " " << p.y() << " " << p.z() << "\n";
    mtr->stream() << in.target[i] << "\n";
  }
  auto& P = poly->stream();
  const bool plane = !in.plane_segments.empty();
  P << "0 3 0 0\n" << in.triangles.size() + plane << " 0\n";
  for (const auto& t : in.triangles) P << "1\n3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  if (plane) {
    P << in.plane_segments.size() + in.plane_points.size() << " " << in.plane_holes.size() << "\n";
    for (const auto& s : in.plane_segments) P << "2 " << s[0] << " " << s[1] << "\n";
    for (int v : in.plane_points) P << "1 " << v << "\n";
    for (size_t h = 0; h < in.plane_holes.size(); ++h)
      P << h << " " << in.plane_holes[h].x() << " " << in.plane_holes[h].y() << " "
        << in.plane_holes[h].z() << "\n";
  }
  P << in.holes.size() << "\n";
  for (size_t h = 0; h < in.holes.size(); ++h)
    P << h << " " << in.holes[h].x() << " " << in.holes[h].y() << " " << in.holes[h].z() << "\n";
  P << "0\n";
  node->commit(), poly->commit(), mtr->commit();
}

}  // namespace prismesh
