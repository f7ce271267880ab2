// prismesh — VTU writers.
#include "core/io/vtu_file.h"

#include <cstdint>
#include <vector>

#include "core/io/bin_out.h"

namespace prismesh {
namespace {

struct DataArray {
  const char* type;
  const char* name;
  int comps;
  size_t bytes;
};

// The XML of one piece, its arrays appended raw in the order given: Points, then connectivity,
// offsets and types, then the cell data; each array is preceded by its byte count (UInt64).
void header(std::ostream& os, size_t points, size_t cells, const std::vector<DataArray>& arrays,
            const char* scalars) {
  std::vector<size_t> offset(arrays.size());
  size_t o = 0;
  for (size_t i = 0; i < arrays.size(); ++i) offset[i] = o, o += 8 + arrays[i].bytes;
  auto da = [&](size_t i) {
    os << "<DataArray type=\"" << arrays[i].type << "\" Name=\"" << arrays[i].name
       << "\" NumberOfComponents=\"" << arrays[i].comps << "\" format=\"appended\" offset=\""
       << offset[i] << "\"/>\n";
  };
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece "
        "NumberOfPoints=\""
     << points << "\" NumberOfCells=\"" << cells << "\">\n<Points>\n";
  da(0);
  os << "</Points>\n<Cells>\n";
  da(1), da(2), da(3);
  os << "</Cells>\n<CellData Scalars=\"" << scalars << "\">\n";
  for (size_t i = 4; i < arrays.size(); ++i) da(i);
  os << "</CellData>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
}

void footer(std::ostream& os) { os << "\n</AppendedData>\n</VTKFile>\n"; }

std::vector<DataArray> arrays(size_t points, size_t cells, size_t corners,
                              std::vector<const char*> cell_data) {
  std::vector<DataArray> a = {{"Float64", "Points", 3, 24 * points},
                              {"Int64", "connectivity", 1, 8 * corners},
                              {"Int64", "offsets", 1, 8 * cells},
                              {"UInt8", "types", 1, cells}};
  for (const char* name : cell_data) a.push_back({"Int32", name, 1, 4 * cells});
  return a;
}

}  // namespace

std::string vtu_boundary_path(const std::string& path) {
  return path.substr(0, path.size() - 4) + "_boundary.vtu";
}

void write_vtu(const VolumeMesh& m, const std::string& path, StagedFiles& files) {
  AtomicFile& f = files.add(path);
  const size_t nc = m.cell_count();
  const size_t corners =
      4 * m.tets.size() + 5 * m.pyramids.size() + 6 * m.prisms.size() + 8 * m.hexes.size();
  const auto a =
      arrays(m.points.size(), nc, corners, {"element_type", "layer", "kind", "node_class"});
  header(f.stream(), m.points.size(), nc, a, "kind");
  BinOut b(f.stream(), false);
  b.put(static_cast<std::uint64_t>(a[0].bytes));
  for (const auto& p : m.points)
    for (int d = 0; d < 3; ++d) b.put(p[d]);
  b.put(static_cast<std::uint64_t>(a[1].bytes));
  static const int vtk_type[] = {10, 14, 13, 12};
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    for (size_t i = 0; i < m.count(ct); ++i) {
      const int* v = m.cell(ct, i);
      if (ct == CellType::prism) {  // VTK wedge: (0,1,2) normal points away from (3,4,5)
        for (int k : {0, 2, 1, 3, 5, 4}) b.put(static_cast<std::int64_t>(v[k]));
      } else {
        for (int k = 0; k < cell_nodes(ct); ++k) b.put(static_cast<std::int64_t>(v[k]));
      }
    }
  }
  b.put(static_cast<std::uint64_t>(a[2].bytes));
  std::int64_t off = 0;
  for (int t = 0; t < cell_type_count; ++t)
    for (size_t i = 0; i < m.count(static_cast<CellType>(t)); ++i)
      b.put(off += cell_nodes(static_cast<CellType>(t)));
  b.put(static_cast<std::uint64_t>(a[3].bytes));
  for (int t = 0; t < cell_type_count; ++t)
    for (size_t i = 0; i < m.count(static_cast<CellType>(t)); ++i)
      b.put(static_cast<std::uint8_t>(vtk_type[t]));
  auto per_cell = [&](auto value) {
    b.put(static_cast<std::uint64_t>(4 * nc));
    for (int t = 0; t < cell_type_count; ++t)
      for (size_t i = 0; i < m.count(static_cast<CellType>(t)); ++i)
        b.put(static_cast<std::int32_t>(value(t, i)));
  };
  auto inf = [&](int t, size_t i) -> CellInfo {
    return i < m.info[t].size() ? m.info[t][i] : CellInfo{};
  };
  per_cell([](int t, size_t) { return t; });
  per_cell([&](int t, size_t i) { return inf(t, i).layer; });
  per_cell([&](int t, size_t i) { return static_cast<int>(inf(t, i).kind); });
  per_cell([&](int t, size_t i) { return inf(t, i).node_class; });
  b.flush();
  footer(f.stream());
  write_vtu_boundary(m, vtu_boundary_path(path), files);
}

