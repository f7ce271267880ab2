// prismesh — the project's own validator (`prismesh check`, and `run` before every write):
// corner Jacobians of every element, face conformity, closed boundary = listed boundary faces,
// cell volumes = enclosed volume, optionally wall faces = input surface triangles, and every
// symmetry patch exactly planar.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/face_index.h"
#include "core/volume_mesh.h"

namespace prismesh {

struct CheckOptions {
  double volume_tolerance = 1e-9;                             // relative
  const std::vector<std::array<Vec3, 3>>* surface = nullptr;  // input wall triangles, if given
  double surface_tolerance = 1e-9;  // relative to the bounding-box diagonal
};

struct CheckResult {
  bool ok = true;
  std::vector<std::string> failures;  // one line each
  double min_scaled_jacobian = 1;
  std::array<double, 6> min_scaled_jacobian_by_kind = {2, 2, 2, 2, 2, 2};  // CellKind; 2: none
  double cell_volume = 0;
  double boundary_volume = 0;
  size_t exposed_faces = 0;
  size_t interior_faces = 0;
  size_t neighbour_pairs = 0;  // interior faces paired by verified neighbour claims (check_rest)
  void fail(const std::string& s) {
    ok = false;
    if (failures.size() < 20) failures.push_back(s);
  }
};

CheckResult check_mesh(const VolumeMesh& m, const CheckOptions& opt = {});
// Just the corner-Jacobian pass of the check: min_scaled_jacobian(_by_kind) of every cell.
CheckResult check_cells(const VolumeMesh& m);

// The same check in two parts, for a mesh that is finished in a second step which only appends
// (TetGen's cells and points after the layers): check_first judges the cells and listed faces
// present now, but hands on the faces whose every point is `open` (where later cells may
// attach; points nothing uses yet are open too); check_rest judges the rest once the mesh is
// complete. Where the mesh did not grow that way (the earlier part changed, by its fingerprint,
// or later cells or faces use its points where not open), check_rest checks the whole mesh
// instead. Same verdicts as check_mesh (opt: the same for both parts).
struct CheckPart {
  bool started = false;
  std::array<size_t, cell_type_count> cells{};  // cells of each type judged
  size_t tris = 0, quads = 0, points = 0;
  std::vector<char> open;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);  // the part's points' extent
  Vec3 ref = Vec3::Zero();                                       // volume reference point
  std::uint64_t fingerprint = 0;
  std::vector<FaceRef> handed_on;  // in the part's numbering
  CheckResult result;              // sums and failures so far
  std::vector<std::array<int, 4>> exposed_quads, exposed_tri_keys;
  // Optional claims about the tets appended after the part (TetGen's -n): per tet, the appended
  // tet opposite each corner (index among the appended ones) or -1. check_rest verifies each
  // claim (the same three vertices, wound the other way, claimed back) and then needs no face
  // index for those faces; where any claim fails it judges the whole mesh without them.
  std::vector<std::array<int, 4>> tet_neighbours;
  // The wall's comparison with opt.surface (5. of the check) when check_first was given one: its
  // failures, for the part's extent, wall tags, listed faces and the input triangles' hash.
  // check_rest reuses it where all of these are still the same.
  bool wall_judged = false;
  std::vector<std::string> wall_failures;
  std::vector<int> wall_tags;
  std::uint64_t surface_hash = 0;
  double surface_tolerance = 0;
};
CheckPart check_first(const VolumeMesh& m, std::vector<char> open, const CheckOptions& opt = {});
CheckResult check_rest(const VolumeMesh& m, CheckPart part, const CheckOptions& opt = {});

}  // namespace prismesh
