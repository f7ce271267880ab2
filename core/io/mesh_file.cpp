// prismesh — volume mesh writers and readers.
#include "core/io/mesh_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <set>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/bin_out.h"
#include "core/io/cgns_file.h"
#include "core/io/foam_file.h"
#include "core/io/input_file.h"
#include "core/io/su2_file.h"
#include "core/io/vtu_file.h"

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

void write_mapbc(const VolumeMesh& m, const std::string& path, StagedFiles& files) {
  AtomicFile& f = files.add(path);
  auto& os = f.stream();
  os << m.tags.size() << "\n";
  for (const auto& t : m.tags) os << t.id << " " << mapbc_code(t.kind) << " " << t.name << "\n";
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

// A mesh file from a pipe is read whole, up to this.
constexpr size_t pipe_cap = size_t{4} << 30;
constexpr long long max_id = std::numeric_limits<int>::max();

// The .mapbc beside a UGRID file: a count, then "tag code name" per line.
void read_mapbc(VolumeMesh& m, const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return;  // optional: then every tag is a wall
  const std::string data = read_input_file(path, "mapbc file", size_t{1} << 26);
  TextScan s(path, data);
  const long long n = s.integer("mapbc tag count", 0, max_id);
  check_count_fits(s.where(), "mapbc tag", n, 2, s.remaining());
  std::set<int> ids;
  for (long long i = 0; i < n; ++i) {
    BoundaryTag t;
    t.id = static_cast<int>(s.integer("mapbc tag id", -max_id, max_id));
    const long long bc = s.integer("mapbc boundary code", 0, max_id);
    if (!ids.insert(t.id).second) s.fail("duplicate mapbc tag id " + std::to_string(t.id));
    const std::string_view name = s.rest_of_line();
    t.name = std::string(name.substr(std::min(name.size(), name.find_first_not_of(" \t"))));
    t.kind = kind_of_mapbc(bc);
    m.tags.push_back(t);
  }
}

// The numbers of a UGRID file, text or binary, each error naming its line or byte.
class UgridNumbers {
 public:
  UgridNumbers(const std::string& path, const std::string& data, MeshFormat fmt)
      : ascii_(fmt == MeshFormat::ugrid_ascii),
        text_(path, data),
        bytes_(path, data, 0, fmt == MeshFormat::ugrid_b8) {}
  long long integer(const char* what) {
    if (ascii_) return text_.integer(what, -max_id - 1, max_id);
    if (bytes_.remaining() < 4) bytes_.fail(std::string("file ends early: expected ") + what);
    return bytes_.get<std::int32_t>("");
  }
  double real(const char* what) {
    if (ascii_) return text_.real(what);
    if (bytes_.remaining() < 8) bytes_.fail(std::string("file ends early: expected ") + what);
    return bytes_.get<double>("");
  }
  [[noreturn]] void fail(const std::string& what) const {
    if (ascii_) text_.fail(what);
    bytes_.fail(what);
  }
  std::string where() const { return ascii_ ? text_.where() : bytes_.where(); }
  size_t remaining() const { return ascii_ ? text_.remaining() : bytes_.remaining(); }
  bool ascii() const { return ascii_; }

 private:
  bool ascii_;
  TextScan text_;
  ByteScan bytes_;
};

VolumeMesh read_ugrid(const std::string& path, MeshFormat fmt) {
  const std::string data = read_input_file(path, "mesh file", pipe_cap);
  UgridNumbers in(path, data, fmt);
  static const char* count_names[7] = {
      "node", "boundary triangle", "boundary quad", "tet", "pyramid", "prism", "hex"};
  long long h[7];
  for (int k = 0; k < 7; ++k) {
    h[k] = in.integer("UGRID header count");
    if (h[k] < 0)
      in.fail(std::string("UGRID header: negative ") + count_names[k] + " count " +
              std::to_string(h[k]));
  }
  // Every declared item must fit in what is left, before anything is allocated: binary numbers
  // take 8 bytes (a coordinate) or 4, text ones at least a byte.
  const double ints = 4.0 * h[1] + 5.0 * h[2] + 4.0 * h[3] + 5.0 * h[4] + 6.0 * h[5] + 8.0 * h[6];
  const double need = in.ascii() ? 3.0 * h[0] + ints : 24.0 * h[0] + 4 * ints;
  if (need > static_cast<double>(in.remaining())) {
    char b[200];
    std::snprintf(b, sizeof b,
                  "UGRID header declares %lld nodes, %lld + %lld boundary faces and %lld cells, "
                  "at least %.0f bytes; the file has %zu after it: truncated or corrupt",
                  h[0], h[1], h[2], h[3] + h[4] + h[5] + h[6], need, in.remaining());
    throw InputError(path, b);
  }
  VolumeMesh m;
  m.points.resize(h[0]);
  for (long long i = 0; i < h[0]; ++i)
    for (int d = 0; d < 3; ++d) {
      const double x = in.real("node coordinate");
      if (!std::isfinite(x))
        in.fail("node " + std::to_string(i + 1) + " has a non-finite coordinate");
      m.points[i][d] = x;
    }
  auto nodes = [&](int* v, int n, const char* kind, long long k) {
    for (int j = 0; j < n; ++j) {
      const long long x = in.integer("node index");
      if (x < 1 || x > h[0])
        in.fail(std::string(kind) + " " + std::to_string(k + 1) + ": node index " +
                std::to_string(x) + " out of range (1 to " + std::to_string(h[0]) + ")");
      v[j] = static_cast<int>(x - 1);
    }
  };
  m.tris.resize(h[1]);
  for (long long i = 0; i < h[1]; ++i) nodes(m.tris[i].data(), 3, "boundary triangle", i);
  m.quads.resize(h[2]);
  for (long long i = 0; i < h[2]; ++i) nodes(m.quads[i].data(), 4, "boundary quad", i);
  m.tri_tags.resize(h[1]);
  for (int& t : m.tri_tags) t = static_cast<int>(in.integer("boundary triangle tag"));
  m.quad_tags.resize(h[2]);
  for (int& t : m.quad_tags) t = static_cast<int>(in.integer("boundary quad tag"));
  m.tets.resize(h[3]);
  for (long long i = 0; i < h[3]; ++i) nodes(m.tets[i].data(), 4, "tet", i);
  m.pyramids.resize(h[4]);
  for (long long i = 0; i < h[4]; ++i) {
    nodes(m.pyramids[i].data(), 5, "pyramid", i);
    m.pyramids[i] = ugrid_pyramid(m.pyramids[i]);
  }
  m.prisms.resize(h[5]);
  for (long long i = 0; i < h[5]; ++i) nodes(m.prisms[i].data(), 6, "prism", i);
  m.hexes.resize(h[6]);
  for (long long i = 0; i < h[6]; ++i) nodes(m.hexes[i].data(), 8, "hex", i);
  read_mapbc(m, mapbc_path(path));
  return m;
}

// Gmsh MSH 2.2 ASCII: $MeshFormat first; $PhysicalNames, $Nodes and $Elements read, any other
// section skipped to its $End line.
// The line that closes a section: $EndX for $X.
void expect_end(TextScan& s, std::string_view section) {
  const std::string end = "$End" + std::string(section.substr(1));
  if (s.need(end) != end) s.fail("expected " + end);
}

// $PhysicalNames: the surface (dimension 2) names by physical tag.
void read_msh_names(TextScan& s, std::vector<std::pair<int, std::string>>& names) {
  const long long n = s.integer("physical name count", 0, max_id);
  check_count_fits(s.where(), "physical name", n, 6, s.remaining());
  for (long long i = 0; i < n; ++i) {
    const long long dim = s.integer("physical name dimension", 0, 3);
    const long long id = s.integer("physical tag", -max_id, max_id);
    std::string_view nm = s.rest_of_line();
    while (!nm.empty() && (nm.front() == ' ' || nm.front() == '\t' || nm.front() == '"'))
      nm.remove_prefix(1);
    while (!nm.empty() && (nm.back() == ' ' || nm.back() == '\t' || nm.back() == '"'))
      nm.remove_suffix(1);
    if (dim == 2) names.push_back({static_cast<int>(id), std::string(nm)});
  }
}

// $Nodes: the points, and each one's node id.
void read_msh_nodes(TextScan& s, VolumeMesh& m, std::vector<long long>& ids) {
  const long long n = s.integer("node count", 0, max_id);
  check_count_fits(s.where(), "node", n, 8, s.remaining());
  m.points.resize(n);
  ids.resize(n);
  for (long long i = 0; i < n; ++i) {
    ids[i] = s.integer("node id", 1, max_id);
    for (int d = 0; d < 3; ++d) {
      const double x = s.real("node coordinate");
      if (!std::isfinite(x))
        s.fail("node " + std::to_string(ids[i]) + " has a non-finite coordinate");
      m.points[i][d] = x;
    }
  }
}

// One element's nodes, by type, into the mesh: triangles and quads as boundary faces (with the
// physical tag), volume cells as cells; points and lines are not part of a volume mesh's check.
void add_msh_element(VolumeMesh& m, int type, const int* v, int phys) {
  switch (type) {
    case 2:
      m.tris.push_back({v[0], v[1], v[2]});
      m.tri_tags.push_back(phys);
      break;
    case 3:
      m.quads.push_back({v[0], v[1], v[2], v[3]});
      m.quad_tags.push_back(phys);
      break;
    case 4:
      m.add(CellType::tet, v, {});
      break;
    case 7:
      m.add(CellType::pyramid, v, {});
      break;
    case 6:
      m.add(CellType::prism, v, {});
      break;
    case 5:
      m.add(CellType::hex, v, {});
      break;
    default:
      break;
  }
}

// $Elements, after $Nodes: each element's nodes looked up by id (ids must be unique).
void read_msh_elements(TextScan& s, const std::string& path, VolumeMesh& m,
                       const std::vector<long long>& ids) {
  const long long n = s.integer("element count", 0, max_id);
  check_count_fits(s.where(), "element", n, 8, s.remaining());
  std::vector<int> order(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return ids[a] < ids[b]; });
  for (size_t i = 1; i < order.size(); ++i)
    if (ids[order[i]] == ids[order[i - 1]])
      throw InputError(path, "duplicate node id " + std::to_string(ids[order[i]]) + " in $Nodes");
  auto node = [&](long long id, long long element) {
    auto it = std::lower_bound(order.begin(), order.end(), id,
                               [&](int a, long long v) { return ids[a] < v; });
    if (it == order.end() || ids[*it] != id)
      s.fail("element " + std::to_string(element) + " references unknown node " +
             std::to_string(id));
    return *it;
  };
  for (long long i = 0; i < n; ++i) {
    const long long id = s.integer("element id", 1, max_id);
    const int type = static_cast<int>(s.integer("element type", 1, 1000));
    const int ntags = static_cast<int>(s.integer("element tag count", 0, 100));
    int phys = 0;
    for (int k = 0; k < ntags; ++k) {
      const long long t = s.integer("element tag", -max_id, max_id);
      if (k == 0) phys = static_cast<int>(t);
    }
    static const int corners[16] = {0, 2, 3, 4, 4, 8, 6, 5, 0, 0, 0, 0, 0, 0, 0, 1};
    const int k = type < 16 ? corners[type] : 0;
    if (k == 0)
      s.fail("element " + std::to_string(id) + ": unsupported Gmsh element type " +
             std::to_string(type));
    int v[8];
    for (int j = 0; j < k; ++j) v[j] = node(s.integer("element node", 1, max_id), id);
    add_msh_element(m, type, v, phys);
  }
}

