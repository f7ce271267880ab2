// prismesh — OpenFOAM's quality figures.
#include "core/mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/face_index.h"
#include "core/parallel.h"
#include "core/poly_faces.h"

namespace prismesh {
namespace {

constexpr double tiny = 1e-300;

struct FaceGeometry {
  std::vector<Vec3> centre, area;
};

// OpenFOAM's face centres and area vectors: a triangle's own; a quad by the four triangles
// about its points' mean, the centre weighted by their areas.
FaceGeometry face_geometry(const VolumeMesh& m, const std::vector<PolyFace>& faces) {
  FaceGeometry g{std::vector<Vec3>(faces.size()), std::vector<Vec3>(faces.size())};
  parallel_for(faces.size(), [&](size_t i) {
    const PolyFace& f = faces[i];
    const int n = f.size();
    if (n == 3) {
      const Vec3 &a = m.points[f.cycle[0]], &b = m.points[f.cycle[1]], &c = m.points[f.cycle[2]];
      g.centre[i] = (a + b + c) / 3;
      g.area[i] = 0.5 * (b - a).cross(c - a);
      return;
    }
    Vec3 mean = Vec3::Zero();
    for (int k = 0; k < n; ++k) mean += m.points[f.cycle[k]] / n;
    Vec3 sum_n = Vec3::Zero(), sum_ac = Vec3::Zero();
    double sum_a = 0;
    for (int k = 0; k < n; ++k) {
      const Vec3 &p = m.points[f.cycle[k]], &q = m.points[f.cycle[(k + 1) % n]];
      const Vec3 normal = (q - p).cross(mean - p);
      const double a = normal.norm();
      sum_n += normal, sum_a += a, sum_ac += a * (p + q + mean);
    }
    g.centre[i] = sum_a < tiny ? mean : sum_ac / (3 * sum_a);
    g.area[i] = 0.5 * sum_n;
  });
  return g;
}

// OpenFOAM's cell centres and volumes: pyramids on the faces about the mean of the face centres.
void cell_geometry(const std::vector<PolyFace>& faces, const FaceGeometry& g, size_t cells,
                   std::vector<Vec3>& centre, std::vector<double>& volume) {
  std::vector<Vec3> estimate(cells, Vec3::Zero());
  std::vector<int> count(cells, 0);
  for (size_t i = 0; i < faces.size(); ++i) {
    estimate[faces[i].owner] += g.centre[i], ++count[faces[i].owner];
    if (faces[i].neighbour >= 0)
      estimate[faces[i].neighbour] += g.centre[i], ++count[faces[i].neighbour];
  }
  for (size_t c = 0; c < cells; ++c) estimate[c] /= std::max(count[c], 1);
  centre.assign(cells, Vec3::Zero());
  volume.assign(cells, 0);
  auto add = [&](int c, size_t i, double pyr3) {
    centre[c] += pyr3 * (0.75 * g.centre[i] + 0.25 * estimate[c]);
    volume[c] += pyr3;
  };
  for (size_t i = 0; i < faces.size(); ++i) {
    const int o = faces[i].owner, n = faces[i].neighbour;
    add(o, i, g.area[i].dot(g.centre[i] - estimate[o]));
    if (n >= 0) add(n, i, g.area[i].dot(estimate[n] - g.centre[i]));
  }
  for (size_t c = 0; c < cells; ++c) {
    centre[c] = std::abs(volume[c]) > tiny ? Vec3(centre[c] / volume[c]) : estimate[c];
    volume[c] /= 3;
  }
}

double skewness(const VolumeMesh& m, const PolyFace& f, const Vec3& fc, const Vec3& s,
                const Vec3& own, const Vec3* nei) {
  const Vec3 cpf = fc - own;
  Vec3 d;
  double floor;
  if (nei) {
    d = *nei - own, floor = 0.2;
  } else {
    const Vec3 normal = s / (s.norm() + tiny);
    d = normal * normal.dot(cpf), floor = 0.4;
  }
  const Vec3 sv = cpf - (s.dot(cpf) / (s.dot(d) + tiny)) * d;
  const Vec3 sv_hat = sv / (sv.norm() + tiny);
  double fd = floor * d.norm() + tiny;
  for (int k = 0; k < f.size(); ++k)
    fd = std::max(fd, std::abs(sv_hat.dot(m.points[f.cycle[k]] - fc)));
  return sv.norm() / fd;
}

std::string where(const VolumeMesh& m, long cell, const Vec3& at) {
  const auto [t, i] = cell_of(m, cell);
  const CellInfo info =
      i < m.info[static_cast<int>(t)].size() ? m.info[static_cast<int>(t)][i] : CellInfo{};
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s (%s, layer %d) at (%.6g, %.6g, %.6g)", name(t),
                name(info.kind), info.layer, at.x(), at.y(), at.z());
  return buf;
}

template <size_t N>
void bin(std::array<long, N>& bins, double x, const std::array<double, N - 1>& edges) {
  size_t k = 0;
  while (k < N - 1 && x >= edges[k]) ++k;
  ++bins[k];
}

// One range of faces' share of the figures, merged in range order (so the worst found first
// stays the worst on ties, as on one thread).
struct Partial {
  MeshQuality q;
  double worst_orth = -1, worst_skew = -1;
  double sum_cos = 0;
  long internal = 0;
  std::array<double, cell_type_count> type_cos{};
  std::array<long, cell_type_count> type_faces{};
};

void merge(QualityFigures& a, const QualityFigures& b) {
  a.max_aspect = std::max(a.max_aspect, b.max_aspect);
  a.max_non_orthogonality = std::max(a.max_non_orthogonality, b.max_non_orthogonality);
  a.max_skewness = std::max(a.max_skewness, b.max_skewness);
  a.max_volume_ratio = std::max(a.max_volume_ratio, b.max_volume_ratio);
  a.min_scaled_jacobian = std::min(a.min_scaled_jacobian, b.min_scaled_jacobian);
  a.aspect_above_1000 += b.aspect_above_1000;
  a.non_orthogonal_above_70 += b.non_orthogonal_above_70;
  a.skewness_above_4 += b.skewness_above_4;
}

void merge(Partial& a, const Partial& b) {
  merge(a.q.all, b.q.all);
  for (int t = 0; t < cell_type_count; ++t) merge(a.q.by_type[t], b.q.by_type[t]);
  a.q.max_volume_ratio_layer_fill =
      std::max(a.q.max_volume_ratio_layer_fill, b.q.max_volume_ratio_layer_fill);
  for (size_t k = 0; k < a.q.non_orthogonality_bins.size(); ++k)
    a.q.non_orthogonality_bins[k] += b.q.non_orthogonality_bins[k];
  for (size_t k = 0; k < a.q.skewness_bins.size(); ++k)
    a.q.skewness_bins[k] += b.q.skewness_bins[k];
  if (b.worst_orth > a.worst_orth)
    a.worst_orth = b.worst_orth, a.q.worst_non_orthogonality = b.q.worst_non_orthogonality;
  if (b.worst_skew > a.worst_skew)
    a.worst_skew = b.worst_skew, a.q.worst_skewness = b.q.worst_skewness;
  a.sum_cos += b.sum_cos, a.internal += b.internal;
  for (int t = 0; t < cell_type_count; ++t)
    a.type_cos[t] += b.type_cos[t], a.type_faces[t] += b.type_faces[t];
}

struct Cells {
  std::vector<Vec3> centre;
  std::vector<double> volume;
  std::vector<int> type;
  std::vector<char> fill;  // an inviscid (TetGen) cell
};

// Faces [b, e): skewness (all), non-orthogonality and volume ratio (internal).
void face_figures(const VolumeMesh& m, const std::vector<PolyFace>& faces, const FaceGeometry& g,
                  const Cells& c, size_t b, size_t e, Partial& p) {
  MeshQuality& q = p.q;
  auto both = [&](int a, int n, auto fn) {
    fn(q.all);
    fn(q.by_type[c.type[a]]);
    if (n >= 0 && c.type[n] != c.type[a]) fn(q.by_type[c.type[n]]);
  };
  for (size_t i = b; i < e; ++i) {
    const PolyFace& f = faces[i];
    const Vec3* nei = f.neighbour >= 0 ? &c.centre[f.neighbour] : nullptr;
    const double skew = skewness(m, f, g.centre[i], g.area[i], c.centre[f.owner], nei);
    bin(q.skewness_bins, skew, {0.5, 1, 2, 4});
    both(f.owner, f.neighbour, [&](QualityFigures& x) {
      x.max_skewness = std::max(x.max_skewness, skew), x.skewness_above_4 += skew > 4;
    });
    if (skew > p.worst_skew) p.worst_skew = skew, q.worst_skewness = where(m, f.owner, g.centre[i]);
    if (!nei) continue;
    const Vec3 d = *nei - c.centre[f.owner];
    const double cos_a =
        std::clamp(d.dot(g.area[i]) / (d.norm() * g.area[i].norm() + tiny), -1.0, 1.0);
    const double deg = std::acos(cos_a) * 180 / M_PI;
    const double vo = c.volume[f.owner], vn = c.volume[f.neighbour];
    const double ratio = std::max(vo, vn) / std::max(std::min(vo, vn), tiny);
    bin(q.non_orthogonality_bins, deg, {10, 20, 30, 40, 50, 60, 70, 80});
    p.sum_cos += cos_a, ++p.internal;
    both(f.owner, f.neighbour, [&](QualityFigures& x) {
      x.max_non_orthogonality = std::max(x.max_non_orthogonality, deg);
      x.non_orthogonal_above_70 += deg > 70;
      x.max_volume_ratio = std::max(x.max_volume_ratio, ratio);
    });
    for (int k : {f.owner, f.neighbour}) p.type_cos[c.type[k]] += cos_a, ++p.type_faces[c.type[k]];
    if (c.fill[f.owner] != c.fill[f.neighbour])
      q.max_volume_ratio_layer_fill = std::max(q.max_volume_ratio_layer_fill, ratio);
    if (deg > p.worst_orth)
      p.worst_orth = deg, q.worst_non_orthogonality = where(m, f.owner, g.centre[i]);
  }
}

// The aspect ratio of every cell, from the sums of its faces' Cartesian area projections.
void aspect_figures(const VolumeMesh& m, const std::vector<PolyFace>& faces, const FaceGeometry& g,
                    const Cells& c, MeshQuality& q) {
  const size_t cells = c.volume.size();
  std::vector<Vec3> projected(cells, Vec3::Zero());
  for (size_t i = 0; i < faces.size(); ++i) {
    projected[faces[i].owner] += g.area[i].cwiseAbs();
    if (faces[i].neighbour >= 0) projected[faces[i].neighbour] += g.area[i].cwiseAbs();
  }
  double worst = -1;
  for (size_t k = 0; k < cells; ++k) {
    const Vec3& s = projected[k];
    const double aspect = std::max(s.maxCoeff() / (s.minCoeff() + tiny),
                                   s.sum() / 6 / std::pow(std::max(c.volume[k], tiny), 2.0 / 3));
    bin(q.aspect_bins, aspect, {10, 100, 1000, 1e4});
    for (QualityFigures* x : {&q.all, &q.by_type[c.type[k]]})
      x->max_aspect = std::max(x->max_aspect, aspect), x->aspect_above_1000 += aspect > 1000;
    if (aspect > worst)
      worst = aspect, q.worst_aspect = where(m, static_cast<long>(k), c.centre[k]);
  }
}

// The smallest scaled corner Jacobian per type and of all, and where the smallest is.
void jacobian_figures(const VolumeMesh& m, const Cells& c, MeshQuality& q) {
  constexpr size_t chunk = 1 << 15;
  double worst = 2;
  long worst_cell = -1;
  size_t first = 0;  // the type's first cell in the mesh's order
  for (int t = 0; t < cell_type_count; ++t) {
    const CellType ct = static_cast<CellType>(t);
    const size_t n = m.count(ct);
    std::vector<std::pair<double, size_t>> part(range_count(n, chunk), {2.0, 0});
    parallel_ranges(n, chunk, [&](size_t r, size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) {
        const double s = min_scaled_jacobian(m.points, ct, m.cell(ct, i));
        if (s < part[r].first) part[r] = {s, i};
      }
    });
    for (const auto& [s, i] : part) {
      q.by_type[t].min_scaled_jacobian = std::min(q.by_type[t].min_scaled_jacobian, s);
      q.all.min_scaled_jacobian = std::min(q.all.min_scaled_jacobian, s);
      if (s < worst) worst = s, worst_cell = static_cast<long>(first + i);
    }
    first += n;
  }
  if (worst_cell >= 0) q.worst_scaled_jacobian = where(m, worst_cell, c.centre[worst_cell]);
}

