// prismesh — surface file readers and STL writers.
#include "core/io/surface_file.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"

namespace prismesh {
namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string extension(const std::string& path) {
  auto slash = path.find_last_of('/');
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower(path.substr(dot + 1));
}

// A regular file in one read into a string of its size (a stringstream copies it twice); a pipe
// as a stream.
std::string slurp(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "is a directory, not a surface file");
  const bool regular = std::filesystem::is_regular_file(path, ec);
  std::ifstream in(path, std::ios::binary | (regular ? std::ios::ate : std::ios::in));
  if (!in) throw InputError(path, "cannot open surface file (missing or unreadable)");
  if (!regular) {
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  const std::streamoff size = in.tellg();
  std::string data(static_cast<size_t>(std::max<std::streamoff>(size, 0)), '\0');
  in.seekg(0);
  if (size < 0 || !in.read(data.data(), size)) throw InputError(path, "cannot read surface file");
  return data;
}

// Tokenizer over text with line numbers.
struct Lines {
  std::istringstream in;
  long line = 0;
  explicit Lines(const std::string& s) : in(s) {}
  bool next(std::string& l) {
    if (!std::getline(in, l)) return false;
    ++line;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    return true;
  }
};

bool parse_double(const std::string& s, double& d) {
  if (s.empty()) return false;
  char* end = nullptr;
  d = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

std::string sanitize(std::string s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return out;
}

int patch_id(RawSurface& r, const std::string& name) {
  std::string n = sanitize(name.empty() ? "wall" : name);
  for (size_t i = 0; i < r.patch_names.size(); ++i)
    if (r.patch_names[i] == n) return static_cast<int>(i);
  r.patch_names.push_back(n);
  return static_cast<int>(r.patch_names.size()) - 1;
}

void read_stl_ascii(RawSurface& r, const std::string& text) {
  Lines L(text);
  std::string line;
  int patch = -1;
  std::vector<Vec3> loop;
  long facet_line = 0;
  bool in_solid = false;
  while (L.next(line)) {
    std::istringstream ls(line);
    std::string w;
    if (!(ls >> w)) continue;
    w = lower(w);
    auto here = [&] { return r.path + ":" + std::to_string(L.line); };
    if (w == "solid") {
      std::string name, rest;
      std::getline(ls, name);
      name.erase(0, name.find_first_not_of(" \t"));
      patch = patch_id(r, name.substr(0, name.find_first_of(" \t")));
      in_solid = true;
    } else if (w == "facet") {
      if (!in_solid) throw InputError(here(), "'facet' outside a 'solid'");
      facet_line = L.line;
      loop.clear();
    } else if (w == "vertex") {
      std::string a, b, c;
      double x, y, z;
      if (!(ls >> a >> b >> c) || !parse_double(a, x) || !parse_double(b, y) || !parse_double(c, z))
        throw InputError(here(), "malformed STL vertex line");
      loop.emplace_back(x, y, z);
    } else if (w == "endfacet") {
      if (loop.size() != 3)
        throw InputError(r.path + ":" + std::to_string(facet_line),
                         "STL facet with " + std::to_string(loop.size()) + " vertices");
      int base = static_cast<int>(r.points.size());
      for (const auto& p : loop) r.points.push_back(p);
      r.tris.push_back({base, base + 1, base + 2});
      r.patch.push_back(patch);
      r.source.push_back(facet_line);
    } else if (w == "endsolid") {
      in_solid = false;
    } else if (w != "outer" && w != "endloop") {
      throw InputError(here(), "unexpected '" + w + "' in ASCII STL");
    }
  }
  if (in_solid && !r.tris.empty())
    throw InputError(r.path + ":" + std::to_string(L.line), "ASCII STL ends without 'endsolid'");
}

void read_stl_binary(RawSurface& r, const std::string& data, const std::string& stem) {
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  r.unit = RawSurface::Unit::record;
  int patch = patch_id(r, stem);
  r.points.reserve(3ull * n);
  r.tris.reserve(n);
  r.patch.reserve(n);
  r.source.reserve(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = data.data() + 84 + 50ull * t + 12;
    int base = static_cast<int>(r.points.size());
    for (int k = 0; k < 3; ++k) {
      float f[3];
      std::memcpy(f, rec + 12 * k, 12);
      r.points.emplace_back(f[0], f[1], f[2]);
    }
    r.tris.push_back({base, base + 1, base + 2});
    r.patch.push_back(patch);
    r.source.push_back(t);
  }
}

void read_stl(RawSurface& r, const std::string& data) {
  std::string stem = r.path.substr(r.path.find_last_of('/') + 1);
  stem = stem.substr(0, stem.find('.'));
  if (data.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (data.size() == 84 + 50ull * n) {
      if (n == 0) throw InputError(r.path, "binary STL with no triangles");
      read_stl_binary(r, data, "wall");
      return;
    }
  }
  std::string head = lower(data.substr(0, std::min<size_t>(data.size(), 256)));
  size_t s = head.find_first_not_of(" \t\r\n");
  bool text = s != std::string::npos && head.compare(s, 5, "solid") == 0;
  for (size_t i = 0; text && i < std::min<size_t>(data.size(), 4096); ++i) {
    unsigned char c = static_cast<unsigned char>(data[i]);
    if (c < 9 || (c > 13 && c < 32) || c > 126) text = false;
  }
  if (text) {
    read_stl_ascii(r, data);
    return;
  }
  if (data.size() < 84)
    throw InputError(r.path, "not an STL file: " + std::to_string(data.size()) +
                                 " bytes, too short for binary STL and not ASCII STL");
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  throw InputError(r.path, "truncated or corrupt binary STL: header says " + std::to_string(n) +
                               " triangles (" + std::to_string(84 + 50ull * n) +
                               " bytes), file has " + std::to_string(data.size()) + " bytes");
}

int obj_index(const std::string& tok, int n_points, const std::string& where) {
  std::string idx = tok.substr(0, tok.find('/'));
  char* end = nullptr;
  long v = std::strtol(idx.c_str(), &end, 10);
  if (idx.empty() || *end != 0 || v == 0)
    throw InputError(where, "bad OBJ face index '" + tok + "'");
  long i = v > 0 ? v - 1 : n_points + v;
  if (i < 0 || i >= n_points) throw InputError(where, "OBJ face index " + idx + " out of range");
  return static_cast<int>(i);
}

void add_polygon(RawSurface& r, const std::vector<int>& f, int patch, long src,
                 const std::string& where) {
  if (f.size() < 3) throw InputError(where, "face with fewer than 3 vertices");
  for (size_t k = 1; k + 1 < f.size(); ++k) {  // fan: convex quads/polygons only
    r.tris.push_back({f[0], f[k], f[k + 1]});
    r.patch.push_back(patch);
    r.source.push_back(src);
  }
}

void read_obj(RawSurface& r, const std::string& text) {
  Lines L(text);
  std::string line;
  int patch = -1;
  while (L.next(line)) {
    std::istringstream ls(line);
    std::string w;
    if (!(ls >> w) || w[0] == '#') continue;
    std::string here = r.path + ":" + std::to_string(L.line);
    if (w == "v") {
      std::string a, b, c;
      double x, y, z;
      if (!(ls >> a >> b >> c) || !parse_double(a, x) || !parse_double(b, y) || !parse_double(c, z))
        throw InputError(here, "malformed OBJ vertex");
      r.points.emplace_back(x, y, z);
    } else if (w == "f") {
      if (patch < 0) patch = patch_id(r, "wall");
      std::vector<int> f;
      std::string tok;
      while (ls >> tok) f.push_back(obj_index(tok, static_cast<int>(r.points.size()), here));
      add_polygon(r, f, patch, L.line, here);
    } else if (w == "g" || w == "o") {
      std::string name;
      ls >> name;
      patch = patch_id(r, name);
    } else if (w != "vn" && w != "vt" && w != "s" && w != "usemtl" && w != "mtllib" && w != "l" &&
               w != "vp") {
      throw InputError(here, "unexpected '" + w + "' in OBJ");
    }
  }
}

void read_off(RawSurface& r, const std::string& text) {
  std::istringstream in(text);
  std::string head;
  in >> head;
  if (head != "OFF") throw InputError(r.path, "not an OFF file (no 'OFF' header)");
  long nv = -1, nf = -1, ne = -1;
  if (!(in >> nv >> nf >> ne) || nv < 0 || nf < 0)
    throw InputError(r.path, "bad OFF header counts");
  r.unit = RawSurface::Unit::face;
  int patch = patch_id(r, "wall");
  for (long i = 0; i < nv; ++i) {
    std::string a, b, c;
    double x, y, z;
    if (!(in >> a >> b >> c) || !parse_double(a, x) || !parse_double(b, y) || !parse_double(c, z))
      throw InputError(r.path, "OFF ends or is malformed at vertex " + std::to_string(i));
    r.points.emplace_back(x, y, z);
  }
  for (long i = 0; i < nf; ++i) {
    int n = 0;
    if (!(in >> n) || n < 3 || n > 1000)
      throw InputError(r.path, "OFF ends or is malformed at face " + std::to_string(i));
    std::vector<int> f(n);
    for (int k = 0; k < n; ++k) {
      long v;
      if (!(in >> v) || v < 0 || v >= nv)
        throw InputError(r.path, "bad vertex index in OFF face " + std::to_string(i));
      f[k] = static_cast<int>(v);
    }
    std::string rest;
    std::getline(in, rest);  // optional colour
    add_polygon(r, f, patch, i, r.path + " (face " + std::to_string(i) + ")");
  }
}

// PLY: vertex x,y,z and face vertex_indices (any scalar types), ASCII or binary either endian.
void read_ply(RawSurface& r, const std::string& data) {
  if (data.compare(0, 3, "ply") != 0) throw InputError(r.path, "not a PLY file");
  size_t end = data.find("end_header");
  if (end == std::string::npos) throw InputError(r.path, "PLY header has no end_header");
  size_t body = data.find('\n', end);
  if (body == std::string::npos) throw InputError(r.path, "PLY ends after its header");
  ++body;
  struct Prop {
    std::string name, type, count_type;
    bool list = false;
  };
  struct Elem {
    std::string name;
    long n = 0;
    std::vector<Prop> props;
  };
  std::vector<Elem> elems;
  std::string format;
  std::istringstream hs(data.substr(0, end));
  std::string line;
  while (std::getline(hs, line)) {
    std::istringstream ls(line);
    std::string w;
    ls >> w;
    if (w == "format")
      ls >> format;
    else if (w == "element") {
      Elem e;
      ls >> e.name >> e.n;
      elems.push_back(e);
    } else if (w == "property") {
      if (elems.empty()) throw InputError(r.path, "PLY property before any element");
      Prop p;
      ls >> p.type;
      if (p.type == "list") {
        p.list = true;
        ls >> p.count_type >> p.type;
      }
      ls >> p.name;
      elems.back().props.push_back(p);
    }
  }
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian")
    throw InputError(r.path, "unknown PLY format '" + format + "'");
  auto size_of = [&](const std::string& t) -> int {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
        t == "float32")
      return 4;
    if (t == "double" || t == "float64") return 8;
    throw InputError(r.path, "unknown PLY type '" + t + "'");
  };
  size_t pos = body;
  std::istringstream text(ascii ? data.substr(body) : std::string());
  auto read = [&](const std::string& t) -> double {
    if (ascii) {
      std::string s;
      double d;
      if (!(text >> s) || !parse_double(s, d)) throw InputError(r.path, "PLY data ends early");
      return d;
    }
    int n = size_of(t);
    if (pos + n > data.size()) throw InputError(r.path, "PLY data ends early (truncated)");
    unsigned char b[8];
    std::memcpy(b, data.data() + pos, n);
    pos += n;
    if (big) std::reverse(b, b + n);
    if (t == "float" || t == "float32") {
      float f;
      std::memcpy(&f, b, 4);
      return f;
    }
    if (t == "double" || t == "float64") {
      double d;
      std::memcpy(&d, b, 8);
      return d;
    }
    bool sign = t[0] != 'u';
    long long v = 0;
    if (n == 1) v = sign ? static_cast<long long>(static_cast<std::int8_t>(b[0])) : b[0];
    if (n == 2) {
      std::uint16_t u;
      std::memcpy(&u, b, 2);
      v = sign ? static_cast<std::int16_t>(u) : u;
    }
    if (n == 4) {
      std::uint32_t u;
      std::memcpy(&u, b, 4);
      v = sign ? static_cast<std::int32_t>(u) : u;
    }
    return static_cast<double>(v);
  };
  int patch = patch_id(r, "wall");
  long nv = 0;
  for (const Elem& e : elems) {
    for (long i = 0; i < e.n; ++i) {
      Vec3 p(0, 0, 0);
      std::vector<int> face;
      for (const Prop& pr : e.props) {
        if (pr.list) {
          long n = static_cast<long>(read(pr.count_type));
          if (n < 0 || n > 1000) throw InputError(r.path, "bad PLY list length");
          for (long k = 0; k < n; ++k) {
            double v = read(pr.type);
            if (e.name == "face") {
              if (v < 0 || v >= nv)
                throw InputError(r.path, "PLY face " + std::to_string(i) + " index out of range");
              face.push_back(static_cast<int>(v));
            }
          }
        } else {
          double v = read(pr.type);
          if (pr.name == "x") p.x() = v;
          if (pr.name == "y") p.y() = v;
          if (pr.name == "z") p.z() = v;
        }
      }
      if (e.name == "vertex") {
        r.points.push_back(p);
        ++nv;
      } else if (e.name == "face") {
        add_polygon(r, face, patch, i, r.path + " (face " + std::to_string(i) + ")");
      }
    }
  }
  r.unit = RawSurface::Unit::face;
}

}  // namespace

