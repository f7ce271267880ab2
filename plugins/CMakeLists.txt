# Every stage is a plugin; they register through static objects, so they are an OBJECT library
# linked straight into each executable (no archive member can be dropped by the linker).
add_library(prismesh_plugins OBJECT
  read_surface/read_surface.cpp read_surface/surface_checks.cpp
  classify/classify.cpp classify/classify_surface.cpp
  normals/normals.cpp normals/node_normal.cpp
  layers/layers.cpp layers/growth_params.cpp
  farfield/farfield.cpp
  tetgen_fill/tetgen_fill.cpp tetgen_fill/tetgen_call.cpp tetgen_fill/tetgen_terminate.cpp
  write/write.cpp
  report/report.cpp)
target_link_libraries(prismesh_plugins PUBLIC prismesh_core tetgen::tetgen)
target_compile_definitions(prismesh_plugins PUBLIC PRISMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
