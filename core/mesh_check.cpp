// prismesh — volume mesh validator.
#include "core/mesh_check.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/parallel.h"

namespace prismesh {
namespace {

constexpr size_t chunk = 1 << 16;
constexpr int first_slabs = 4;  // check_first's face index, a quarter at a time
// Cells whose points (or neighbours) are fetched ahead: TetGen lists its tets in no spatial
// order, so their reads are cache misses that only overlap when asked for early.
constexpr size_t lead = 16;

std::string cell_name(CellType t, size_t i) {
  return std::string(name(t)) + " " + std::to_string(i);
}
std::string cell_name(const VolumeMesh& m, long g) {
  const auto [t, i] = cell_of(m, g);
  return cell_name(t, i);
}

std::string face_name(const std::array<int, 4>& c) {
  std::ostringstream s;
  s << "face (" << c[0] << " " << c[1] << " " << c[2];
  if (c[3] >= 0) s << " " << c[3];
  s << ")";
  return s.str();
}

// FNV-1a over 8-byte words of the first n elements of v, in blocks of fixed size hashed on
// threads and then combined in order (the same value for any thread count).
template <class V>
void hash_into(std::uint64_t& h, const V& v, size_t n) {
  const auto* b = reinterpret_cast<const unsigned char*>(v.data());
  const size_t bytes = n * sizeof(typename V::value_type);
  constexpr size_t block = size_t{1} << 20;
  std::vector<std::uint64_t> part(range_count(bytes, block), 0xcbf29ce484222325ull);
  parallel_ranges(bytes, block, [&](size_t k, size_t from, size_t to) {
    std::uint64_t x = part[k];
    size_t i = from;
    for (; i + 8 <= to; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, b + i, 8);
      x = (x ^ w) * 0x100000001b3ull;
    }
    for (; i < to; ++i) x = (x ^ b[i]) * 0x100000001b3ull;
    part[k] = x;
  });
  h = (h ^ bytes) * 0x100000001b3ull;
  for (std::uint64_t x : part) h = (h ^ x) * 0x100000001b3ull;
}

// The earlier part of m as the part saw it: points, cells and listed faces.
std::uint64_t fingerprint(const VolumeMesh& m, const CheckPart& part) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  hash_into(h, m.points, part.points);
  hash_into(h, m.tets, part.cells[0]);
  hash_into(h, m.pyramids, part.cells[1]);
  hash_into(h, m.prisms, part.cells[2]);
  hash_into(h, m.hexes, part.cells[3]);
  hash_into(h, m.tris, part.tris);
  hash_into(h, m.quads, part.quads);
  return h;
}