std::string RawSurface::where(size_t t) const {
  if (t >= source.size()) return path;
  const std::string k = std::to_string(source[t]);
  switch (unit) {
    case Unit::record:
      return path + " (triangle record " + k + ")";
    case Unit::face:
      return path + " (face " + k + ")";
    default:
      return path + ":" + k;
  }
}

RawSurface read_surface_file(const std::string& path) {
  RawSurface r;
  r.path = path;
  const std::string data = slurp(path);
  if (data.empty()) throw InputError(path, "empty file");
  const std::string ext = extension(path);
  if (ext == "stl")
    read_stl(r, data);
  else if (ext == "obj")
    read_obj(r, data);
  else if (ext == "off")
    read_off(r, data);
  else if (ext == "ply")
    read_ply(r, data);
  else
    throw InputError(path, "unknown surface format '." + ext + "' (use .stl, .obj, .off, .ply)");
  if (r.tris.empty()) throw InputError(path, "surface has no triangles");
  return r;
}

void write_stl_binary(const std::string& path, const std::vector<Vec3>& p,
                      const std::vector<std::array<int, 3>>& tris) {
  AtomicFile f(path);
  char header[80] = {};
  std::snprintf(header, sizeof header, "prismesh binary STL");
  f.stream().write(header, 80);
  std::uint32_t n = static_cast<std::uint32_t>(tris.size());
  f.stream().write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    Vec3 nn = triangle_normal(p[t[0]], p[t[1]], p[t[2]]).normalized();
    float rec[12] = {float(nn.x()), float(nn.y()), float(nn.z())};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) rec[3 + 3 * k + d] = static_cast<float>(p[t[k]][d]);
    f.stream().write(reinterpret_cast<const char*>(rec), 48);
    std::uint16_t attr = 0;
    f.stream().write(reinterpret_cast<const char*>(&attr), 2);
  }
  f.commit();
}

void write_stl_ascii(const std::string& path, const std::vector<Vec3>& p,
                     const std::vector<std::array<int, 3>>& tris, const std::string& solid) {
  AtomicFile f(path);
  auto& os = f.stream();
  os.precision(17);
  os << "solid " << solid << "\n";
  for (const auto& t : tris) {
    Vec3 nn = triangle_normal(p[t[0]], p[t[1]], p[t[2]]).normalized();
    os << " facet normal " << nn.x() << " " << nn.y() << " " << nn.z() << "\n  outer loop\n";
    for (int k = 0; k < 3; ++k)
      os << "   vertex " << p[t[k]].x() << " " << p[t[k]].y() << " " << p[t[k]].z() << "\n";
    os << "  endloop\n endfacet\n";
  }
  os << "endsolid " << solid << "\n";
  f.commit();
}

}  // namespace prismesh
