// prismesh — the quality figures a CFD user reads, by OpenFOAM's definitions so they compare
// with checkMesh (primitiveMeshTools): face centres and areas by triangles about the points'
// mean, cell centres and volumes by pyramids on the faces about the face centres' mean;
// non-orthogonality, the angle between a face's area and the line of its two cell centres
// (internal faces; the mean is the angle of the mean cosine, as checkMesh's); skewness, the
// distance of the face centre from that line's crossing of the face, over the larger of 0.2 of the
// centres' distance and the face's extent that way (boundary faces against a mirror cell, 0.4);
// aspect ratio, the larger of the widest over the narrowest Cartesian projection of the cell's
// faces and their total area over a cube's of the same volume. Also the volume ratio across faces,
// overall and where layer cells meet the fill, and the validator's smallest scaled corner
// Jacobian (volume_mesh.h).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/volume_mesh.h"

namespace prismesh {

struct QualityFigures {
  double max_aspect = 0, max_non_orthogonality = 0, mean_non_orthogonality = 0;
  double max_skewness = 0, max_volume_ratio = 1, min_scaled_jacobian = 1;
  long aspect_above_1000 = 0, non_orthogonal_above_70 = 0, skewness_above_4 = 0;
};

struct MeshQuality {
  QualityFigures all;
  std::array<QualityFigures, cell_type_count> by_type;  // faces count for both their cells
  double max_volume_ratio_layer_fill = 1;  // across faces between a layer cell and a fill tet
  // Histograms: non-orthogonality in 10-degree bins, skewness in [0, .5, 1, 2, 4, inf), aspect
  // in [1, 10, 100, 1000, 1e4, inf).
  std::array<long, 9> non_orthogonality_bins{};
  std::array<long, 5> skewness_bins{};
  std::array<long, 5> aspect_bins{};
  // Where the worst of each is: "prism (layer 3, layer) at (x, y, z)".
  std::string worst_aspect, worst_non_orthogonality, worst_skewness, worst_scaled_jacobian;
};

MeshQuality mesh_quality(const VolumeMesh& m);
Json quality_json(const MeshQuality& q);
// One line: "max aspect A, non-orthogonality max N mean M deg, max skewness S, ...".
std::string quality_line(const MeshQuality& q);

}  // namespace prismesh
