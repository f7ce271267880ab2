// prismesh — OpenFOAM polyMesh writer.
#include "core/io/foam_file.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "core/errors.h"
#include "core/face_index.h"
#include "core/parallel.h"

namespace prismesh {
namespace {

struct PolyFace {
  std::array<int, 4> cycle;  // wound out of the owner
  int owner, neighbour;      // neighbour -1 on the boundary
  int patch;                 // index into m.tags on the boundary, else -1
};

// Every face once, from the face index's groups: two cells make an internal face, a cell and a
// listed boundary face a boundary face of that face's patch.
std::vector<PolyFace> poly_faces(const VolumeMesh& m) {
  std::map<int, int> patch_of_tag;
  for (size_t k = 0; k < m.tags.size(); ++k) patch_of_tag[m.tags[k].id] = static_cast<int>(k);
  const FaceIndex index(m, true);
  const std::vector<size_t> ranges = index.bucket_ranges(1 << 16);
  std::vector<std::vector<PolyFace>> parts(ranges.size() - 1);
  std::vector<std::string> fault(parts.size());
  parallel_for(parts.size(), [&](size_t c) {
    index.for_each_group(
        [&](const FaceRec* f, int n) {
          if (!fault[c].empty()) return;
          if (n == 2 && f[0].owner >= 0 && f[1].owner >= 0) {
            const int a = static_cast<int>(f[0].owner), b = static_cast<int>(f[1].owner);
            parts[c].push_back(
                {a < b ? f[0].cycle : f[1].cycle, std::min(a, b), std::max(a, b), -1});
          } else if (n == 2 && f[0].owner >= 0 && f[1].owner < 0) {
            const long listed = -f[1].owner - 1;
            const size_t nt = m.tris.size();
            const int tag =
                listed < static_cast<long>(nt) ? m.tri_tags[listed] : m.quad_tags[listed - nt];
            const auto it = patch_of_tag.find(tag);
            if (it == patch_of_tag.end())
              fault[c] = "a boundary face has tag " + std::to_string(tag) + ", no patch's";
            else
              parts[c].push_back({f[0].cycle, static_cast<int>(f[0].owner), -1, it->second});
          } else {
            fault[c] = "a face is used " + std::to_string(n) +
                       " times, not by two cells or a "
                       "cell and a boundary face";
          }
        },
        ranges[c], ranges[c + 1]);
  });
  for (const auto& f : fault)
    if (!f.empty()) throw GeometryError("polyMesh: " + f);
  std::vector<PolyFace> faces;
  for (const auto& p : parts) faces.insert(faces.end(), p.begin(), p.end());
  // Internal faces in upper triangular order, then the boundary by patch; ties by the vertices,
  // so the order never depends on the index's.
  std::sort(faces.begin(), faces.end(), [](const PolyFace& x, const PolyFace& y) {
    const bool xb = x.neighbour < 0, yb = y.neighbour < 0;
    if (xb != yb) return yb;
    if (xb && x.patch != y.patch) return x.patch < y.patch;
    if (x.owner != y.owner) return x.owner < y.owner;
    if (x.neighbour != y.neighbour) return x.neighbour < y.neighbour;
    return x.cycle < y.cycle;
  });
  return faces;
}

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
  const size_t internal = static_cast<size_t>(
      std::find_if(faces.begin(), faces.end(), [](const PolyFace& f) { return f.neighbour < 0; }) -
      faces.begin());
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
