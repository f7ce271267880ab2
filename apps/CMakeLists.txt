add_executable(prismesh prismesh.cpp huge_pages.cpp)
target_link_libraries(prismesh PRIVATE prismesh_plugins)
# TetGen's worker process (plugins/tetgen_fill/tetgen_job.h); the fill finds it beside the
# executable that runs it, so every executable of build/bin can fill.
add_executable(prismesh-tetgen tetgen_worker.cpp ../plugins/tetgen_fill/tetgen_job.cpp
  ../plugins/tetgen_fill/tetgen_call.cpp ../plugins/tetgen_fill/tetgen_terminate.cpp)
target_link_libraries(prismesh-tetgen PRIVATE prismesh_core tetgen::tetgen)
add_dependencies(prismesh prismesh-tetgen)
