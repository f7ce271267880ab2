# The core library: data structures, I/O, geometry, the registries, and the layer library
# (core/layers) the stages share. Every source under core/ is part of it, so a new file needs no
# edit here; CONFIGURE_DEPENDS re-globs when files are added or removed.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(prismesh_core STATIC ${core_sources})
target_include_directories(prismesh_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(prismesh_core PUBLIC OpenMeshCore Eigen3::Eigen yaml-cpp Threads::Threads
  PRIVATE cgns::cgns)
target_compile_definitions(prismesh_core PUBLIC _USE_MATH_DEFINES
  PRISMESH_VERSION="${PROJECT_VERSION}")
if(MPI_CXX_FOUND)
  target_link_libraries(prismesh_core PRIVATE MPI::MPI_CXX)
  set_source_files_properties(ranks.cpp PROPERTIES COMPILE_DEFINITIONS PRISMESH_MPI)
endif()
# Parsing Eigen, OpenMesh and the standard headers was most of each file's compile (a file of
# core took 2.2 s to parse of 3.6 s at -O0); they are precompiled once per target instead.
set(prismesh_precompiled <algorithm> <array> <functional> <map> <memory> <sstream> <string>
  <vector> <Eigen/Core> <Eigen/Geometry> <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>)
set(prismesh_precompiled ${prismesh_precompiled} PARENT_SCOPE)
target_precompile_headers(prismesh_core PRIVATE ${prismesh_precompiled})
