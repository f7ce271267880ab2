// prismesh — CGNS writer.
#include "core/io/cgns_file.h"

#include <cgnslib.h>

#include <vector>

#include "core/errors.h"

namespace prismesh {
namespace {

// Every CGNS call is checked: its message names the file.
void ok(int status, const std::string& path) {
  if (status != CG_OK) throw Error(path + ": CGNS: " + cg_get_error());
}

std::string cgns_name(const std::string& name, const std::string& suffix = "") {
  const size_t room = 32 - suffix.size();
  return (name.empty() ? "patch" : name.substr(0, room)) + suffix;
}

class CgnsOut {
 public:
  CgnsOut(const std::string& file, const std::string& path) : path_(path) {
    ok(cg_set_file_type(CG_FILE_HDF5), path_);
    ok(cg_open(file.c_str(), CG_MODE_WRITE, &fn_), path_);
  }
  ~CgnsOut() {
    if (fn_ >= 0) cg_close(fn_);
  }
  void close() {
    const int fn = fn_;
    fn_ = -1;
    ok(cg_close(fn), path_);
  }

  void zone(const VolumeMesh& m) {
    ok(cg_base_write(fn_, "prismesh", 3, 3, &base_), path_);
    cgsize_t size[3] = {static_cast<cgsize_t>(m.points.size()),
                        static_cast<cgsize_t>(m.cell_count()), 0};
    ok(cg_zone_write(fn_, base_, "fluid", size, CGNS_ENUMV(Unstructured), &zone_), path_);
    std::vector<double> x(m.points.size());
    const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    for (int d = 0; d < 3; ++d) {
      for (size_t i = 0; i < m.points.size(); ++i) x[i] = m.points[i][d];
      int c = 0;
      ok(cg_coord_write(fn_, base_, zone_, CGNS_ENUMV(RealDouble), names[d], x.data(), &c), path_);
    }
    // Lengths in the surface's units, which the mesh does not know: normalized by an unknown
    // dimensional value, with the exponents of a length.
    ok(cg_goto(fn_, base_, "Zone_t", zone_, "GridCoordinates", 0, "end"), path_);
    ok(cg_dataclass_write(CGNS_ENUMV(NormalizedByUnknownDimensional)), path_);
    const float length[5] = {0, 1, 0, 0, 0};  // mass, length, time, temperature, angle
    for (int d = 1; d <= 3; ++d) {
      ok(cg_goto(fn_, base_, "Zone_t", zone_, "GridCoordinates", 0, "DataArray_t", d, "end"),
         path_);
      ok(cg_exponents_write(CGNS_ENUMV(RealSingle), length), path_);
    }
  }

  // Elements [next, next + count) of one type from `nodes` (count x per ids, 0-based); returns
  // the range written.
  std::pair<cgsize_t, cgsize_t> section(const std::string& name, CGNS_ENUMT(ElementType_t) type,
                                        const int* nodes, size_t count, int per) {
    if (count == 0) return {next_, next_ - 1};
    std::vector<cgsize_t> conn(count * per);
    for (size_t i = 0; i < conn.size(); ++i) conn[i] = nodes[i] + 1;
    const cgsize_t first = next_, last = next_ + static_cast<cgsize_t>(count) - 1;
    int s = 0;
    ok(cg_section_write(fn_, base_, zone_, name.c_str(), type, first, last, 0, conn.data(), &s),
       path_);
    next_ = last + 1;
    return {first, last};
  }

  void boco(const std::string& name, BoundaryKind kind, cgsize_t first, cgsize_t last) {
    if (last < first) return;
    const cgsize_t range[2] = {first, last};
    const CGNS_ENUMT(BCType_t) type = kind == BoundaryKind::farfield ? CGNS_ENUMV(BCFarfield)
                                      : kind == BoundaryKind::inlet  ? CGNS_ENUMV(BCInflow)
                                      : kind == BoundaryKind::outlet ? CGNS_ENUMV(BCOutflow)
                                      : symmetry_axis(kind) >= 0     ? CGNS_ENUMV(BCSymmetryPlane)
                                                                     : CGNS_ENUMV(BCWall);
    int bc = 0;
    ok(cg_boco_write(fn_, base_, zone_, name.c_str(), type, CGNS_ENUMV(PointRange), 2, range, &bc),
       path_);
    ok(cg_boco_gridlocation_write(fn_, base_, zone_, bc, CGNS_ENUMV(FaceCenter)), path_);
  }

 private:
  std::string path_;
  int fn_ = -1, base_ = 0, zone_ = 0;
  cgsize_t next_ = 1;
};

// One patch's boundary faces, flattened, wound as the mesh has them (into the fluid, as in the
// UGRID output; CGNS states no orientation, and readers such as cgns_to_aflr3 orient them from
// the cells).
std::vector<int> patch_faces(const VolumeMesh& m, int tag, bool quads) {
  std::vector<int> out;
  if (quads) {
    for (size_t i = 0; i < m.quads.size(); ++i)
      if (m.quad_tags[i] == tag) out.insert(out.end(), m.quads[i].begin(), m.quads[i].end());
  } else {
    for (size_t i = 0; i < m.tris.size(); ++i)
      if (m.tri_tags[i] == tag) out.insert(out.end(), m.tris[i].begin(), m.tris[i].end());
  }
  return out;
}

}  // namespace

void write_cgns(const VolumeMesh& m, const std::string& path, StagedFiles& files) {
  AtomicFile& f = files.add(path);
  f.close();  // the library writes the temporary itself
  CgnsOut out(f.temporary(), path);
  out.zone(m);
  out.section("Tetrahedra", CGNS_ENUMV(TETRA_4), m.tets.empty() ? nullptr : m.tets[0].data(),
              m.tets.size(), 4);
  out.section("Pyramids", CGNS_ENUMV(PYRA_5), m.pyramids.empty() ? nullptr : m.pyramids[0].data(),
              m.pyramids.size(), 5);
  out.section("Prisms", CGNS_ENUMV(PENTA_6), m.prisms.empty() ? nullptr : m.prisms[0].data(),
              m.prisms.size(), 6);
  out.section("Hexahedra", CGNS_ENUMV(HEXA_8), m.hexes.empty() ? nullptr : m.hexes[0].data(),
              m.hexes.size(), 8);
  for (const auto& tag : m.tags) {
    const std::vector<int> tris = patch_faces(m, tag.id, false),
                           quads = patch_faces(m, tag.id, true);
    const auto t = out.section(cgns_name(tag.name, " tris"), CGNS_ENUMV(TRI_3), tris.data(),
                               tris.size() / 3, 3);
    const auto q = out.section(cgns_name(tag.name, " quads"), CGNS_ENUMV(QUAD_4), quads.data(),
                               quads.size() / 4, 4);
    const cgsize_t first = tris.empty() ? q.first : t.first;
    const cgsize_t last = quads.empty() ? t.second : q.second;
    out.boco(cgns_name(tag.name), tag.kind, first, last);
  }
  out.close();
}

}  // namespace prismesh
