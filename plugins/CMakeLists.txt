# Every stage is a plugin; they register through static objects, so they are an OBJECT library
# linked straight into each executable (no archive member can be dropped by the linker).
add_library(prismesh_plugins OBJECT
  read_surface/read_surface.cpp read_surface/surface_checks.cpp
  classify/classify.cpp classify/classify_surface.cpp
  normals/normals.cpp
  smooth_normals/smooth_normals.cpp smooth_normals/laplacian.cpp smooth_normals/saddle_blends.cpp
  layers/layers.cpp layers/growth_params.cpp layers/layer_mesh.cpp layers/first_height.cpp
  blend/builder.cpp blend/edge_stacks.cpp blend/fans.cpp blend/single_curve.cpp
  blend/single_normal/single_normal.cpp
  blend/convex_convex_ridge/fan_ridge.cpp blend/convex_convex_ridge/single_hex_ridge.cpp
  blend/convex_cusp/wedge_cusp.cpp
  blend/pure_convex_corner/centroid_cap.cpp blend/pure_convex_corner/sphere_cap.cpp
  blend/dual_convex_corner/shared_fan.cpp
  blend/complex_corner/ridge_pairs.cpp
  blends/blends.cpp blends/emit_blends.cpp
  outer_split/outer_split.cpp outer_split/split_outer.cpp
  heights/heights.cpp heights/rebuild.cpp
  collisions/collisions.cpp collisions/crossings.cpp collisions/mend.cpp
  farfield/farfield.cpp
  tetgen_fill/tetgen_fill.cpp tetgen_fill/tetgen_call.cpp tetgen_fill/tetgen_terminate.cpp
  tetgen_fill/tetgen_job.cpp tetgen_fill/sizing_shells.cpp tetgen_fill/fill_estimate.cpp tetgen_fill/split_fill.cpp
  write/write.cpp
  report/report.cpp report/coverage.cpp report/true_gaps.cpp)
target_link_libraries(prismesh_plugins PUBLIC prismesh_core tetgen::tetgen)
target_compile_definitions(prismesh_plugins PUBLIC PRISMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