// 1. Corner Jacobians and divergence-theorem volumes of the cells from `from` on. In fixed
// chunks (threads), combined in order: the same sums and messages for any thread count.
void judge_cells(const VolumeMesh& m, const std::array<size_t, cell_type_count>& from,
                 const Vec3& ref, CheckResult& r) {
  struct Run {
    CellType t;
    size_t b, e;
  };
  std::vector<Run> runs;
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    for (size_t b = from[t]; b < m.count(ct); b += chunk)
      runs.push_back({ct, b, std::min(m.count(ct), b + chunk)});
  }
  struct Part {
    double min_sj = 1, volume = 0;
    std::array<double, 6> by_kind = {2, 2, 2, 2, 2, 2};
    std::vector<std::string> failures;
    void fail(const std::string& s) {
      if (failures.size() < 20) failures.push_back(s);
    }
  };
  const auto& p = m.points;
  const long np = static_cast<long>(p.size());
  std::vector<Part> parts(runs.size());
  parallel_for(runs.size(), [&](size_t k) {
    const Run& run = runs[k];
    Part& part = parts[k];
    const int nn = cell_nodes(run.t);
    const auto& info = m.info[static_cast<int>(run.t)];
    for (size_t i = run.b; i < run.e; ++i) {
      if (i + lead < run.e) {
        const int* w = m.cell(run.t, i + lead);
        for (int j = 0; j < nn; ++j)
          if (w[j] >= 0 && w[j] < np) __builtin_prefetch(&p[w[j]]);
      }
      const int* v = m.cell(run.t, i);
      bool bad_index = false;
      for (int j = 0; j < nn; ++j) bad_index |= v[j] < 0 || v[j] >= np;
      if (bad_index) {
        part.fail(cell_name(run.t, i) + " has a vertex index out of range");
        continue;
      }
      const CornerQuality q = corner_quality(p, run.t, v);
      const double sj = q.min_scaled;
      part.min_sj = std::min(part.min_sj, sj);
      double& kind =
          part.by_kind[static_cast<int>(i < info.size() ? info[i].kind : CellKind::inviscid)];
      kind = std::min(kind, sj);
      if (!(q.min_det > 0))
        part.fail(cell_name(run.t, i) + " has a non-positive corner volume (scaled Jacobian " +
                  std::to_string(sj) + ")");
      part.volume += cell_volume(p, run.t, v, ref);
    }
  });
  for (const Part& part : parts) {
    r.min_scaled_jacobian = std::min(r.min_scaled_jacobian, part.min_sj);
    for (int k = 0; k < 6; ++k)
      r.min_scaled_jacobian_by_kind[k] =
          std::min(r.min_scaled_jacobian_by_kind[k], part.by_kind[k]);
    r.cell_volume += part.volume;
    for (const auto& f : part.failures) r.fail(f);
  }
}

// Listed faces from the given ones on: indices in range.
void judge_listed(const VolumeMesh& m, size_t from_tri, size_t from_quad, CheckResult& r) {
  const size_t np = m.points.size();
  auto judge = [&](const int* v, int n, const char* what) {
    for (int k = 0; k < n; ++k)
      if (v[k] < 0 || static_cast<size_t>(v[k]) >= np) {
        r.fail(std::string("listed boundary ") + what + " has a vertex index out of range");
        return;
      }
  };
  for (size_t i = from_tri; i < m.tris.size(); ++i) judge(m.tris[i].data(), 3, "triangle");
  for (size_t i = from_quad; i < m.quads.size(); ++i) judge(m.quads[i].data(), 4, "quad");
}

// The cells and listed faces added since the part touch its points only where open: what the
// part's judgement assumed (a face it judged can gain no later face).
bool attached_where_open(const VolumeMesh& m, const CheckPart& part) {
  auto open = [&](const int* v, int n) {
    for (int k = 0; k < n; ++k)
      if (v[k] >= 0 && static_cast<size_t>(v[k]) < part.points && !part.open[v[k]]) return false;
    return true;
  };
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    const int nn = cell_nodes(ct);
    const size_t from = part.cells[t], n = m.count(ct) - from;
    std::vector<char> ok(range_count(n, chunk), 1);
    parallel_ranges(n, chunk, [&](size_t c, size_t b, size_t e) {
      bool good = true;
      for (size_t i = from + b; i < from + e && good; ++i) {
        if (i + lead < from + e) {
          const int* w = m.cell(ct, i + lead);
          for (int k = 0; k < nn; ++k)
            if (w[k] >= 0 && static_cast<size_t>(w[k]) < part.points)
              __builtin_prefetch(&part.open[w[k]]);
        }
        good = open(m.cell(ct, i), nn);
      }
      ok[c] = good;
    });
    if (std::find(ok.begin(), ok.end(), 0) != ok.end()) return false;
  }
  for (size_t i = part.tris; i < m.tris.size(); ++i)
    if (!open(m.tris[i].data(), 3)) return false;
  for (size_t i = part.quads; i < m.quads.size(); ++i)
    if (!open(m.quads[i].data(), 4)) return false;
  return true;
}