void write_vtu_boundary(const VolumeMesh& m, const std::string& path, StagedFiles& files) {
  AtomicFile& f = files.add(path);
  // The points the boundary uses, renumbered in order of first use.
  std::vector<int> local(m.points.size(), -1);
  std::vector<int> used;
  auto number = [&](int v) {
    if (local[v] < 0) local[v] = static_cast<int>(used.size()), used.push_back(v);
    return local[v];
  };
  for (const auto& t : m.tris)
    for (int v : t) number(v);
  for (const auto& q : m.quads)
    for (int v : q) number(v);
  const size_t nf = m.tris.size() + m.quads.size();
  const auto a =
      arrays(used.size(), nf, 3 * m.tris.size() + 4 * m.quads.size(), {"patch", "patch_kind"});
  header(f.stream(), used.size(), nf, a, "patch");
  BinOut b(f.stream(), false);
  b.put(static_cast<std::uint64_t>(a[0].bytes));
  for (int v : used)
    for (int d = 0; d < 3; ++d) b.put(m.points[v][d]);
  b.put(static_cast<std::uint64_t>(a[1].bytes));
  for (const auto& t : m.tris)
    for (int v : t) b.put(static_cast<std::int64_t>(local[v]));
  for (const auto& q : m.quads)
    for (int v : q) b.put(static_cast<std::int64_t>(local[v]));
  b.put(static_cast<std::uint64_t>(a[2].bytes));
  std::int64_t off = 0;
  for (size_t i = 0; i < m.tris.size(); ++i) b.put(off += 3);
  for (size_t i = 0; i < m.quads.size(); ++i) b.put(off += 4);
  b.put(static_cast<std::uint64_t>(a[3].bytes));
  for (size_t i = 0; i < m.tris.size(); ++i) b.put(static_cast<std::uint8_t>(5));
  for (size_t i = 0; i < m.quads.size(); ++i) b.put(static_cast<std::uint8_t>(9));
  auto kind_of = [&](int tag) {
    for (const auto& t : m.tags)
      if (t.id == tag) return static_cast<int>(t.kind);
    return -1;
  };
  b.put(static_cast<std::uint64_t>(4 * nf));
  for (int t : m.tri_tags) b.put(static_cast<std::int32_t>(t));
  for (int t : m.quad_tags) b.put(static_cast<std::int32_t>(t));
  b.put(static_cast<std::uint64_t>(4 * nf));
  for (int t : m.tri_tags) b.put(static_cast<std::int32_t>(kind_of(t)));
  for (int t : m.quad_tags) b.put(static_cast<std::int32_t>(kind_of(t)));
  b.flush();
  footer(f.stream());
}

}  // namespace prismesh