VolumeMesh read_msh(const std::string& path) {
  const std::string data = read_input_file(path, "mesh file", pipe_cap);
  TextScan s(path, data);
  std::string_view tok;
  if (!s.next(tok) || tok != "$MeshFormat")
    throw InputError(path, "not a Gmsh MSH file (it does not begin with $MeshFormat)");
  const std::string_view version = s.need("MSH version");
  if (version.substr(0, 2) != "2." || s.integer("MSH file type", 0, 1) != 0)
    s.fail("only ASCII MSH 2.2 is read, this is version " + quote_token(version));
  s.need("MSH data size");
  expect_end(s, "$MeshFormat");
  VolumeMesh m;
  std::vector<std::pair<int, std::string>> names;
  std::vector<long long> ids;
  bool nodes_read = false;
  while (s.next(tok)) {
    if (tok == "$PhysicalNames") {
      read_msh_names(s, names);
    } else if (tok == "$Nodes") {
      if (nodes_read) s.fail("a second $Nodes section");
      nodes_read = true;
      read_msh_nodes(s, m, ids);
    } else if (tok == "$Elements") {
      if (!nodes_read) s.fail("$Elements before $Nodes");
      read_msh_elements(s, path, m, ids);
    } else if (tok.size() > 1 && tok[0] == '$' && tok.substr(0, 4) != "$End") {
      const std::string end = "$End" + std::string(tok.substr(1));
      std::string_view t;
      while (s.next(t) && t != end) {
      }
      if (t != end) s.fail("section " + quote_token(tok) + " has no " + end);
      continue;
    } else {
      s.fail("unexpected " + quote_token(tok) + " between sections");
    }
    expect_end(s, tok);
  }
  for (const auto& [id, nm] : names) m.tags.push_back({id, nm, kind_of_name(nm)});
  return m;
}

}  // namespace

