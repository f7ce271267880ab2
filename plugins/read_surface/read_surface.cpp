// prismesh — stage read_surface: reads the wall (STL/OBJ/OFF/PLY), validates it and builds the
// OpenMesh wall surface with patch and shell face properties (ALGORITHM.md Sec. 0).
#include <sys/stat.h>

#include <cmath>
#include <exception>
#include <sstream>
#include <system_error>
#include <thread>

#include "core/errors.h"
#include "core/stage.h"
#include "plugins/read_surface/half_model.h"
#include "plugins/read_surface/input_patches.h"
#include "plugins/read_surface/surface_checks.h"

namespace prismesh {
namespace {

bool exists(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}

// The OpenMesh wall of a checked surface, with each face's patch and shell.
void build_surface(const RawSurface& raw, const CheckedSurface& s, SurfaceMesh& m) {
  m.clear();
  std::vector<SurfaceMesh::VertexHandle> vh;
  vh.reserve(s.points.size());
  for (const auto& p : s.points) vh.push_back(m.add_vertex({p.x(), p.y(), p.z()}));
  auto patch = OpenMesh::getOrMakeProperty<OpenMesh::FaceHandle, int>(m, prop::patch);
  auto shell = OpenMesh::getOrMakeProperty<OpenMesh::FaceHandle, int>(m, prop::shell);
  for (size_t t = 0; t < s.tris.size(); ++t) {
    auto f = m.add_face(vh[s.tris[t][0]], vh[s.tris[t][1]], vh[s.tris[t][2]]);
    if (!f.is_valid()) throw InputError(raw.where(t), "triangle could not be added (non-manifold)");
    patch[f] = raw.patch[t];
    shell[f] = s.shell[t];
  }
}

class ReadSurface : public Stage {
  // A relative path that is not found from the working directory is looked up in the source
  // tree, so the bundled default geometry works from any directory.
  std::vector<std::string> resolved() const {
    std::vector<std::string> out;
    for (const std::string& in : inputs_) {
      const std::string bundled = std::string(PRISMESH_SOURCE_DIR) + "/" + in;
      out.push_back(!in.empty() && in[0] != '/' && !exists(in) && exists(bundled) ? bundled : in);
    }
    return out;
  }

 public:
  explicit ReadSurface(Params& p) {
    inputs_ = p.texts("input", {},
                      "surface file (.stl, .obj, .off, .ply), or a list of them meshed as one "
                      "wall, their patches kept apart; --input sets one");
    // `chord` is the name pipelines used first; either, not both.
    const std::optional<double> ref = p.number_or_auto(
        "reference_length",
        "the length relative sizes are multiples of (layers h1 and H, farfield D and L, the "
        "Reynolds number); auto = the largest bounding-box extent (on a wing, its span: give the "
        "chord)",
        Range::positive());
    const std::optional<double> chord =
        p.number_or_auto("chord", "the former name of reference_length", Range::positive());
    if (ref && chord)
      p.fail("chord", "and reference_length both give the reference length: give one");
    ref_ = ref ? ref : chord;
    ref_key_ = ref ? "reference_length" : "chord";
    opt_.weld_tolerance = p.number("weld_tolerance", 1e-9,
                                   "vertices closer than this times the bbox diagonal are one",
                                   Range::between(0, 1e-3));
    opt_.self_intersection =
        p.flag("check_intersections", true, "reject self-intersecting or intersecting shells");
    const std::string sym = p.text(
        "symmetry", "auto",
        "a half model's symmetry plane, x=V, y=V or z=V: the open surface's boundary lies on "
        "it, and the mesh is the half on the wall's side, the plane a symmetry patch; auto = "
        "the axis plane an open surface's boundary lies on (said when found); none = an open "
        "surface is refused");
    if (sym != "auto" && sym != "none") {
      plane_ = parse_symmetry_plane(sym);
      if (!plane_) p.fail("symmetry", "'" + sym + "' is not x=V, y=V, z=V, auto or none");
    }
    opt_.open_ok = sym != "none";
    for (auto& [name, b] : p.blocks(
             "patches", "type",
             "each input patch's type, by its name (an STL solid, an OBJ group, a file's): wall "
             "(layers grown on it; the default), or symmetry (a triangulated symmetry plane "
             "closing a half model: its faces are dropped and the rest meshed as the half on "
             "that plane), or farfield, inlet, outlet: together one closed surface round the "
             "wall, the outer boundary in place of the farfield stage's own")) {
      const std::string type =
          b.choice("type", "wall", {"wall", "symmetry", "farfield", "inlet", "outlet"},
                   "the patch's boundary type");
      if (type == "symmetry" && sym == "none")
        b.fail("type", "symmetry, but read_surface.symmetry is none");
      b.done();
      patch_types_.push_back({name, type, b.where("type")});
    }
    where_ = p.where("input");
    ref_where_ = p.where(ref_key_);
    sym_where_ = p.where("symmetry");
  }
  std::vector<std::string> provides() const override { return {"surface"}; }
  std::vector<Source> reads() const override {
    std::vector<Source> out;
    for (const std::string& path : resolved())
      if (!path.empty()) out.push_back({path, "input surface"});
    return out;
  }

