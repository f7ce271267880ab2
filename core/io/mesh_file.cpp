// prismesh — volume mesh writers and readers.
#include "core/io/mesh_file.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"

namespace prismesh {
namespace {

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

// AFLR3 pyramid (base u0,u1,u4,u3, apex u2) <-> Gmsh (base 0..3, apex 4); an involution.
std::array<int, 5> ugrid_pyramid(const std::array<int, 5>& c) {
  return {c[0], c[3], c[4], c[1], c[2]};
}

std::string mapbc_path(const std::string& path) {
  std::string base = path.substr(0, path.size() - std::string(".ugrid").size());
  for (const char* s : {".lb8", ".b8"})
    if (ends_with(base, s)) base = base.substr(0, base.size() - std::strlen(s));
  return base + ".mapbc";
}

// Buffered binary writer with optional byte swapping.
class BinOut {
 public:
  BinOut(std::ofstream& os, bool big) : os_(os), swap_(big), buf_(new unsigned char[size]) {}
  ~BinOut() { flush(); }
  template <class T>
  void put(T v) {
    if (n_ + sizeof(T) > size) flush();
    unsigned char* b = buf_.get() + n_;
    std::memcpy(b, &v, sizeof(T));
    if (swap_) std::reverse(b, b + sizeof(T));
    n_ += sizeof(T);
  }
  void flush() {
    os_.write(reinterpret_cast<const char*>(buf_.get()), static_cast<std::streamsize>(n_));
    n_ = 0;
  }

