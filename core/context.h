// prismesh — the data stages hand on to each other. Each member is written by one stage (named)
// and read by later ones; `has` records which named data exist so a pipeline is checked before
// it runs.
#pragma once
#include <array>
#include <chrono>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/blend_template.h"
#include "core/geometry/intersect.h"
#include "core/growth.h"
#include "core/io/atomic_file.h"
#include "core/json.h"
#include "core/mesh_check.h"
#include "core/progress.h"
#include "core/surface_mesh.h"
#include "core/symmetry_plane.h"
#include "core/volume_mesh.h"

namespace prismesh {

// The farfield boundary: a box, or a sphere (farfield.shape).
struct FarfieldBox {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;  // into `points`, wound into the domain
  double target = 0;                          // TetGen's target length at its points
  // The largest axis-aligned box inside it (the box itself; a sphere's inscribed cube): what
  // must hold the layers, the sizing shells and the regions' points, with their margins.
  Box inner = Box::empty();
  // farfield.split: each triangle's patch (BoundaryKind farfield, inlet or outlet), else empty.
  std::vector<BoundaryKind> part;
  // An input's outer boundary (read_surface.patches): each triangle's patch name, else empty
  // (the patches are named by their kind).
  std::vector<std::string> names;
};

// The outer boundary an input gives (read_surface.patches typed farfield, inlet or outlet),
// checked closed round the wall, for the farfield stage to take in place of its own.
struct InputOuter {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;  // wound out of the region it encloses
  std::vector<BoundaryKind> kind;             // per triangle
  std::vector<std::string> name;              // per triangle: its patch's
};

struct Context {
  // read_surface
  std::string input_path;
  SurfaceMesh surface;                   // wall, normals into the fluid
  std::vector<std::string> patch_names;  // wall patch p (face property prop::patch) -> name
  int shell_count = 0;
  // read_surface.reference_length (or its former name, chord), else the largest bounding-box
  // extent: every relative size is a multiple of it
  double reference_length = 0;
  bool reference_length_given = false;
  Vec3 bbox_lo = Vec3::Zero(), bbox_hi = Vec3::Zero();
  // A half model's plane: `surface` (and the bounding box) is then the wall mirrored whole, and
  // the layer stages build both halves; `halved` once core/layers/halve.h cut the layer mesh to
  // the input's half for the fill.
  SymmetryPlane symmetry;
  bool halved = false;
  InputOuter outer;  // empty unless the input gives its own farfield
  // classify: edge and node properties on `surface` (see surface_mesh.h)
  // normals: the blend templates in force, prop::normal_set, prop::corner_curve, and the curves
  // of the group directions (layers adds fan and cavity curves, then their points)
  TemplateChoice templates;
  GrowthCurves curves;
  // layers (blends adds the blend cells; collisions and heights rebuild all of it through
  // core/layers/rebuild.h)
  GrowthLaw law;
  VolumeMesh mesh;        // layer cells first, TetGen cells appended by tetgen_fill
  long layer_points = 0;  // points of the curves; Steiner points follow
  // face f's wall prisms: mesh.prisms[face_prisms[f], face_prisms[f + 1]), layer 1 first
  std::vector<size_t> face_prisms;
  // outer_split (core/layers/split_outer.h, again at each rebuild)
  std::vector<std::array<int, 3>> envelope;  // outer boundary of the layers, wound outward
  std::vector<Vec3> holes;                   // one point inside each envelope
  bool cap_outer = true;  // a pyramid on an exposed quad before splitting its cell
  // farfield: the box, apart from the mesh (tetgen_fill appends it)
  FarfieldBox farfield;
  // tetgen_fill: the cells before TetGen's, checked on another core while TetGen ran; write
  // finishes the check (check_rest)
  CheckPart checked;
  // write: the verdict on the mesh written (the report takes the cell quality from it)
  std::optional<CheckResult> check;

  // write, report: the run's files, written as temporaries; Pipeline::run renames them into
  // place together once every stage is done, so a run that fails changes no file.
  StagedFiles outputs;

  Json report = Json::object();
  std::ostream* log = &std::cerr;
  std::set<std::string> has;  // named data present
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

  Progress* progress = nullptr;  // the running stage's (Pipeline::run)

  std::ostream& out() { return *log; }
  // What the running stage does now, for its progress line (progress.h).
  void phase(const std::string& what, double fraction = -1) {
    if (progress) progress->phase(what, fraction);
  }
};

}  // namespace prismesh