// 2-3. Conformity and boundary: every face is used by one cell and one listed boundary face,
// or by two cells wound oppositely. With `hand_on`, the groups whose every point is open are
// not judged but handed on. Groups in bucket ranges of about equal face counts (threads),
// combined in order.
void judge_faces(const VolumeMesh& m, const FaceIndex& index, const Vec3& ref,
                 const std::vector<char>* hand_on, CheckPart& acc) {
  const auto& p = m.points;
  struct Faces {
    std::vector<std::array<int, 4>> exposed_quads, exposed_tri_keys;
    std::vector<FaceRef> handed_on;
    double boundary = 0;
    size_t interior = 0, exposed = 0;
    std::vector<std::string> failures;
    void fail(const std::string& s) {
      if (failures.size() < 20) failures.push_back(s);
    }
    void expose(const std::array<int, 4>& c) {
      if (c[3] >= 0)
        exposed_quads.push_back(c);
      else
        exposed_tri_keys.push_back(face_key(c));
    }
  };
  const std::vector<size_t> ranges = index.bucket_ranges(4 * chunk);
  std::vector<Faces> parts(ranges.size() - 1);
  parallel_for(parts.size(), [&](size_t c) {
    Faces& P = parts[c];
    index.for_each_group(
        [&](const FaceRec* f, int count) {
          const FaceRec& a = f[0];
          if (hand_on) {
            bool open = true;
            for (int k = 0; k < a.size(); ++k) open &= (*hand_on)[a.cycle[k]] != 0;
            if (open) {
              for (int k = 0; k < count; ++k)
                P.handed_on.push_back({static_cast<std::int32_t>(f[k].owner), f[k].face});
              return;
            }
          }
          int cells = 0, listed = 0;
          for (int k = 0; k < count; ++k) (f[k].owner >= 0 ? cells : listed)++;
          if (cells == 2 && listed == 0) {
            ++P.interior;
            if (!opposite(f[0].cycle, f[1].cycle))
              P.fail(face_name(a.cycle) + " shared by " + cell_name(m, f[0].owner) + " and " +
                     cell_name(m, f[1].owner) + " is not wound oppositely (overlap or twist)");
          } else if (cells == 1 && listed == 1) {
            ++P.exposed;
            P.expose(a.cycle);
            const FaceRec& b = f[1];
            if (!opposite(a.cycle, b.cycle))
              P.fail("boundary " + face_name(b.cycle) + " is not wound into the domain");
            P.boundary -= face_volume(p, b.cycle.data(), b.size(), ref);
          } else if (cells == 1 && listed == 0) {
            P.fail("exposed " + face_name(a.cycle) + " of " + cell_name(m, a.owner) +
                   " is not a listed boundary face (boundary not closed)");
            P.expose(a.cycle);
          } else if (cells == 0) {
            P.fail("listed boundary " + face_name(a.cycle) + " belongs to no cell" +
                   (listed > 1 ? " and is listed twice" : ""));
          } else if (cells == 2) {
            P.fail("listed boundary " + face_name(a.cycle) + " is an interior face");
          } else {
            P.fail(face_name(a.cycle) + " is used by " + std::to_string(cells) + " cells");
          }
        },
        ranges[c], ranges[c + 1]);
  });
  CheckResult& r = acc.result;
  for (const Faces& P : parts) {
    r.interior_faces += P.interior, r.exposed_faces += P.exposed, r.boundary_volume += P.boundary;
    acc.exposed_quads.insert(acc.exposed_quads.end(), P.exposed_quads.begin(),
                             P.exposed_quads.end());
    acc.exposed_tri_keys.insert(acc.exposed_tri_keys.end(), P.exposed_tri_keys.begin(),
                                P.exposed_tri_keys.end());
    acc.handed_on.insert(acc.handed_on.end(), P.handed_on.begin(), P.handed_on.end());
    for (const auto& f : P.failures) r.fail(f);
  }
}