 private:
  static constexpr size_t size = 1 << 20;
  std::ofstream& os_;
  bool swap_;
  std::unique_ptr<unsigned char[]> buf_;
  size_t n_ = 0;
};

void write_mapbc(const VolumeMesh& m, const std::string& path, StagedFiles& files) {
  AtomicFile& f = files.add(path);
  auto& os = f.stream();
  os << m.tags.size() << "\n";
  for (const auto& t : m.tags)  // AFLR3/FUN3D codes: 4000 viscous wall, 5000 farfield
    os << t.id << " " << (t.kind == BoundaryKind::wall ? 4000 : 5000) << " " << t.name << "\n";
}

void write_ugrid(const VolumeMesh& m, const std::string& path, MeshFormat fmt, StagedFiles& files) {
  AtomicFile& f = files.add(path);
  auto& os = f.stream();
  if (fmt == MeshFormat::ugrid_ascii) {
    char buf[128];
    os << m.points.size() << " " << m.tris.size() << " " << m.quads.size() << " " << m.tets.size()
       << " " << m.pyramids.size() << " " << m.prisms.size() << " " << m.hexes.size() << "\n";
    for (const auto& p : m.points) {
      std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      os << buf;
    }
    auto row = [&](const int* v, int n) {
      for (int k = 0; k < n; ++k) os << v[k] + 1 << (k + 1 < n ? ' ' : '\n');
    };
    for (const auto& t : m.tris) row(t.data(), 3);
    for (const auto& q : m.quads) row(q.data(), 4);
    for (int t : m.tri_tags) os << t << "\n";
    for (int t : m.quad_tags) os << t << "\n";
    for (const auto& c : m.tets) row(c.data(), 4);
    for (const auto& c : m.pyramids) row(ugrid_pyramid(c).data(), 5);
    for (const auto& c : m.prisms) row(c.data(), 6);
    for (const auto& c : m.hexes) row(c.data(), 8);
  } else {
    BinOut b(os, fmt == MeshFormat::ugrid_b8);
    for (size_t n : {m.points.size(), m.tris.size(), m.quads.size(), m.tets.size(),
                     m.pyramids.size(), m.prisms.size(), m.hexes.size()})
      b.put(static_cast<std::int32_t>(n));
    for (const auto& p : m.points)
      for (int d = 0; d < 3; ++d) b.put(p[d]);
    auto row = [&](const int* v, int n) {
      for (int k = 0; k < n; ++k) b.put(static_cast<std::int32_t>(v[k] + 1));
    };
    for (const auto& t : m.tris) row(t.data(), 3);
    for (const auto& q : m.quads) row(q.data(), 4);
    for (int t : m.tri_tags) b.put(static_cast<std::int32_t>(t));
    for (int t : m.quad_tags) b.put(static_cast<std::int32_t>(t));
    for (const auto& c : m.tets) row(c.data(), 4);
    for (const auto& c : m.pyramids) row(ugrid_pyramid(c).data(), 5);
    for (const auto& c : m.prisms) row(c.data(), 6);
    for (const auto& c : m.hexes) row(c.data(), 8);
    b.flush();
  }
  write_mapbc(m, mapbc_path(path), files);
}

void write_msh(const VolumeMesh& m, const std::string& path, StagedFiles& files) {
  AtomicFile& f = files.add(path);
  auto& os = f.stream();
  const int volume_tag = m.tags.empty() ? 1 : m.tags.back().id + 1;
  os << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n" << m.tags.size() + 1 << "\n";
  for (const auto& t : m.tags) os << "2 " << t.id << " \"" << t.name << "\"\n";
  os << "3 " << volume_tag << " \"fluid\"\n$EndPhysicalNames\n$Nodes\n" << m.points.size() << "\n";
  char buf[128];
  for (size_t i = 0; i < m.points.size(); ++i) {
    const auto& p = m.points[i];
    std::snprintf(buf, sizeof buf, "%zu %.17g %.17g %.17g\n", i + 1, p.x(), p.y(), p.z());
    os << buf;
  }
  os << "$EndNodes\n$Elements\n" << m.tris.size() + m.quads.size() + m.cell_count() << "\n";
  size_t id = 0;
  auto elem = [&](int type, int tag, const int* v, int n) {
    os << ++id << " " << type << " 2 " << tag << " " << tag;
    for (int k = 0; k < n; ++k) os << " " << v[k] + 1;
    os << "\n";
  };
  for (size_t i = 0; i < m.tris.size(); ++i) elem(2, m.tri_tags[i], m.tris[i].data(), 3);
  for (size_t i = 0; i < m.quads.size(); ++i) elem(3, m.quad_tags[i], m.quads[i].data(), 4);
  for (const auto& c : m.tets) elem(4, volume_tag, c.data(), 4);
  for (const auto& c : m.pyramids) elem(7, volume_tag, c.data(), 5);
  for (const auto& c : m.prisms) elem(6, volume_tag, c.data(), 6);
  for (const auto& c : m.hexes) elem(5, volume_tag, c.data(), 8);
  os << "$EndElements\n";
}

void write_vtu(const VolumeMesh& m, const std::string& path, StagedFiles& files) {
  AtomicFile& f = files.add(path);
  auto& os = f.stream();
  const size_t nc = m.cell_count();
  size_t nconn =
      4 * m.tets.size() + 5 * m.pyramids.size() + 6 * m.prisms.size() + 8 * m.hexes.size();
  struct Array {
    const char* type;
    const char* name;
    int comps;
    size_t bytes;
  };
  std::vector<Array> arrays = {{"Float64", "Points", 3, 24 * m.points.size()},
                               {"Int64", "connectivity", 1, 8 * nconn},
                               {"Int64", "offsets", 1, 8 * nc},
                               {"UInt8", "types", 1, nc},
                               {"Int32", "element_type", 1, 4 * nc},
                               {"Int32", "layer", 1, 4 * nc},
                               {"Int32", "kind", 1, 4 * nc},
                               {"Int32", "node_class", 1, 4 * nc}};
  std::vector<size_t> offset(arrays.size());
  size_t o = 0;
  for (size_t i = 0; i < arrays.size(); ++i) {
    offset[i] = o;
    o += 8 + arrays[i].bytes;
  }
  auto da = [&](size_t i) {
    os << "<DataArray type=\"" << arrays[i].type << "\" Name=\"" << arrays[i].name
       << "\" NumberOfComponents=\"" << arrays[i].comps << "\" format=\"appended\" offset=\""
       << offset[i] << "\"/>\n";
  };
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece "
        "NumberOfPoints=\""
     << m.points.size() << "\" NumberOfCells=\"" << nc << "\">\n<Points>\n";
  da(0);
  os << "</Points>\n<Cells>\n";
  da(1);
  da(2);
  da(3);
  os << "</Cells>\n<CellData Scalars=\"kind\">\n";
  da(4);
  da(5);
  da(6);
  da(7);
  os << "</CellData>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  BinOut b(os, false);
  b.put(static_cast<std::uint64_t>(arrays[0].bytes));
  for (const auto& p : m.points)
    for (int d = 0; d < 3; ++d) b.put(p[d]);
  b.put(static_cast<std::uint64_t>(arrays[1].bytes));
  static const int vtk_type[] = {10, 14, 13, 12};
  for (int t = 0; t < cell_type_count; ++t) {
    CellType ct = static_cast<CellType>(t);
    for (size_t i = 0; i < m.count(ct); ++i) {
      const int* v = m.cell(ct, i);
      if (ct == CellType::prism) {  // VTK wedge: (0,1,2) normal points away from (3,4,5)
        for (int k : {0, 2, 1, 3, 5, 4}) b.put(static_cast<std::int64_t>(v[k]));
      } else {
        for (int k = 0; k < cell_nodes(ct); ++k) b.put(static_cast<std::int64_t>(v[k]));
      }
    }
  }
  b.put(static_cast<std::uint64_t>(arrays[2].bytes));
  std::int64_t off = 0;
  for (int t = 0; t < cell_type_count; ++t)
    for (size_t i = 0; i < m.count(static_cast<CellType>(t)); ++i)
      b.put(off += cell_nodes(static_cast<CellType>(t)));
  b.put(static_cast<std::uint64_t>(arrays[3].bytes));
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
  os << "\n</AppendedData>\n</VTKFile>\n";
}

// Whitespace-separated text scanner.
class Scanner {
 public:
  Scanner(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw InputError(path, "cannot open mesh file");
  }
  long integer() {
    long v;
    if (!(in_ >> v)) throw InputError(path_, "mesh file ends early or is malformed");
    return v;
  }
  double real() {
    double v;
    if (!(in_ >> v)) throw InputError(path_, "mesh file ends early or is malformed");
    return v;
  }
  std::string word() {
    std::string s;
    if (!(in_ >> s)) throw InputError(path_, "mesh file ends early");
    return s;
  }
  std::istream& stream() { return in_; }

