// prismesh — SU2 writer.
#include "core/io/su2_file.h"

#include <cctype>
#include <cstdio>
#include <vector>

#include "core/io/text_out.h"

namespace prismesh {
namespace {

constexpr int vtk_type[cell_type_count] = {10, 14, 13, 12};  // tet, pyramid, prism, hex

// A marker tag SU2 reads whole: whitespace and control characters become '_'.
std::string marker_tag(const std::string& name) {
  std::string s = name.empty() ? "patch" : name;
  for (char& c : s)
    if (std::isspace(static_cast<unsigned char>(c)) || std::iscntrl(static_cast<unsigned char>(c)))
      c = '_';
  return s;
}

void put_cells(const VolumeMesh& m, TextOut& out) {
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    for (size_t i = 0; i < m.count(ct); ++i) {
      const int* v = m.cell(ct, i);
      if (ct == CellType::prism)
        out.put("13 %d %d %d %d %d %d\n", v[0], v[2], v[1], v[3], v[5], v[4]);
      else if (ct == CellType::tet)
        out.put("10 %d %d %d %d\n", v[0], v[1], v[2], v[3]);
      else if (ct == CellType::pyramid)
        out.put("14 %d %d %d %d %d\n", v[0], v[1], v[2], v[3], v[4]);
      else
        out.put("%d %d %d %d %d %d %d %d %d\n", vtk_type[t], v[0], v[1], v[2], v[3], v[4], v[5],
                v[6], v[7]);
    }
  }
}

void put_markers(const VolumeMesh& m, TextOut& out) {
  out.put("NMARK= %zu\n", m.tags.size());
  for (const auto& tag : m.tags) {
    size_t n = 0;
    for (int t : m.tri_tags) n += t == tag.id;
    for (int t : m.quad_tags) n += t == tag.id;
    out.put("MARKER_TAG= %s\nMARKER_ELEMS= %zu\n", marker_tag(tag.name).c_str(), n);
    for (size_t i = 0; i < m.tris.size(); ++i)
      if (m.tri_tags[i] == tag.id)
        out.put("5 %d %d %d\n", m.tris[i][0], m.tris[i][1], m.tris[i][2]);
    for (size_t i = 0; i < m.quads.size(); ++i)
      if (m.quad_tags[i] == tag.id) {
        const auto& q = m.quads[i];
        out.put("9 %d %d %d %d\n", q[0], q[1], q[2], q[3]);
      }
  }
}

}  // namespace

void write_su2(const VolumeMesh& m, const std::string& path, StagedFiles& files) {
  AtomicFile& f = files.add(path);
  TextOut out(f.stream());
  out.put("%% prismesh: %zu cells (tet %zu, pyramid %zu, prism %zu, hex %zu)\n", m.cell_count(),
          m.tets.size(), m.pyramids.size(), m.prisms.size(), m.hexes.size());
  out.put("NDIME= 3\nNELEM= %zu\n", m.cell_count());
  put_cells(m, out);
  out.put("NPOIN= %zu\n", m.points.size());
  for (const auto& p : m.points) out.put("%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  put_markers(m, out);
}

}  // namespace prismesh