  void run(Context& ctx) override {
    if (inputs_.empty() || inputs_[0].empty())
      throw InputError(where_, "no input surface: give --input SURFACE or read_surface.input");
    const std::vector<std::string> paths = resolved();
    const std::string& path = paths[0];
    RawSurface raw = read_surface_files(paths);
    Box box = Box::empty();
    for (const Vec3& p : raw.points) box.extend(p);
    const double tol = plane_tolerance * (box.hi - box.lo).norm();
    const std::optional<SymmetryPlane> plane = typed_plane(raw, tol);
    std::vector<BoundaryKind> outer_kinds;
    const RawSurface outer = take_outer_patches(raw, patch_types_, outer_kinds);
    SurfaceCheckOptions first = opt_;
    first.open_ok |= plane.has_value();
    CheckedSurface s = check_topology(raw, first);
    const size_t input_triangles = s.tris.size();
    ctx.symmetry = SymmetryPlane{};
    if (!s.open_edges.empty()) {
      // A half model: from here on the wall is the whole body, mirrored (half_model.h).
      ctx.symmetry = boundary_plane(raw, s, plane, tol);
      raw = mirrored_whole(raw, s, ctx.symmetry, tol);
      SurfaceCheckOptions closed = opt_;
      closed.open_ok = false;
      s = check_topology(raw, closed);
    } else if (plane) {
      throw InputError(sym_where_, "symmetry " + plane->name() +
                                       " is given but the surface is closed (a half model is "
                                       "open on its plane)");
    }
    // The self-intersection and nesting tests beside the halfedge build: both only read s, and
    // take about as long. Their failure is reported first, as when they ran before the build.
    std::exception_ptr placement, build;
    auto place = [&] {
      try {
        check_placement(raw, s, opt_);
      } catch (...) {
        placement = std::current_exception();
      }
    };
    {
      std::thread t;
      try {
        t = std::thread(place);
      } catch (const std::system_error&) {  // no thread to spare: one after the other
        place();
      }
      try {
        build_surface(raw, s, ctx.surface);
      } catch (...) {
        build = std::current_exception();
      }
      if (t.joinable()) t.join();
    }
    if (placement) std::rethrow_exception(placement);
    if (build) std::rethrow_exception(build);
    if (!outer.tris.empty() && ctx.symmetry.active())
      throw InputError(outer.where(0),
                       "an input farfield round a half model is not supported: "
                       "the farfield stage makes the half box or sphere");
    for (int sh : s.flipped_shells)
      ctx.out() << "      shell " << sh + 1 << " had negative enclosed volume: flipped\n";
    const SurfaceMesh& m = ctx.surface;
    ctx.input_path = path;
    ctx.patch_names = raw.patch_names;
    ctx.shell_count = s.shell_count;
    ctx.outer =
        outer.tris.empty() ? InputOuter{} : outer_boundary(outer, outer_kinds, raw, s, opt_);
    Vec3 lo = s.points[0], hi = s.points[0];
    for (const auto& p : s.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    ctx.bbox_lo = lo;
    ctx.bbox_hi = hi;
    ctx.reference_length = ref_ ? *ref_ : (hi - lo).maxCoeff();
    ctx.reference_length_given = ref_.has_value();
    refuse_far_reference((hi - lo).maxCoeff());

    Json& r = ctx.report["surface"];
    r["file"] = path;
    if (paths.size() > 1) {
      Json files = Json::array();
      for (const auto& f : paths) files.push_back(f);
      r["files"] = files;
    }
    r["vertices"] = Json(static_cast<long>(m.n_vertices()));
    r["triangles"] = Json(static_cast<long>(input_triangles));
    r["shells"] = Json(s.shell_count);
    r["flipped_shells"] = Json(static_cast<int>(s.flipped_shells.size()));
    Json names = Json::array();
    for (const auto& n : raw.patch_names) names.push_back(n);
    r["patches"] = names;
    r["reference_length"] = Json(ctx.reference_length);
    r["chord"] = Json(ctx.reference_length);  // its former name, for readers of older reports
    r["reference_length_given"] = Json(ref_.has_value());
    ctx.out() << "      " << input_triangles << " triangles, " << m.n_vertices() << " vertices, "
              << s.shell_count << " shell(s)\n";
    if (ctx.symmetry.active()) {
      ctx.out() << "      a half model on the symmetry plane " << ctx.symmetry.name()
                << (plane ? "" : " (found: every boundary edge lies on it)")
                << "; the layers are built on it mirrored whole (" << m.n_faces()
                << " triangles), the mesh is the half\n";
      Json& y = r["symmetry"];
      y["plane"] = ctx.symmetry.name();
      y["found"] = Json(!plane.has_value());
      y["mirrored_triangles"] = Json(static_cast<long>(m.n_faces()));
    }
    print_reference(ctx, hi - lo);
  }

 private:
  // The symmetry plane given, or that of the patches typed symmetry (their faces dropped).
  std::optional<SymmetryPlane> typed_plane(RawSurface& raw, double tol) const {
    if (patch_types_.empty()) return plane_;
    const std::optional<SymmetryPlane> P = drop_symmetry_patches(raw, patch_types_, tol);
    if (!P) return plane_;
    if (plane_ && (plane_->axis != P->axis || std::abs(plane_->value - P->value) > tol))
      throw InputError(sym_where_, "symmetry " + plane_->name() +
                                       " is not the plane of the patches typed symmetry, " +
                                       P->name());
    return P;
  }

  // The reference length on a line of its own: a default one that is a wing's span rather than
  // its chord makes the first height and the farfield three times what the user may think.
  void print_reference(Context& ctx, const Vec3& extent) const {
    std::ostringstream o;
    o.precision(6);
    o << "      reference length " << ctx.reference_length;
    if (ref_)
      o << " (read_surface." << ref_key_ << ")";
    else
      o << " = the largest bounding-box extent (box " << extent.x() << " x " << extent.y() << " x "
        << extent.z() << "); set read_surface.reference_length to the body's own "
        << "(a wing's chord)";
    ctx.out() << o.str() << "\n";
  }

  // Every default length is a fraction or a multiple of the reference length (h1 1e-4, H 0.01,
  // farfield 20): one far from the wall's own size scales them past what the wall can resolve.
  void refuse_far_reference(double extent) const {
    if (!ref_ || (*ref_ <= 1e6 * extent && *ref_ >= 1e-6 * extent)) return;
    std::ostringstream e;
    e.precision(6);
    e << "read_surface." << ref_key_ << " = " << *ref_ << " is " << *ref_ / extent
      << " times the wall's largest extent, " << extent << ": give one within 1e-6 to 1e6 times it";
    throw InputError(ref_where_, e.str());
  }

  // How far from the symmetry plane a point may be and count as on it, relative to the bounding
  // box's diagonal: CAD exports in single precision put a plane's points 1e-7 off it.
  static constexpr double plane_tolerance = 1e-6;
  std::vector<std::string> inputs_;
  std::vector<PatchType> patch_types_;
  std::string where_, ref_key_, ref_where_, sym_where_;
  std::optional<SymmetryPlane> plane_;
  std::optional<double> ref_;  // given, else the largest bounding-box extent
  SurfaceCheckOptions opt_;
};

}  // namespace

PRISMESH_STAGE(ReadSurface, "read_surface",
               "read, weld and validate the wall (STL, OBJ, OFF, PLY): open, non-manifold, "
               "degenerate, self-intersecting or nested shells refused, inverted shells flipped");

}  // namespace prismesh