 private:
  std::string path_;
  std::ifstream in_;
};

void read_mapbc(VolumeMesh& m, const std::string& path) {
  std::ifstream in(path);
  if (!in) return;
  long n = 0;
  in >> n;
  for (long i = 0; i < n; ++i) {
    BoundaryTag t;
    int bc = 0;
    if (!(in >> t.id >> bc)) throw InputError(path, "malformed mapbc");
    std::getline(in, t.name);
    t.name.erase(0, t.name.find_first_not_of(" \t"));
    t.kind = bc == 5000 ? BoundaryKind::farfield : BoundaryKind::wall;
    m.tags.push_back(t);
  }
}

VolumeMesh read_ugrid(const std::string& path, MeshFormat fmt) {
  VolumeMesh m;
  long h[7];
  auto fill_cells = [&](auto next_int) {
    auto check = [&](long v) {
      if (v < 1 || v > h[0])
        throw InputError(path, "node index " + std::to_string(v) + " out of range");
      return static_cast<int>(v - 1);
    };
    m.tris.resize(h[1]);
    for (auto& t : m.tris)
      for (int& v : t) v = check(next_int());
    m.quads.resize(h[2]);
    for (auto& t : m.quads)
      for (int& v : t) v = check(next_int());
    m.tri_tags.resize(h[1]);
    for (int& t : m.tri_tags) t = static_cast<int>(next_int());
    m.quad_tags.resize(h[2]);
    for (int& t : m.quad_tags) t = static_cast<int>(next_int());
    m.tets.resize(h[3]);
    for (auto& t : m.tets)
      for (int& v : t) v = check(next_int());
    m.pyramids.resize(h[4]);
    for (auto& t : m.pyramids) {
      for (int& v : t) v = check(next_int());
      t = ugrid_pyramid(t);
    }
    m.prisms.resize(h[5]);
    for (auto& t : m.prisms)
      for (int& v : t) v = check(next_int());
    m.hexes.resize(h[6]);
    for (auto& t : m.hexes)
      for (int& v : t) v = check(next_int());
  };
  if (fmt == MeshFormat::ugrid_ascii) {
    Scanner s(path);
    for (long& x : h) x = s.integer();
    for (long x : h)
      if (x < 0) throw InputError(path, "negative count in UGRID header");
    m.points.resize(h[0]);
    for (auto& p : m.points)
      for (int d = 0; d < 3; ++d) p[d] = s.real();
    fill_cells([&] { return s.integer(); });
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open mesh file");
    const bool big = fmt == MeshFormat::ugrid_b8;
    auto get = [&](auto& v) {
      unsigned char b[sizeof(v)];
      if (!in.read(reinterpret_cast<char*>(b), sizeof(v)))
        throw InputError(path, "UGRID file ends early");
      if (big) std::reverse(b, b + sizeof(v));
      std::memcpy(&v, b, sizeof(v));
    };
    for (long& x : h) {
      std::int32_t v;
      get(v);
      if (v < 0) throw InputError(path, "negative count in UGRID header");
      x = v;
    }
    m.points.resize(h[0]);
    for (auto& p : m.points)
      for (int d = 0; d < 3; ++d) get(p[d]);
    fill_cells([&] {
      std::int32_t v;
      get(v);
      return static_cast<long>(v);
    });
  }
  read_mapbc(m, mapbc_path(path));
  return m;
}

VolumeMesh read_msh(const std::string& path) {
  VolumeMesh m;
  Scanner s(path);
  std::vector<std::pair<int, std::string>> names;
  std::vector<long> ids;
  std::string tok;
  while (s.stream() >> tok) {
    if (tok == "$MeshFormat") {
      std::string version = s.word();
      if (version.compare(0, 2, "2.") != 0 || s.integer() != 0)
        throw InputError(path, "only ASCII MSH 2.2 is read");
      s.integer();
    } else if (tok == "$PhysicalNames") {
      long n = s.integer();
      for (long i = 0; i < n; ++i) {
        long dim = s.integer(), id = s.integer();
        std::string nm;
        std::getline(s.stream(), nm);
        nm.erase(0, nm.find_first_not_of(" \t\""));
        nm.erase(nm.find_last_not_of(" \t\"\r") + 1);
        if (dim == 2) names.push_back({static_cast<int>(id), nm});
      }
    } else if (tok == "$Nodes") {
      long n = s.integer();
      m.points.resize(n);
      ids.resize(n);
      for (long i = 0; i < n; ++i) {
        ids[i] = s.integer();
        for (int d = 0; d < 3; ++d) m.points[i][d] = s.real();
      }
    } else if (tok == "$Elements") {
      long n = s.integer();
      std::vector<long> order(ids.size());
      for (size_t i = 0; i < ids.size(); ++i) order[i] = static_cast<long>(i);
      std::sort(order.begin(), order.end(), [&](long a, long b) { return ids[a] < ids[b]; });
      auto node = [&](long id) {
        auto it = std::lower_bound(order.begin(), order.end(), id,
                                   [&](long a, long v) { return ids[a] < v; });
        if (it == order.end() || ids[*it] != id)
          throw InputError(path, "element references unknown node " + std::to_string(id));
        return static_cast<int>(*it);
      };
      for (long i = 0; i < n; ++i) {
        s.integer();
        int type = static_cast<int>(s.integer());
        int ntags = static_cast<int>(s.integer());
        int phys = 0;
        for (int k = 0; k < ntags; ++k) {
          long t = s.integer();
          if (k == 0) phys = static_cast<int>(t);
        }
        int v[8];
        auto read_nodes = [&](int k) {
          for (int j = 0; j < k; ++j) v[j] = node(s.integer());
        };
        switch (type) {
          case 2:
            read_nodes(3);
            m.tris.push_back({v[0], v[1], v[2]});
            m.tri_tags.push_back(phys);
            break;
          case 3:
            read_nodes(4);
            m.quads.push_back({v[0], v[1], v[2], v[3]});
            m.quad_tags.push_back(phys);
            break;
          case 4:
            read_nodes(4);
            m.add(CellType::tet, v, {});
            break;
          case 7:
            read_nodes(5);
            m.add(CellType::pyramid, v, {});
            break;
          case 6:
            read_nodes(6);
            m.add(CellType::prism, v, {});
            break;
          case 5:
            read_nodes(8);
            m.add(CellType::hex, v, {});
            break;
          case 15:
            read_nodes(1);
            break;
          case 1:
            read_nodes(2);
            break;
          default:
            throw InputError(path, "unsupported Gmsh element type " + std::to_string(type));
        }
      }
    }
  }
  for (const auto& [id, nm] : names)
    m.tags.push_back({id, nm, nm == "farfield" ? BoundaryKind::farfield : BoundaryKind::wall});
  return m;
}

}  // namespace

MeshFormat mesh_format(const std::string& path) {
  if (ends_with(path, ".lb8.ugrid")) return MeshFormat::ugrid_lb8;
  if (ends_with(path, ".b8.ugrid")) return MeshFormat::ugrid_b8;
  if (ends_with(path, ".ugrid")) return MeshFormat::ugrid_ascii;
  if (ends_with(path, ".msh")) return MeshFormat::msh;
  if (ends_with(path, ".vtu")) return MeshFormat::vtu;
  throw InputError(path, "unknown mesh format (use .ugrid, .lb8.ugrid, .b8.ugrid, .msh or .vtu)");
}

void write_mesh(const VolumeMesh& m, const std::string& path, StagedFiles& files) {
  MeshFormat f = mesh_format(path);
  switch (f) {
    case MeshFormat::ugrid_ascii:
    case MeshFormat::ugrid_lb8:
    case MeshFormat::ugrid_b8:
      write_ugrid(m, path, f, files);
      break;
    case MeshFormat::msh:
      write_msh(m, path, files);
      break;
    case MeshFormat::vtu:
      write_vtu(m, path, files);
      break;
  }
}

void write_mesh(const VolumeMesh& m, const std::string& path) {
  StagedFiles files;
  write_mesh(m, path, files);
  files.commit();
}

VolumeMesh read_mesh(const std::string& path) {
  MeshFormat f = mesh_format(path);
  if (f == MeshFormat::vtu)
    throw InputError(path, "reading .vtu is not supported; check .ugrid or .msh");
  if (f == MeshFormat::msh) return read_msh(path);
  return read_ugrid(path, f);
}

}  // namespace prismesh