double mean_angle(double sum_cos, long n) {  // checkMesh's "average": the mean cosine's angle
  return n ? std::acos(std::clamp(sum_cos / n, -1.0, 1.0)) * 180 / M_PI : 0.0;
}

}  // namespace

MeshQuality mesh_quality(const VolumeMesh& m) {
  const std::vector<PolyFace> faces = poly_faces(m, false);
  const FaceGeometry g = face_geometry(m, faces);
  Cells c;
  const size_t cells = m.cell_count();
  cell_geometry(faces, g, cells, c.centre, c.volume);
  c.type.resize(cells), c.fill.resize(cells);
  size_t k = 0;
  for (int t = 0; t < cell_type_count; ++t)
    for (size_t i = 0; i < m.count(static_cast<CellType>(t)); ++i, ++k) {
      c.type[k] = t;
      c.fill[k] = i >= m.info[t].size() || m.info[t][i].kind == CellKind::inviscid;
    }
  constexpr size_t chunk = 1 << 16;
  std::vector<Partial> parts(range_count(faces.size(), chunk));
  parallel_ranges(faces.size(), chunk, [&](size_t r, size_t b, size_t e) {
    face_figures(m, faces, g, c, b, e, parts[r]);
  });
  Partial all;
  for (const Partial& p : parts) merge(all, p);
  MeshQuality q = all.q;
  q.all.mean_non_orthogonality = mean_angle(all.sum_cos, all.internal);
  for (int t = 0; t < cell_type_count; ++t)
    q.by_type[t].mean_non_orthogonality = mean_angle(all.type_cos[t], all.type_faces[t]);
  aspect_figures(m, faces, g, c, q);
  jacobian_figures(m, c, q);
  return q;
}

