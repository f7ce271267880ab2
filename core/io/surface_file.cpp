// prismesh — surface file readers and STL writers.
#include "core/io/surface_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "core/errors.h"
#include "core/geometry/polygon.h"
#include "core/io/atomic_file.h"
#include "core/io/input_file.h"

namespace prismesh {
namespace {

// A surface from a pipe is read whole, up to this (some 40M triangles of binary STL).
constexpr size_t pipe_cap = size_t{2} << 30;
// Corners of one polygon face: OFF and PLY declare them per face, and ear clipping is quadratic.
constexpr int max_corners = 1000;
constexpr int max_points = std::numeric_limits<int>::max() - 3;

std::string lower(std::string_view v) {
  std::string s(v);
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string extension(const std::string& path) {
  auto slash = path.find_last_of('/');
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower(path.substr(dot + 1));
}

std::vector<std::string_view> split(std::string_view l) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < l.size()) {
    while (i < l.size() && (l[i] == ' ' || l[i] == '\t')) ++i;
    const size_t b = i;
    while (i < l.size() && l[i] != ' ' && l[i] != '\t') ++i;
    if (i > b) out.push_back(l.substr(b, i - b));
  }
  return out;
}

// A patch name as the file gives it, whole (spaces inside kept, ends trimmed): characters that
// the output formats quote or delimit with (quotes, slashes, control bytes) become '_'.
std::string sanitize(std::string_view s) {
  const size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  if (b == std::string_view::npos) return "";
  std::string out;
  for (char c : s.substr(b, e - b + 1)) {
    const unsigned char u = static_cast<unsigned char>(c);
    out += std::isalnum(u) || c == '_' || c == '-' || c == '.' || c == ' ' ? c
           : c == '\t'                                                     ? ' '
                                                                           : '_';
  }
  return out;
}

// The rest of a line after its first word (an STL solid's or an OBJ group's name).
std::string_view after_keyword(std::string_view line) {
  const size_t k = line.find_first_not_of(" \t");
  const size_t end = k == std::string_view::npos ? line.size() : line.find_first_of(" \t", k);
  return end == std::string_view::npos ? std::string_view() : line.substr(end);
}

// The surface being read: points, triangles, and patch ids by name (a hash, so a file of
// 100,000 groups reads in linear time).
struct Reader {
  RawSurface& r;
  std::unordered_map<std::string, int> patch_ids;

