// prismesh — OpenFOAM polyMesh writer.
#include "core/io/foam_file.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "core/errors.h"
#include "core/io/text_out.h"
#include "core/poly_faces.h"

namespace prismesh {
namespace {

void header(std::ostream& os, const char* cls, const char* object, const std::string& note = "") {
  os << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " << cls
     << ";\n";
  if (!note.empty()) os << "    note        \"" << note << "\";\n";
  os << "    location    \"constant/polyMesh\";\n    object      " << object << ";\n}\n\n";
}

void write_points(const VolumeMesh& m, std::ostream& os) {
  header(os, "vectorField", "points");
  TextOut out(os);
  out.put("%zu\n(\n", m.points.size());
  for (const auto& p : m.points) out.put("(%.17g %.17g %.17g)\n", p.x(), p.y(), p.z());
  out.put(")\n");
}

void write_faces(const std::vector<PolyFace>& faces, std::ostream& os) {
  header(os, "faceList", "faces");
  TextOut out(os);
  out.put("%zu\n(\n", faces.size());
  for (const PolyFace& f : faces)
    if (f.cycle[3] < 0)
      out.put("3(%d %d %d)\n", f.cycle[0], f.cycle[1], f.cycle[2]);
    else
      out.put("4(%d %d %d %d)\n", f.cycle[0], f.cycle[1], f.cycle[2], f.cycle[3]);
  out.put(")\n");
}

void write_labels(const std::vector<PolyFace>& faces, bool owners, size_t count,
                  const std::string& note, std::ostream& os) {
  header(os, "labelList", owners ? "owner" : "neighbour", note);
  TextOut out(os);
  out.put("%zu\n(\n", count);
  for (size_t i = 0; i < count; ++i) out.put("%d\n", owners ? faces[i].owner : faces[i].neighbour);
  out.put(")\n");
}

void write_boundary(const VolumeMesh& m, const std::vector<PolyFace>& faces, size_t internal,
                    std::ostream& os) {
  header(os, "polyBoundaryMesh", "boundary");
  std::vector<size_t> count(m.tags.size(), 0);
  for (size_t i = internal; i < faces.size(); ++i) ++count[faces[i].patch];
  os << m.tags.size() << "\n(\n";
  size_t start = internal;
  for (size_t k = 0; k < m.tags.size(); ++k) {
    const bool wall = m.tags[k].kind == BoundaryKind::wall;
    std::string name = m.tags[k].name;
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
    // A symmetry plane is OpenFOAM's symmetryPlane, which checkMesh requires to be planar.
    const char* type = wall                                 ? "wall"
                       : symmetry_axis(m.tags[k].kind) >= 0 ? "symmetryPlane"
                                                            : "patch";
    os << "    " << name << "\n    {\n        type            " << type << ";\n";
    if (wall) os << "        inGroups        List<word> 1(wall);\n";
    os << "        nFaces          " << count[k] << ";\n        startFace       " << start
       << ";\n    }\n";
    start += count[k];
  }
  os << ")\n";
}

}  // namespace

namespace {

std::string without_trailing_slashes(std::string p) {
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p;
}

}  // namespace

bool is_polymesh(const std::string& path) {
  const std::string p = without_trailing_slashes(path);
  const size_t slash = p.rfind('/');
  return p.substr(slash == std::string::npos ? 0 : slash + 1) == "polyMesh";
}

std::vector<std::string> polymesh_files(const std::string& path) {
  const std::string dir = without_trailing_slashes(path);
  std::vector<std::string> out;
  for (const char* f : {"points", "faces", "owner", "neighbour", "boundary"})
    out.push_back(dir + "/" + f);
  return out;
}

void write_polymesh(const VolumeMesh& m, const std::string& path, StagedFiles& files) {
  const std::vector<PolyFace> faces = poly_faces(m);
  const size_t internal = internal_faces(faces);
  char note[160];
  std::snprintf(note, sizeof note, "nPoints:%zu  nCells:%zu  nFaces:%zu  nInternalFaces:%zu",
                m.points.size(), m.cell_count(), faces.size(), internal);
  const std::vector<std::string> f = polymesh_files(path);
  write_points(m, files.add(f[0]).stream());
  write_faces(faces, files.add(f[1]).stream());
  write_labels(faces, true, faces.size(), note, files.add(f[2]).stream());
  write_labels(faces, false, internal, note, files.add(f[3]).stream());
  write_boundary(m, faces, internal, files.add(f[4]).stream());
}

}  // namespace prismesh