namespace {

Json figures_json(const QualityFigures& f) {
  Json j = Json::object();
  j["max_aspect_ratio"] = Json(f.max_aspect);
  j["aspect_ratio_above_1000"] = Json(f.aspect_above_1000);
  j["max_non_orthogonality_deg"] = Json(f.max_non_orthogonality);
  j["mean_non_orthogonality_deg"] = Json(f.mean_non_orthogonality);
  j["non_orthogonality_above_70"] = Json(f.non_orthogonal_above_70);
  j["max_skewness"] = Json(f.max_skewness);
  j["skewness_above_4"] = Json(f.skewness_above_4);
  j["max_volume_ratio"] = Json(f.max_volume_ratio);
  j["min_scaled_jacobian"] = Json(f.min_scaled_jacobian);
  return j;
}

template <size_t N>
Json bins_json(const std::array<long, N>& b) {
  Json j = Json::array();
  for (long x : b) j.push_back(Json(x));
  return j;
}

}  // namespace

Json quality_json(const MeshQuality& q) {
  Json j = figures_json(q.all);
  Json& t = j["by_type"];
  t = Json::object();
  for (int k = 0; k < cell_type_count; ++k)
    t[name(static_cast<CellType>(k))] = figures_json(q.by_type[k]);
  j["max_volume_ratio_layer_fill"] = Json(q.max_volume_ratio_layer_fill);
  j["non_orthogonality_histogram_10deg"] = bins_json(q.non_orthogonality_bins);
  j["skewness_histogram_0.5_1_2_4"] = bins_json(q.skewness_bins);
  j["aspect_ratio_histogram_10_100_1000_1e4"] = bins_json(q.aspect_bins);
  j["worst_aspect_ratio"] = q.worst_aspect;
  j["worst_non_orthogonality"] = q.worst_non_orthogonality;
  j["worst_skewness"] = q.worst_skewness;
  j["worst_scaled_jacobian"] = q.worst_scaled_jacobian;
  return j;
}

std::string quality_line(const MeshQuality& q) {
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "max aspect ratio %.4g (%ld above 1000), non-orthogonality max %.4g mean %.4g deg "
                "(%ld above 70), max skewness %.4g (%ld above 4), max volume ratio %.4g, min "
                "scaled Jacobian %.4g",
                q.all.max_aspect, q.all.aspect_above_1000, q.all.max_non_orthogonality,
                q.all.mean_non_orthogonality, q.all.non_orthogonal_above_70, q.all.max_skewness,
                q.all.skewness_above_4, q.all.max_volume_ratio, q.all.min_scaled_jacobian);
  return buf;
}

}  // namespace prismesh
