find_package(GTest 1.12 CONFIG REQUIRED)
include(GoogleTest)

file(GLOB fixture_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/*.cpp)
add_library(prismesh_fixtures STATIC ${fixture_sources})
target_link_libraries(prismesh_fixtures PUBLIC prismesh_core GTest::gtest)

# Every *_test.cpp under tests/core and tests/plugins is a unit test: a new test is a new file.
file(GLOB unit_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*_test.cpp)
add_executable(unit_tests ${unit_test_sources})
target_link_libraries(unit_tests PRIVATE prismesh_plugins prismesh_fixtures GTest::gtest_main
  cgns::cgns)
add_dependencies(unit_tests prismesh-tetgen)  # the fill runs TetGen in it
if(PRISMESH_SANITIZE)
  set(sanitizer_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp")
  gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
    ENVIRONMENT "${sanitizer_env}")
else()
  gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)
endif()

# End-to-end tests run the real executable. The independent validator and the OpenFOAM tools
# come from ../shared, which CI puts beside the checkout (the product never needs it).
set(PRISMESH_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "shared tools and geometry")
get_filename_component(PRISMESH_SHARED_DIR "${PRISMESH_SHARED_DIR}" ABSOLUTE)
set(meshcheck_src "${PRISMESH_SHARED_DIR}/tools/meshcheck/meshcheck.cpp")
if(EXISTS "${meshcheck_src}")
  add_executable(meshcheck "${meshcheck_src}")
  target_compile_options(meshcheck PRIVATE -w -O2)
  target_link_libraries(meshcheck PRIVATE Threads::Threads)
  set(meshcheck_bin "$<TARGET_FILE:meshcheck>")
else()
  message(WARNING "${PRISMESH_SHARED_DIR} not found: end-to-end tests run without meshcheck")
  set(meshcheck_bin "")
endif()

file(GLOB e2e_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.cpp)
add_executable(e2e_tests ${e2e_sources})
target_link_libraries(e2e_tests PRIVATE prismesh_fixtures GTest::gtest_main)
target_compile_definitions(e2e_tests PRIVATE
  PRISMESH_BIN="$<TARGET_FILE:prismesh>" MESHCHECK_BIN="${meshcheck_bin}"
  PRISMESH_SHARED_DIR="${PRISMESH_SHARED_DIR}" PRISMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  $<$<BOOL:${PRISMESH_SANITIZE}>:PRISMESH_SANITIZE>)
add_dependencies(e2e_tests prismesh)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)  # the fill's parts on MPI ranks (mpi_ranks_test.cpp)
  target_compile_definitions(e2e_tests PRIVATE PRISMESH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
if(TARGET meshcheck)
  add_dependencies(e2e_tests meshcheck)
endif()
if(PRISMESH_SANITIZE)
  # The sanitizer build runs the unit tests, the end-to-end tests of hostile input and outputs,
  # and a few meshes that pass through every stage (smooth, ridged, cornered, saddled, colliding,
  # on one and two threads); the rest of the catalog and OpenFOAM's checks stay in the Release
  # build.
  gtest_discover_tests(e2e_tests DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600 ENVIRONMENT "${sanitizer_env}"
    TEST_FILTER "*BadInput*:Cli.*:FuzzCli.*:Outputs.*:*SmoothBody*capsule:Determinism.*:*SharpBody*flat_cylinder:Corners/Catalog.DefaultPipelineIsValid/0:Corners/Catalog.DefaultPipelineIsValid/5:Collisions.ReducesDownToTheSmallestScaleNotPastIt:Collisions.StopsLayersShortWhereHeightRunsOut")
else()
  gtest_discover_tests(e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()

# The sources keep the repository's .clang-format (.ci/setup --tests installs clang-format).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT AND NOT PRISMESH_SANITIZE)
  add_test(NAME clang_format
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/format_check.sh ${CLANG_FORMAT} ${PROJECT_SOURCE_DIR})
endif()

# Plugins include core/ and their own folder only (CONTRIBUTING.md).
add_test(NAME plugins_include_only_core
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/layering_check.sh ${PROJECT_SOURCE_DIR})

# The solver outputs on the sphere and the catalog wing, each read by the solver world's own
# tools: .su2 by Debian's python3-meshio (an independent reader), .cgns by cgnscheck and
# cgns_to_aflr3 (cgns-convert); .ci/setup --tests installs both. (The polyMesh writer is checked
# by checkMesh with the OpenFOAM tests below.)
set(solver_bodies 08_sphere 11_naca0012_wing)
execute_process(COMMAND /usr/bin/python3 -c "import meshio" RESULT_VARIABLE no_meshio
                OUTPUT_QUIET ERROR_QUIET)
find_program(CGNSCHECK cgnscheck)
if(NOT PRISMESH_SANITIZE AND EXISTS "${PRISMESH_SHARED_DIR}/geometry/catalog")
  foreach(name ${solver_bodies})
    set(surface ${PRISMESH_SHARED_DIR}/geometry/catalog/${name}.stl)
    if(no_meshio EQUAL 0)
      add_test(NAME su2_${name}_read_by_meshio
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/su2_meshio_check.py $<TARGET_FILE:prismesh>
                ${PROJECT_SOURCE_DIR}/pipelines/default.yaml ${surface})
    endif()
    if(CGNSCHECK)
      add_test(NAME cgns_${name}_checked
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cgns_check.sh $<TARGET_FILE:prismesh>
                ${PROJECT_SOURCE_DIR} ${surface})
    endif()
  endforeach()
  # A half model's symmetry plane as a BCSymmetryPlane.
  if(CGNSCHECK)
    add_test(NAME cgns_half_sphere_checked
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cgns_check.sh $<TARGET_FILE:prismesh>
              ${PROJECT_SOURCE_DIR} "shape:sphere half=1 radius=0.5 spacing=0.05")
  endif()
endif()

# CONTRIBUTING.md's recipe proved: a new template in one new file builds (in a copy of the
# checkout), is listed, and meshes the unit box. A whole build: in the Release tree only.
if(EXISTS "${PRISMESH_SHARED_DIR}/geometry/catalog/01_unit_box.stl" AND NOT PRISMESH_SANITIZE)
  add_test(NAME contributing_new_template
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/new_template_proof.sh ${PROJECT_SOURCE_DIR}
            ${PRISMESH_SHARED_DIR}/geometry/catalog/01_unit_box.stl)
  set_tests_properties(contributing_new_template PROPERTIES TIMEOUT 900)
endif()

if(EXISTS "${PRISMESH_SHARED_DIR}/tools/openfoam/env.sh" AND NOT PRISMESH_SANITIZE)
  set(catalog "${PRISMESH_SHARED_DIR}/geometry/catalog")
  set(bodies "sphere|shape:sphere radius=0.5 spacing=0.05"
             "flat_cylinder|shape:cylinder radius=0.5 length=2 spacing=0.05"
             # Half models: the symmetry plane a symmetryPlane patch, which must be planar.
             "half_sphere|shape:sphere half=1 radius=0.5 spacing=0.05"
             "half_capsule|shape:capsule half=1 radius=0.5 length=2 spacing=0.05"
             "half_wing|shape:wing half=1 chord=1 span=1.5 spacing=0.05"
             "half_box|shape:box half=1 spacing=0.1"
             "half_wing_body|shape:wing_body half=1 spacing=0.05"
             "half_octahedron|shape:octahedron half=1 spacing=0.05")
  foreach(name 01_unit_box 02_box_wedge 03_cube_missing_octant 04_two_box 05_box_through_hole
               06_two_cubes_saddle 07_two_spheres 08_sphere 09_hemisphere_cylinder
               10a_payload_sharp_rim 10b_double_cone 11_naca0012_wing 12a_thin_plate_rounded
               12b_thin_plate_sharp)
    list(APPEND bodies "${name}|${catalog}/${name}.stl")
  endforeach()
  # Real CAD whose meshes checkMesh passes (bench/realcad.sh has the rest and why they do not).
  # (mambo: prisms on both sides of a 70 degree concave crease pass skewness only with the crease
  # curves stretched to the offset surface, layers.stretch.)
  foreach(name 04_mambo_s34 06_screw 08_flange_io1 09_wrench)
    list(APPEND bodies "${name}|${PRISMESH_SHARED_DIR}/geometry/realcad/${name}.stl")
  endforeach()
  # Debian's openfoam-examples surfaces whose long triangles and ridge edges need the raised
  # auto h1 and the fans' aspect cap (layers.fan_aspect) to pass checkMesh's aspect ratio.
  set(foam "/usr/share/doc/openfoam-examples/examples")
  foreach(body
      "foam_flange|${foam}/resources/geometry/flange.stl.gz"
      "foam_simpleCar|${foam}/heatTransfer/buoyantSimpleFoam/simpleCarSolarPanel/constant/triSurface/simpleCar.stl.gz")
    string(REPLACE "|" ";" parts "${body}")
    list(GET parts 1 input)
    if(EXISTS "${input}")
      list(APPEND bodies "${body}")
    endif()
  endforeach()
  # Each mesh written straight into a case as a polyMesh (no gmshToFoam), its checkMesh verdict,
  # patch types and quality figures checked (openfoam_polymesh_check.sh); a few also through
  # Gmsh's .msh and gmshToFoam, the route the .msh writer serves.
  # One test per "name|surface" body: openfoam_PREFIXname_mesh_ok running SCRIPT on it.
  function(openfoam_tests prefix script)
    foreach(body ${ARGN})
      string(REPLACE "|" ";" parts "${body}")
      list(GET parts 0 name)
      list(GET parts 1 input)
      add_test(NAME openfoam_${prefix}${name}_mesh_ok
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${script} $<TARGET_FILE:prismesh>
                ${PROJECT_SOURCE_DIR} ${PRISMESH_SHARED_DIR} "${input}")
      set_tests_properties(openfoam_${prefix}${name}_mesh_ok PROPERTIES TIMEOUT 300)
    endforeach()
  endfunction()
  openfoam_tests("" openfoam_polymesh_check.sh ${bodies})
  openfoam_tests(gmsh_ openfoam_check.sh "sphere|shape:sphere radius=0.5 spacing=0.05"
                 "01_unit_box|${catalog}/01_unit_box.stl")
endif()