MeshFormat mesh_format(const std::string& path) {
  if (is_polymesh(path)) return MeshFormat::foam;
  if (ends_with(path, ".lb8.ugrid")) return MeshFormat::ugrid_lb8;
  if (ends_with(path, ".b8.ugrid")) return MeshFormat::ugrid_b8;
  if (ends_with(path, ".ugrid")) return MeshFormat::ugrid_ascii;
  if (ends_with(path, ".msh")) return MeshFormat::msh;
  if (ends_with(path, ".vtu")) return MeshFormat::vtu;
  if (ends_with(path, ".su2")) return MeshFormat::su2;
  if (ends_with(path, ".cgns")) return MeshFormat::cgns;
  throw InputError(
      path,
      "unknown mesh format (use .ugrid, .lb8.ugrid, .b8.ugrid, .msh, .vtu, .su2, .cgns or "
      "an OpenFOAM case's constant/polyMesh directory)");
}

std::vector<std::string> mesh_files(const std::string& path) {
  const MeshFormat f = mesh_format(path);
  if (f == MeshFormat::ugrid_ascii || f == MeshFormat::ugrid_lb8 || f == MeshFormat::ugrid_b8)
    return {path, mapbc_path(path)};
  if (f == MeshFormat::foam) return polymesh_files(path);
  if (f == MeshFormat::vtu) return {path, vtu_boundary_path(path)};
  return {path};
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
    case MeshFormat::su2:
      write_su2(m, path, files);
      break;
    case MeshFormat::foam:
      write_polymesh(m, path, files);
      break;
    case MeshFormat::cgns:
      write_cgns(m, path, files);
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
  if (f == MeshFormat::vtu || f == MeshFormat::su2 || f == MeshFormat::foam ||
      f == MeshFormat::cgns)
    throw InputError(path, "reading this format is not supported; check .ugrid or .msh");
  if (f == MeshFormat::msh) return read_msh(path);
  return read_ugrid(path, f);
}

}  // namespace prismesh
