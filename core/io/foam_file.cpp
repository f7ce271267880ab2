// prismesh — OpenFOAM polyMesh writer.
#include "core/io/foam_file.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "core/errors.h"
#include "core/poly_faces.h"

namespace prismesh {
namespace {

void header(std::ostream& os, const char* cls, const char* object, const std::string& note = "") {
  os << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " << cls
     << ";\n";
  if (!note.empty()) os << "    note        \"" << note << "\";\n";
  os << "    location    \"constant/polyMesh\";\n    object      " << object << ";\n}\n\n";
}

// Buffered formatted lines (millions of them).
class Out {
 public:
  explicit Out(std::ostream& os) : os_(os) {}
  ~Out() { os_.write(buf_.data(), static_cast<std::streamsize>(buf_.size())); }
  template <class... A>
  void put(const char* fmt, A... a) {
    char line[160];
    const int n = std::snprintf(line, sizeof line, fmt, a...);
    buf_.append(line, static_cast<size_t>(n));
    if (buf_.size() > (1 << 20))
      os_.write(buf_.data(), static_cast<std::streamsize>(buf_.size())), buf_.clear();
  }

 private:
  std::ostream& os_;
  std::string buf_;
};

void write_points(const VolumeMesh& m, std::ostream& os) {
  header(os, "vectorField", "points");
  Out out(os);
  out.put("%zu\n(\n", m.points.size());
  for (const auto& p : m.points) out.put("(%.17g %.17g %.17g)\n", p.x(), p.y(), p.z());
  out.put(")\n");
}

void write_faces(const std::vector<PolyFace>& faces, std::ostream& os) {
  header(os, "faceList", "faces");
  Out out(os);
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
  Out out(os);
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
    os << "    " << name << "\n    {\n        type            " << (wall ? "wall" : "patch")
       << ";\n";
    if (wall) os << "        inGroups        List<word> 1(wall);\n";
    os << "        nFaces          " << count[k] << ";\n        startFace       " << start
       << ";\n    }\n";
    start += count[k];
  }
  os << ")\n";
}

}  // namespace

bool is_polymesh(const std::string& path) {
  std::string p = path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  const size_t slash = p.rfind('/');
  return p.substr(slash == std::string::npos ? 0 : slash + 1) == "polyMesh";
}

std::vector<std::string> polymesh_files(const std::string& path) {
  std::string dir = path;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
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
