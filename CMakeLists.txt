# prismesh: prism-dominant viscous volume mesh generator (Garner, Thomas, Chrisochoides).
cmake_minimum_required(VERSION 3.20)
project(prismesh VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wpedantic -ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)
# The reliability build of .ci/run (with CMAKE_BUILD_TYPE=Debug, so Eigen's asserts are on):
# AddressSanitizer, LeakSanitizer and UBSan with out-of-range float-to-int casts (a count computed
# in doubles and cast to an int once let TetGen run for ever), any report fatal; -O1 keeps the
# tests' meshes quick.
option(PRISMESH_SANITIZE "Build with the sanitizers" OFF)
if(PRISMESH_SANITIZE)
  set(sanitizers -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  add_compile_options(-O1 -g1 -fno-omit-frame-pointer ${sanitizers})
  add_link_options(${sanitizers})
endif()

find_package(OpenMesh CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(yaml-cpp 0.7 CONFIG REQUIRED)
find_package(Threads REQUIRED)

# TetGen 1.5 (Debian libtet1.5-dev) ships no CMake config; its library is built with TETLIBRARY
# but the header leaves the define commented out (see DEPENDENCIES.md).
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY tet REQUIRED)
add_library(tetgen::tetgen UNKNOWN IMPORTED)
set_target_properties(tetgen::tetgen PROPERTIES
  IMPORTED_LOCATION ${TETGEN_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${TETGEN_INCLUDE_DIR}
  INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)

# CGNS (Debian libcgns-dev) for the .cgns writer; like TetGen it ships no CMake config.
find_path(CGNS_INCLUDE_DIR cgnslib.h REQUIRED)
find_library(CGNS_LIBRARY cgns REQUIRED)
add_library(cgns::cgns UNKNOWN IMPORTED)
set_target_properties(cgns::cgns PROPERTIES
  IMPORTED_LOCATION ${CGNS_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${CGNS_INCLUDE_DIR})

# MPI (Debian libopenmpi-dev) for the fill's parts on MPI ranks (core/ranks.h); without it the
# parts run on this machine only and an mpirun runs each rank alone.
option(PRISMESH_MPI "Build with MPI when it is found" ON)
if(PRISMESH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
  find_package(MPI COMPONENTS CXX)
endif()

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(apps)

option(PRISMESH_TESTS "Build the tests" ON)
if(PRISMESH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
