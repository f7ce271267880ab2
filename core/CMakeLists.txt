add_library(prismesh_core STATIC
  errors.h vec.h
  node_class.cpp growth.cpp volume_mesh.cpp mesh_check.cpp json.cpp
  params.cpp stage.cpp pipeline.cpp face_index.cpp parallel.cpp
  io/atomic_file.cpp io/destinations.cpp io/input_file.cpp io/interrupt.cpp io/surface_file.cpp io/mesh_file.cpp io/slice_svg.cpp
  blend_template.cpp geometry/intersect.cpp geometry/node_normal.cpp geometry/adt.cpp geometry/box_pairs.cpp
  geometry/crossing_triangles.cpp geometry/box_lattice.cpp geometry/polygon.cpp geometry/cell_aspect.cpp geometry/wall_distance.cpp
  shapes/revolution.cpp shapes/shapes.cpp shapes/box_hole.cpp)
target_include_directories(prismesh_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(prismesh_core PUBLIC OpenMeshCore Eigen3::Eigen yaml-cpp Threads::Threads)
target_compile_definitions(prismesh_core PUBLIC _USE_MATH_DEFINES
  PRISMESH_VERSION="${PROJECT_VERSION}")