// Points finite; their bounding box.
bool judge_points(const VolumeMesh& m, size_t from, Vec3& lo, Vec3& hi, CheckResult& r) {
  for (size_t i = from; i < m.points.size(); ++i) {
    const Vec3& x = m.points[i];
    if (!finite(x)) {
      r.fail("non-finite point coordinate (point " + std::to_string(i) + ")");
      return false;
    }
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return true;
}

// The earlier part's handed-on faces in the numbering of the complete mesh.
std::vector<FaceRef> renumbered(const VolumeMesh& m, const CheckPart& part) {
  std::array<long, cell_type_count> was{}, now{};
  for (int t = 1; t < cell_type_count; ++t) {
    was[t] = was[t - 1] + static_cast<long>(part.cells[t - 1]);
    now[t] = now[t - 1] + static_cast<long>(m.count(static_cast<CellType>(t - 1)));
  }
  std::vector<FaceRef> out;
  out.reserve(part.handed_on.size());
  for (FaceRef f : part.handed_on) {
    if (f.id >= 0) {
      int t = cell_type_count - 1;
      while (f.id < was[t]) --t;
      f.id = static_cast<std::int32_t>(f.id - was[t] + now[t]);
    } else if (static_cast<size_t>(-f.id - 1) >= part.tris) {
      f.id = -static_cast<std::int32_t>(m.tris.size() + (-f.id - 1 - part.tris) + 1);
    }
    out.push_back(f);
  }
  return out;
}

// The faces of the tets appended after the part that part.tet_neighbours pairs, verified; the
// rest (no neighbour claimed) are added to `unpaired` to be judged with the boundary. False when
// the claims do not fit (cells of other types appended too, or a claim that fails).
bool pair_by_neighbours(const VolumeMesh& m, const CheckPart& part, std::vector<FaceRef>& unpaired,
                        size_t& pairs) {
  const size_t first = part.cells[0], n = m.tets.size() - std::min(first, m.tets.size());
  const auto& nb = part.tet_neighbours;
  if (n == 0 || nb.size() != n) return false;
  for (int t = 1; t < cell_type_count; ++t)
    if (m.count(static_cast<CellType>(t)) != part.cells[t]) return false;
  // The local face of a tet opposite each corner.
  const auto& F = faces(CellType::tet);
  std::array<int, 4> across{};
  for (int f = 0; f < 4; ++f) across[6 - F[f][0] - F[f][1] - F[f][2]] = f;
  auto cycle = [&](size_t i, int f) {
    const auto& v = m.tets[first + i];
    return std::array<int, 4>{v[F[f][0]], v[F[f][1]], v[F[f][2]], -1};
  };
  // A claim of tet i on j > i ("up") is verified here, with j's one claim back; a claim on j < i
  // ("down") only counted. A tet claims each neighbour once, so distinct up claims have distinct
  // claims back: as many down claims as verified up ones means every down claim is one of them
  // (each neighbour's data is read once per pair, the reads that miss the cache).
  struct Part {
    std::vector<FaceRef> unpaired;
    size_t up = 0, down = 0;
    bool ok = true;
  };
  std::vector<Part> parts(range_count(n, chunk));
  parallel_ranges(n, chunk, [&](size_t c, size_t b, size_t e) {
    Part& P = parts[c];
    for (size_t i = b; i < e && P.ok; ++i) {
      if (i + lead < e)
        for (int j : nb[i + lead])
          if (static_cast<size_t>(j) > i + lead && static_cast<size_t>(j) < n)
            __builtin_prefetch(&nb[j]), __builtin_prefetch(&m.tets[first + j]);
      for (int k = 0; k < 4; ++k) {
        const int j = nb[i][k];
        if (j < 0) {
          P.unpaired.push_back(
              {static_cast<std::int32_t>(first + i), static_cast<std::int32_t>(across[k])});
          continue;
        }
        bool again = false;
        for (int q = 0; q < k; ++q) again |= nb[i][q] == j;
        if (again || static_cast<size_t>(j) >= n || static_cast<size_t>(j) == i) {
          P.ok = false;
          break;
        }
        if (static_cast<size_t>(j) < i) {
          ++P.down;
          continue;
        }
        int back = -1, claims = 0;
        for (int q = 0; q < 4; ++q)
          if (nb[j][q] == static_cast<int>(i)) back = q, ++claims;
        if (claims != 1 || !opposite(cycle(i, across[k]), cycle(j, across[back]))) {
          P.ok = false;
          break;
        }
        ++P.up;
      }
    }
  });
  size_t up = 0, down = 0;
  for (const Part& P : parts) {
    if (!P.ok) return false;
    up += P.up, down += P.down;
  }
  if (up != down) return false;
  for (const Part& P : parts) unpaired.insert(unpaired.end(), P.unpaired.begin(), P.unpaired.end());
  pairs = up;
  return true;
}

// 6. A symmetry patch is a plane of its axis: every point of its faces has the coordinate of its
// first (exactly: solvers project onto it, and OpenFOAM's symmetryPlane must be planar).
void judge_symmetry(const VolumeMesh& m, CheckResult& r) {
  for (const BoundaryTag& t : m.tags) {
    const int a = symmetry_axis(t.kind);
    if (a < 0) continue;
    bool first = true;
    double value = 0;
    size_t off = 0;
    Vec3 worst = Vec3::Zero();
    auto judge = [&](const int* v, int n) {
      for (int k = 0; k < n; ++k) {
        const Vec3& p = m.points[v[k]];
        if (first) value = p[a], first = false;
        if (p[a] != value && off++ == 0) worst = p;
      }
    };
    for (size_t f = 0; f < m.tris.size(); ++f)
      if (m.tri_tags[f] == t.id) judge(m.tris[f].data(), 3);
    for (size_t f = 0; f < m.quads.size(); ++f)
      if (m.quad_tags[f] == t.id) judge(m.quads[f].data(), 4);
    if (off)
      r.fail("symmetry patch " + t.name + " is not a plane " + std::string(1, 'x' + a) + "=" +
             std::to_string(value) + ": " + std::to_string(off) +
             " of its face corners are off "
             "it, e.g. " +
             to_string(worst));
  }
}

// The ids of the wall's boundary tags.
std::vector<int> wall_tags(const VolumeMesh& m) {
  std::vector<int> ids;
  for (const auto& t : m.tags)
    if (t.kind == BoundaryKind::wall) ids.push_back(t.id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::uint64_t surface_hash(const std::vector<std::array<Vec3, 3>>& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  hash_into(h, s, s.size());
  return h;
}

// 5. The listed wall faces equal the input triangles, corners welded on a lattice of step tol.
void judge_wall(const VolumeMesh& m, const std::vector<std::array<Vec3, 3>>& surface, double tol,
                CheckResult& r) {
  const auto& p = m.points;
  auto q = [&](const Vec3& x) {
    return std::array<long long, 3>{std::llround(x.x() / tol), std::llround(x.y() / tol),
                                    std::llround(x.z() / tol)};
  };
  using TriKey = std::array<std::array<long long, 3>, 3>;
  auto key = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    TriKey k = {q(a), q(b), q(c)};
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<TriKey> wall, input;
  // Looked up by binary search: a file may list any number of tags.
  const std::vector<int> walls = wall_tags(m);
  auto is_wall = [&](int tag) { return std::binary_search(walls.begin(), walls.end(), tag); };
  for (size_t i = 0; i < m.tris.size(); ++i)
    if (is_wall(m.tri_tags[i]))
      wall.push_back(key(p[m.tris[i][0]], p[m.tris[i][1]], p[m.tris[i][2]]));
  for (size_t i = 0; i < m.quads.size(); ++i)
    if (is_wall(m.quad_tags[i])) r.fail("wall has a quad face; the input has none");
  for (const auto& t : surface) input.push_back(key(t[0], t[1], t[2]));
  std::sort(wall.begin(), wall.end());
  std::sort(input.begin(), input.end());
  if (wall != input) {
    std::vector<TriKey> diff;
    std::set_symmetric_difference(wall.begin(), wall.end(), input.begin(), input.end(),
                                  std::back_inserter(diff));
    r.fail("wall faces differ from the input surface: " + std::to_string(wall.size()) +
           " wall vs " + std::to_string(input.size()) + " input triangles, " +
           std::to_string(diff.size()) + " unmatched");
  }
}

}  // namespace

CheckPart check_first(const VolumeMesh& m, std::vector<char> open, const CheckOptions& opt) {
  CheckPart part;
  part.started = true;
  for (int t = 0; t < cell_type_count; ++t) part.cells[t] = m.count(static_cast<CellType>(t));
  part.tris = m.tris.size(), part.quads = m.quads.size(), part.points = m.points.size();
  // Points no cell or listed face uses yet are open too: nothing of the part surrounds them.
  open.resize(part.points, 0);
  std::vector<char> used(part.points, 0);
  auto use = [&](const int* v, int n) {
    for (int k = 0; k < n; ++k)
      if (v[k] >= 0 && static_cast<size_t>(v[k]) < part.points) used[v[k]] = 1;
  };
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    for (size_t i = 0; i < m.count(ct); ++i) use(m.cell(ct, i), cell_nodes(ct));
  }
  for (const auto& t : m.tris) use(t.data(), 3);
  for (const auto& q : m.quads) use(q.data(), 4);
  for (size_t v = 0; v < part.points; ++v) open[v] |= !used[v];
  part.open = std::move(open);
  CheckResult& r = part.result;
  if (!judge_points(m, 0, part.lo, part.hi, r)) return part;
  part.ref = m.points.empty() ? Vec3::Zero() : Vec3(0.5 * (part.lo + part.hi));
  part.fingerprint = fingerprint(m, part);
  if (opt.surface) {  // its failures kept apart: check_rest reports them after its own
    CheckResult wall;
    judge_wall(m, *opt.surface, opt.surface_tolerance * (part.hi - part.lo).norm(), wall);
    part.wall_judged = true;
    part.wall_failures = wall.failures;
    part.wall_tags = wall_tags(m);
    part.surface_hash = surface_hash(*opt.surface);
    part.surface_tolerance = opt.surface_tolerance;
  }
  judge_cells(m, {}, part.ref, r);
  if (!r.ok) return part;
  judge_listed(m, 0, 0, r);
  if (!r.ok) return part;
  // The index in slabs of the vertex ids: this runs beside TetGen, where the slabs' extra passes
  // over the cells are hidden and the index's memory (4 bytes a face, 8 a point) adds to TetGen's.
  const long np = static_cast<long>(part.points);
  for (int s = 0; s < first_slabs; ++s) {
    FaceSelection sel;
    sel.lowest = {np * s / first_slabs, np * (s + 1) / first_slabs};
    judge_faces(m, FaceIndex(m, sel), part.ref, &part.open, part);
  }
  return part;
}

// The mesh m grew from the part's: nothing removed, the part's points, cells and listed faces
// unchanged, and the new ones attached where the part left points open.
bool grew_from(const VolumeMesh& m, const CheckPart& part) {
  for (int t = 0; t < cell_type_count; ++t)
    if (m.count(static_cast<CellType>(t)) < part.cells[t]) return false;
  return m.tris.size() >= part.tris && m.quads.size() >= part.quads &&
         m.points.size() >= part.points && fingerprint(m, part) == part.fingerprint &&
         attached_where_open(m, part);
}

CheckResult check_rest(const VolumeMesh& m, CheckPart part, const CheckOptions& opt) {
  // Where the mesh did not grow as the part assumed, the whole mesh is checked.
  if (part.started && !grew_from(m, part)) part = CheckPart{};
  if (part.started && !part.result.ok) return part.result;
  CheckResult& r = part.result;
  if (m.cell_count() == 0) r.fail("mesh has no cells");
  Vec3 lo = part.lo, hi = part.hi;
  if (!judge_points(m, part.points, lo, hi, r)) return r;
  const Vec3 ref = part.started       ? part.ref
                   : m.points.empty() ? Vec3::Zero()
                                      : Vec3(0.5 * (lo + hi));

  judge_cells(m, part.cells, ref, r);
  if (!r.ok) return r;
  judge_listed(m, part.tris, part.quads, r);
  if (!r.ok) return r;
  std::vector<FaceRef> extra = renumbered(m, part);
  FaceSelection sel;
  sel.from = part.cells, sel.from_tri = part.tris, sel.from_quad = part.quads;
  size_t pairs = 0;
  const bool paired = part.started && pair_by_neighbours(m, part, extra, pairs);
  if (paired) {  // the appended cells' faces are paired or among the extra ones
    for (int t = 0; t < cell_type_count; ++t) sel.from[t] = m.count(static_cast<CellType>(t));
    sel.buckets = extra.size() + 1;
  }
  sel.extra = &extra;
  judge_faces(m, FaceIndex(m, sel), ref, nullptr, part);
  r.interior_faces += pairs;
  r.neighbour_pairs = pairs;

  // An exposed quad against two exposed triangles is the non-conformal interface of Fig. 3.
  auto& tri_keys = part.exposed_tri_keys;
  std::sort(tri_keys.begin(), tri_keys.end());
  for (const auto& q : part.exposed_quads) {
    for (int s = 0; s < 2; ++s) {
      auto t1 = face_key({q[s], q[s + 1], q[(s + 2) % 4], -1});
      auto t2 = face_key({q[s], q[(s + 2) % 4], q[(s + 3) % 4], -1});
      if (std::binary_search(tri_keys.begin(), tri_keys.end(), t1) &&
          std::binary_search(tri_keys.begin(), tri_keys.end(), t2))
        r.fail("quad " + face_name(q) + " faces two triangles (non-conformal interface)");
    }
  }

  // 4. Volume balance.
  double scale = std::max(std::abs(r.cell_volume), std::abs(r.boundary_volume));
  if (!(std::abs(r.cell_volume - r.boundary_volume) <= opt.volume_tolerance * scale))
    r.fail("cell volumes sum to " + std::to_string(r.cell_volume) + " but the boundary encloses " +
           std::to_string(r.boundary_volume));
  // A fault where the neighbour claims were used: judged again as a whole, for the same messages
  // as check_mesh (the claims only save work, they never decide).
  if (paired && !r.ok) return check_rest(m, CheckPart{}, opt);

  // 5. Wall faces equal the input triangles (after welding within the tolerance).
  if (opt.surface) {
    const std::vector<int> tags = wall_tags(m);
    if (part.wall_judged && lo == part.lo && hi == part.hi && tags == part.wall_tags &&
        m.tris.size() == part.tris && m.quads.size() == part.quads &&
        opt.surface_tolerance == part.surface_tolerance &&
        surface_hash(*opt.surface) == part.surface_hash) {
      for (const auto& f : part.wall_failures) r.fail(f);
    } else {
      judge_wall(m, *opt.surface, opt.surface_tolerance * (hi - lo).norm(), r);
    }
  }
  judge_symmetry(m, r);
  return r;
}

CheckResult check_cells(const VolumeMesh& m) {
  CheckResult r;
  judge_cells(m, {}, Vec3::Zero(), r);
  return r;
}

CheckResult check_mesh(const VolumeMesh& m, const CheckOptions& opt) {
  return check_rest(m, CheckPart{}, opt);
}

}  // namespace prismesh
