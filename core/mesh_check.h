// prismesh — the project's own validator (`prismesh check`, and `run` before every write):
// corner Jacobians of every element, face conformity, closed boundary = listed boundary faces,
// cell volumes = enclosed volume, and optionally wall faces = input surface triangles.
#pragma once
#include <string>
#include <vector>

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
  double cell_volume = 0;
  double boundary_volume = 0;
  size_t exposed_faces = 0;
  size_t interior_faces = 0;
  void fail(const std::string& s) {
    ok = false;
    if (failures.size() < 20) failures.push_back(s);
  }
};

CheckResult check_mesh(const VolumeMesh& m, const CheckOptions& opt = {});

}  // namespace prismesh