  int patch(std::string_view name) {
    std::string n = sanitize(name);
    if (n.empty()) n = "wall";
    auto [it, fresh] = patch_ids.try_emplace(n, static_cast<int>(r.patch_names.size()));
    if (fresh) r.patch_names.push_back(n);
    return it->second;
  }
  void point(const Vec3& p, const std::string& where) {
    if (r.points.size() >= static_cast<size_t>(max_points))
      throw InputError(where, "more than " + std::to_string(max_points) + " vertices");
    r.points.push_back(p);
  }
  // A face of `f` corners: a triangle, or a polygon cut into triangles (polygon.h).
  void polygon(const std::vector<int>& f, int patch, long src, const std::string& where) {
    if (f.size() < 3) throw InputError(where, "face with fewer than 3 vertices");
    if (triangulate_polygon(r.points, f, r.tris) != PolygonCut::ok)
      throw InputError(where, "polygon face of " + std::to_string(f.size()) +
                                  " corners crosses itself (cannot be cut into triangles)");
    r.patch.resize(r.tris.size(), patch);
    r.source.resize(r.tris.size(), src);
  }
};

// A number token of a text line, or an error naming what it should have been.
double real_token(std::string_view t, const std::string& where, const std::string& what) {
  double v = 0;
  if (!parse_real(t, v)) throw InputError(where, what + " must be a number, got " + quote_token(t));
  return v;
}

void read_stl_ascii(Reader& R, const std::string& text) {
  RawSurface& r = R.r;
  TextScan L(r.path, text);
  std::string_view line;
  int patch = -1;
  std::vector<Vec3> loop;
  long facet_line = 0;
  bool in_solid = false, in_facet = false;
  while (L.next_line(line)) {
    const std::string here = L.where();
    for (char c : line) {
      const unsigned char u = static_cast<unsigned char>(c);
      if ((u < 0x20 && c != '\t') || u == 0x7f)
        throw InputError(here, "control byte " + escape_controls(std::string(1, c)) +
                                   " in ASCII STL (a binary STL is 84 + 50 n bytes long)");
    }
    const std::vector<std::string_view> w = split(line);
    if (w.empty()) continue;
    const std::string key = lower(w[0]);
    if (key == "solid") {
      patch = R.patch(after_keyword(line));
      in_solid = true;
    } else if (key == "facet") {
      if (!in_solid) throw InputError(here, "'facet' outside a 'solid'");
      facet_line = L.line();
      loop.clear();
      in_facet = true;
    } else if (key == "vertex") {
      if (!in_facet) throw InputError(here, "'vertex' outside a facet");
      if (w.size() < 4) throw InputError(here, "malformed STL vertex line");
      loop.emplace_back(real_token(w[1], here, "STL vertex x"),
                        real_token(w[2], here, "STL vertex y"),
                        real_token(w[3], here, "STL vertex z"));
    } else if (key == "endfacet") {
      if (!in_facet) throw InputError(here, "'endfacet' without 'facet'");
      const std::string at = r.path + ":" + std::to_string(facet_line);
      if (loop.size() != 3)
        throw InputError(at, "STL facet with " + std::to_string(loop.size()) + " vertices");
      const int base = static_cast<int>(r.points.size());
      for (const auto& p : loop) R.point(p, at);
      r.tris.push_back({base, base + 1, base + 2});
      r.patch.push_back(patch);
      r.source.push_back(facet_line);
      in_facet = false;
    } else if (key == "endsolid") {
      in_solid = false;
    } else if (key != "outer" && key != "endloop") {
      throw InputError(here, "unexpected " + quote_token(w[0]) + " in ASCII STL");
    }
  }
  if (in_solid && !r.tris.empty()) throw InputError(L.where(), "ASCII STL ends without 'endsolid'");
}

// A binary STL's 80-byte header names its solid when it reads "solid NAME" in printable text, as
// the exporters that write one do; anything else (an exporter's banner, colours, zeros) does
// not, and the patch is "wall".
std::string_view binary_header_name(const std::string& data) {
  std::string_view h(data.data(), 80);
  h = h.substr(0, h.find('\0'));
  for (char c : h)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) return "";
  if (h.size() < 6 || lower(std::string(h.substr(0, 6))) != "solid ") return "";
  return h.substr(6);
}

