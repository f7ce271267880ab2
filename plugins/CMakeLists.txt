# Every stage and blend template is a plugin; they register through static objects, so they are
# an OBJECT library linked straight into each executable (no archive member can be dropped by the
# linker). Every source under plugins/ is compiled: a new stage or template is a new file and
# nothing else (CONFIGURE_DEPENDS re-globs when files are added or removed).
file(GLOB_RECURSE plugin_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(prismesh_plugins OBJECT ${plugin_sources})
target_link_libraries(prismesh_plugins PUBLIC prismesh_core tetgen::tetgen)
target_compile_definitions(prismesh_plugins PUBLIC PRISMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_precompile_headers(prismesh_plugins PRIVATE ${prismesh_precompiled})