void read_stl_binary(Reader& R, const std::string& data) {
  RawSurface& r = R.r;
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  if (3.0 * n > max_points)
    throw InputError(r.path, "binary STL of " + std::to_string(n) + " triangles: more than " +
                                 std::to_string(max_points) + " vertices");
  r.unit = RawSurface::Unit::record;
  const int patch = R.patch(binary_header_name(data));
  r.points.reserve(3ull * n);
  r.tris.reserve(n);
  r.patch.reserve(n);
  r.source.reserve(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = data.data() + 84 + 50ull * t + 12;
    const int base = static_cast<int>(r.points.size());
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

// Binary when the size is exactly 84 + 50 n (some binary headers begin "solid"); ASCII when it
// begins "solid" and an STL keyword follows early; else a binary STL of the wrong size.
void read_stl(Reader& R, const std::string& data) {
  RawSurface& r = R.r;
  if (data.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (data.size() == 84 + 50ull * n) {
      if (n == 0) throw InputError(r.path, "binary STL with no triangles");
      read_stl_binary(R, data);
      return;
    }
  }
  const std::string head = lower(std::string_view(data).substr(0, 1024));
  const size_t s = head.find_first_not_of(" \t\r\n");
  const bool text = s != std::string::npos && head.compare(s, 5, "solid") == 0 &&
                    (head.find("facet") != std::string::npos ||
                     head.find("endsolid") != std::string::npos || data.size() < 84);
  if (text) {
    read_stl_ascii(R, data);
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

int obj_index(std::string_view tok, int n_points, const std::string& where) {
  const std::string_view idx = tok.substr(0, tok.find('/'));
  long long v = 0;
  if (!parse_integer(idx, v) || v == 0)
    throw InputError(where, "bad OBJ face index " + quote_token(tok));
  const long long i = v > 0 ? v - 1 : n_points + v;
  if (i < 0 || i >= n_points)
    throw InputError(where, "OBJ face index " + std::string(idx) + " out of range (" +
                                std::to_string(n_points) + " vertices so far)");
  return static_cast<int>(i);
}

void read_obj(Reader& R, const std::string& text) {
  RawSurface& r = R.r;
  TextScan L(r.path, text);
  std::string_view line;
  int patch = -1;
  std::vector<int> f;
  while (L.next_line(line)) {
    const std::vector<std::string_view> w = split(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string here = L.where();
    if (w[0] == "v") {
      if (w.size() < 4) throw InputError(here, "malformed OBJ vertex");
      R.point(Vec3(real_token(w[1], here, "OBJ vertex x"), real_token(w[2], here, "OBJ vertex y"),
                   real_token(w[3], here, "OBJ vertex z")),
              here);
    } else if (w[0] == "f") {
      if (patch < 0) patch = R.patch("wall");
      f.clear();
      for (size_t k = 1; k < w.size(); ++k)
        f.push_back(obj_index(w[k], static_cast<int>(r.points.size()), here));
      R.polygon(f, patch, L.line(), here);
    } else if (w[0] == "g" || w[0] == "o") {
      patch = R.patch(after_keyword(line));
    } else if (w[0] != "vn" && w[0] != "vt" && w[0] != "s" && w[0] != "usemtl" &&
               w[0] != "mtllib" && w[0] != "l" && w[0] != "p" && w[0] != "vp") {
      throw InputError(here, "unexpected " + quote_token(w[0]) + " in OBJ");
    }
  }
}

void read_off(Reader& R, const std::string& text) {
  RawSurface& r = R.r;
  TextScan in(r.path, text);
  in.comments(true);
  std::string_view head;
  if (!in.next(head) || head != "OFF")
    throw InputError(r.path, "not an OFF file (no 'OFF' header)");
  const long long nv = in.integer("OFF vertex count", 0, max_points);
  const long long nf = in.integer("OFF face count", 0, std::numeric_limits<int>::max());
  in.integer("OFF edge count", 0, std::numeric_limits<long long>::max());
  check_count_fits(in.where(), "OFF vertex", nv, 3, in.remaining());
  check_count_fits(in.where(), "OFF face", nf, 4, in.remaining() - 3 * nv);
  r.unit = RawSurface::Unit::face;
  const int patch = R.patch("wall");
  r.points.reserve(nv);
  for (long long i = 0; i < nv; ++i) {
    const std::string v = "OFF vertex " + std::to_string(i);
    const double x = in.real(v + " x"), y = in.real(v + " y"), z = in.real(v + " z");
    r.points.emplace_back(x, y, z);
    in.rest_of_line();  // optional colour
  }
  std::vector<int> f;
  for (long long i = 0; i < nf; ++i) {
    const std::string face = "OFF face " + std::to_string(i);
    const int n = static_cast<int>(in.integer(face + " corner count", 3, max_corners));
    f.resize(n);
    for (int k = 0; k < n; ++k)
      f[k] = static_cast<int>(in.integer(face + " vertex index", 0, nv - 1));
    in.rest_of_line();  // optional colour
    R.polygon(f, patch, i, r.path + " (face " + std::to_string(i) + ")");
  }
}

// PLY: vertex x, y, z and face vertex_indices (any scalar types), ASCII or binary either endian.
enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

bool ply_type(std::string_view t, PlyType& out) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::i8},    {"int8", PlyType::i8},     {"uchar", PlyType::u8},
      {"uint8", PlyType::u8},   {"short", PlyType::i16},   {"int16", PlyType::i16},
      {"ushort", PlyType::u16}, {"uint16", PlyType::u16},  {"int", PlyType::i32},
      {"int32", PlyType::i32},  {"uint", PlyType::u32},    {"uint32", PlyType::u32},
      {"float", PlyType::f32},  {"float32", PlyType::f32}, {"double", PlyType::f64},
      {"float64", PlyType::f64}};
  for (const auto& [n, t2] : names)
    if (t == n) return out = t2, true;
  return false;
}

int ply_size(PlyType t) {
  switch (t) {
    case PlyType::i8:
    case PlyType::u8:
      return 1;
    case PlyType::i16:
    case PlyType::u16:
      return 2;
    case PlyType::i32:
    case PlyType::u32:
    case PlyType::f32:
      return 4;
    default:
      return 8;
  }
}

bool ply_integral(PlyType t) { return t != PlyType::f32 && t != PlyType::f64; }

struct PlyProp {
  std::string name;
  PlyType type = PlyType::f32, count_type = PlyType::u8;
  bool list = false;
};
struct PlyElem {
  std::string name;
  long long n = 0;
  std::vector<PlyProp> props;
  long header_line = 0;
};

// Which value of a PLY body is read, said only when it is wrong.
struct PlyAt {
  const PlyElem* elem;
  long long item;
  const PlyProp* prop;
  std::string str() const {
    return "PLY " + elem->name + " " + std::to_string(item) + " " + prop->name;
  }
};

// The values of a PLY body: integer types as integers (never through a double), float types as
// doubles.
class PlyValues {
 public:
  PlyValues(const std::string& path, const std::string& data, size_t body, long body_line,
            bool ascii, bool big)
      : ascii_(ascii),
        text_(path, ascii ? std::string_view(data).substr(body) : std::string_view(), body_line),
        bytes_(path, data, body, big) {}
  // An integer value; a float-typed one must hold an integer.
  long long integer(PlyType t, const PlyAt& at, const char* what) {
    if (ascii_) {
      const std::string_view tok = token(at, what);
      long long v = 0;
      double d = 0;
      if (parse_integer(tok, v)) return v;
      if (!ply_integral(t) && parse_real(tok, d) && whole(d)) return static_cast<long long>(d);
      fail(at.str() + what + " must be an integer, got " + quote_token(tok));
    }
    if (!ply_integral(t)) {
      const double d = real(t, at, what);
      if (whole(d)) return static_cast<long long>(d);
      char b[64];
      std::snprintf(b, sizeof b, "%g", d);
      fail(at.str() + what + " must be an integer, got " + b);
    }
    need(t, at, what);
    switch (t) {
      case PlyType::i8:
        return bytes_.get<std::int8_t>("");
      case PlyType::u8:
        return bytes_.get<std::uint8_t>("");
      case PlyType::i16:
        return bytes_.get<std::int16_t>("");
      case PlyType::u16:
        return bytes_.get<std::uint16_t>("");
      case PlyType::i32:
        return bytes_.get<std::int32_t>("");
      default:
        return bytes_.get<std::uint32_t>("");
    }
  }
  double real(PlyType t, const PlyAt& at, const char* what) {
    if (ascii_) {
      const std::string_view tok = token(at, what);
      double d = 0;
      if (!parse_real(tok, d)) fail(at.str() + what + " must be a number, got " + quote_token(tok));
      return d;
    }
    if (ply_integral(t)) return static_cast<double>(integer(t, at, what));
    need(t, at, what);
    return t == PlyType::f32 ? bytes_.get<float>("") : bytes_.get<double>("");
  }
  [[noreturn]] void fail(const std::string& what) const {
    if (!ascii_) bytes_.fail(what);
    text_.fail(what);
  }

 private:
  static bool whole(double d) {
    return std::isfinite(d) && std::floor(d) == d && std::abs(d) < 9e15;
  }
  std::string_view token(const PlyAt& at, const char* what) {
    std::string_view tok;
    if (!text_.next(tok)) fail("file ends early: expected " + at.str() + what);
    return tok;
  }
  void need(PlyType t, const PlyAt& at, const char* what) {
    if (bytes_.remaining() < static_cast<size_t>(ply_size(t)))
      fail("file ends early: expected " + at.str() + what);
  }
  bool ascii_;
  TextScan text_;
  ByteScan bytes_;
};

std::vector<PlyElem> read_ply_header(TextScan& H, std::string& format) {
  std::vector<PlyElem> elems;
  std::string_view line;
  const std::string& path = H.path();
  while (H.next_line(line)) {
    const std::vector<std::string_view> w = split(line);
    const std::string here = H.where();
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") return elems;
    if (w[0] == "format") {
      if (w.size() < 2) throw InputError(here, "PLY format line names no format");
      format = std::string(w[1]);
    } else if (w[0] == "element") {
      long long n = -1;
      if (w.size() != 3) throw InputError(here, "PLY element line is not 'element NAME COUNT'");
      if (!parse_integer(w[2], n) || n < 0 || n > std::numeric_limits<int>::max())
        throw InputError(here, "PLY element " + quote_token(w[1]) + " count " + quote_token(w[2]) +
                                   " is not a count (an integer from 0 to 2147483647)");
      elems.push_back({std::string(w[1]), n, {}, H.line()});
    } else if (w[0] == "property") {
      if (elems.empty()) throw InputError(here, "PLY property before any element");
      PlyProp p;
      const bool list = w.size() >= 2 && w[1] == "list";
      if (w.size() != (list ? 5u : 3u))
        throw InputError(here, list ? "PLY list property is not 'property list COUNT TYPE NAME'"
                                    : "PLY property is not 'property TYPE NAME'");
      const std::string_view type = w[list ? 3 : 1];
      if (!ply_type(type, p.type)) throw InputError(here, "unknown PLY type " + quote_token(type));
      if (list && (!ply_type(w[2], p.count_type) || !ply_integral(p.count_type)))
        throw InputError(here,
                         "PLY list count type " + quote_token(w[2]) + " is not an integer type");
      p.list = list;
      p.name = std::string(w.back());
      elems.back().props.push_back(p);
    } else {
      throw InputError(here, "unexpected " + quote_token(w[0]) + " in PLY header");
    }
  }
  throw InputError(path, "PLY header has no end_header");
}

// What the header declares must fit in the body (`left` bytes) before anything is allocated
// for it: binary items take their fixed bytes and list counts at least, text ones a byte per
// number.
void check_ply_sizes(const std::string& path, const std::vector<PlyElem>& elems, size_t left,
                     bool ascii) {
  double least = 0;
  for (const PlyElem& e : elems) {
    double each = 0;
    for (const PlyProp& p : e.props) each += ascii ? 1 : ply_size(p.list ? p.count_type : p.type);
    least += each * static_cast<double>(e.n);
    if (least > static_cast<double>(left)) {
      char b[160];
      std::snprintf(b, sizeof b,
                    "needs at least %.0f bytes of data up to its end, the body has %zu", least,
                    left);
      throw InputError(path + ":" + std::to_string(e.header_line),
                       "PLY element '" + e.name + "' of " + std::to_string(e.n) + " items " + b +
                           ": truncated or corrupt");
    }
  }
}

bool is_indices(const PlyProp& p) {
  return p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
}

// The vertex element has x, y and z; some face element has vertex indices.
void check_ply_elements(const std::string& path, const std::vector<PlyElem>& elems) {
  bool has_indices = false;
  for (const PlyElem& e : elems) {
    if (e.name == "vertex") {
      int xyz = 0;
      for (const PlyProp& p : e.props)
        xyz += !p.list && (p.name == "x" || p.name == "y" || p.name == "z");
      if (xyz != 3)
        throw InputError(path + ":" + std::to_string(e.header_line),
                         "PLY vertex element without x, y and z properties");
    }
    if (e.name == "face")
      for (const PlyProp& p : e.props) has_indices |= is_indices(p);
  }
  if (!has_indices) throw InputError(path, "PLY file has no face element with vertex_indices");
}

// Item i of element e: a vertex's coordinates into p, a face's vertex indices (each below nv,
// the vertices read before it) into corners; other properties read and dropped.
void read_ply_item(PlyValues& V, const PlyElem& e, long long i, long long nv, Vec3& p,
                   std::vector<int>& corners) {
  const bool vertex = e.name == "vertex", face = e.name == "face";
  for (const PlyProp& pr : e.props) {
    const PlyAt at{&e, i, &pr};
    if (!pr.list) {
      const double v = V.real(pr.type, at, "");
      if (vertex && pr.name.size() == 1 && pr.name[0] >= 'x' && pr.name[0] <= 'z')
        p[pr.name[0] - 'x'] = v;
      continue;
    }
    const long long n = V.integer(pr.count_type, at, " count");
    if (n < 0 || n > max_corners)
      V.fail(at.str() + " count " + std::to_string(n) + " is out of range (0 to " +
             std::to_string(max_corners) + ")");
    const bool indices = face && is_indices(pr);
    for (long long k = 0; k < n; ++k) {
      if (!indices) {
        V.real(pr.type, at, "");
        continue;
      }
      const long long v = V.integer(pr.type, at, "");
      if (v < 0 || v >= nv)
        V.fail("PLY face " + std::to_string(i) + ": vertex index " + std::to_string(v) +
               " out of range (" + std::to_string(nv) + " vertices before it)");
      corners.push_back(static_cast<int>(v));
    }
  }
}

void read_ply(Reader& R, const std::string& data) {
  RawSurface& r = R.r;
  TextScan H(r.path, data);
  std::string_view first;
  if (!H.next_line(first) || first != "ply") throw InputError(r.path, "not a PLY file");
  std::string format;
  const std::vector<PlyElem> elems = read_ply_header(H, format);
  const bool ascii = format == "ascii", big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian")
    throw InputError(r.path, "unknown PLY format " + quote_token(format));
  const size_t body = data.size() - H.remaining();
  check_ply_sizes(r.path, elems, data.size() - body, ascii);
  check_ply_elements(r.path, elems);
  PlyValues V(r.path, data, body, H.line() + 1, ascii, big);
  r.unit = RawSurface::Unit::face;
  const int patch = R.patch("wall");
  long long nv = 0;
  std::vector<int> corners;
  for (const PlyElem& e : elems) {
    const bool vertex = e.name == "vertex", face = e.name == "face";
    if (vertex) r.points.reserve(r.points.size() + e.n);
    for (long long i = 0; i < e.n; ++i) {
      Vec3 p(0, 0, 0);
      corners.clear();
      read_ply_item(V, e, i, nv, p, corners);
      if (vertex) {
        R.point(p, r.path);
        ++nv;
      } else if (face) {
        R.polygon(corners, patch, static_cast<long>(i),
                  r.path + " (face " + std::to_string(i) + ")");
      }
    }
  }
}

}  // namespace

std::string RawSurface::where(size_t t) const {
  if (t >= source.size()) return path;
  const std::string k = std::to_string(source[t]);
  const bool several = t < file.size();
  const std::string& path = several ? files[file[t]] : this->path;
  switch (several ? units[file[t]] : unit) {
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
  const std::string ext = extension(path);
  if (ext != "stl" && ext != "obj" && ext != "off" && ext != "ply")
    throw InputError(
        path, "unknown surface format " + quote_token("." + ext) + " (use .stl, .obj, .off, .ply)");
  const std::string data = read_input_file(path, "surface file", pipe_cap);
  if (data.empty()) throw InputError(path, "empty file");
  Reader R{r, {}};
  if (ext == "stl")
    read_stl(R, data);
  else if (ext == "obj")
    read_obj(R, data);
  else if (ext == "off")
    read_off(R, data);
  else
    read_ply(R, data);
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
