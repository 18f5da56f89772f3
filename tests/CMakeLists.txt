# SPDX-License-Identifier: AGPL-3.0-or-later
find_package(doctest REQUIRED)
find_package(rapidcheck REQUIRED)
include(doctest)

add_library(bzg_test_main OBJECT doctest_main.cpp)
target_link_libraries(bzg_test_main PUBLIC doctest::doctest)

# bzg_generators: RapidCheck generators (header-only).
add_library(bzg_generators INTERFACE)
target_include_directories(bzg_generators INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(bzg_generators INTERFACE bzg_core rapidcheck)

# One test executable per folder; doctest cases are discovered individually by ctest.
function(bzg_test_suite name)
  add_executable(${name} ${ARGN})
  bzg_project_target(${name})
  target_link_libraries(${name} PRIVATE bzg_test_main bzg_reference bzg_generators)
  target_compile_definitions(${name} PRIVATE BZG_FIXTURES="${PROJECT_SOURCE_DIR}/fixtures")
  doctest_discover_tests(${name} TEST_PREFIX "${name}:")
endfunction()

bzg_test_suite(test_core
  core/test_vec3.cpp
  core/test_triangle_net.cpp
  core/test_subdivision.cpp
  core/test_rectangle.cpp
  core/test_bezier_tet.cpp)

bzg_test_suite(test_io
  io/test_exact_number.cpp
  io/test_patch_file.cpp
  io/test_vtu_writer.cpp)

bzg_test_suite(test_patches
  patches/test_input_patches.cpp
  patches/test_patch_mesh.cpp
  patches/test_refinement.cpp)

# Guardability and face elements; the certifier is the oracle.
bzg_test_suite(test_elements
  guard/test_half_space.cpp
  guard/test_dot_filter.cpp
  guard/test_guardability.cpp
  elements/test_face_element.cpp
  elements/test_edge_elements.cpp
  elements/test_curved_layer.cpp
  elements/test_conformance.cpp
  elements/test_layer_loop.cpp
  elements/test_termination.cpp
  elements/test_tangent_corners.cpp)
target_link_libraries(test_elements PRIVATE bzg_commands bzg_certify bzg_test_gmsh)

# The contact of straight tetrahedra and the box search of the disjointness pass (Sec. 4.6).
bzg_test_suite(test_tet_contact elements/test_tet_contact.cpp)

# The straight part and the whole volume mesh (Algorithm 5, TetGen); the certifier is the oracle.
bzg_test_suite(test_straight straight/test_straight.cpp)
target_link_libraries(test_straight PRIVATE bzg_commands bzg_certify)

# The input conditions of Sec. 3.2 (bzg validate).
bzg_test_suite(test_validate validate/test_validate.cpp validate/test_common_point.cpp validate/test_parallel.cpp
  validate/test_edge_crossing.cpp validate/test_self_check.cpp)

# The certifier's own suite links only the certifier (and bzg_io), like its users.
add_executable(test_certify
  certify/test_jacobian.cpp
  certify/test_regularity.cpp
  certify/test_lagrange.cpp
  certify/test_mesh_checks.cpp
  certify/test_bad_input.cpp
  certify/test_background.cpp
  certify/test_placed_thread.cpp
  certify/test_msh_reader.cpp
  certify/test_msh_threads.cpp
  certify/test_fresh_memory.cpp
  certify/test_out_of_memory.cpp
  ${PROJECT_SOURCE_DIR}/certify/cli/heap_setup.cpp
  ${PROJECT_SOURCE_DIR}/certify/cli/out_of_memory.cpp
  certify/test_boundary_embedding.cpp
  certify/test_irregularity_kind.cpp
  certify/test_filters.cpp
  certify/test_overlap_filter.cpp)
bzg_project_target(test_certify)
target_include_directories(test_certify PRIVATE ${PROJECT_SOURCE_DIR})
find_library(TETGEN_LIB tet REQUIRED)
target_link_libraries(test_certify PRIVATE bzg_test_main bzg_certify rapidcheck ${TETGEN_LIB})
target_compile_definitions(test_certify PRIVATE TETLIBRARY)
target_compile_definitions(test_certify PRIVATE BZG_FIXTURES="${PROJECT_SOURCE_DIR}/fixtures")
doctest_discover_tests(test_certify TEST_PREFIX "test_certify:")

# Against Gmsh: meshes made with the Gmsh SDK in the test itself. Labelled slow.
find_library(GMSH_LIB gmsh REQUIRED)
# LD_PRELOAD shim that makes thread starts fail (tests/cli/check_thread_failure.sh).
add_library(bzg_fail_thread_start MODULE support/fail_thread_start.cpp)
target_link_libraries(bzg_fail_thread_start PRIVATE ${CMAKE_DL_LIBS})

add_library(bzg_test_gmsh STATIC certify/gmsh_meshes.cpp)
bzg_project_target(bzg_test_gmsh)
target_link_libraries(bzg_test_gmsh PUBLIC bzg_gmsh_io ${GMSH_LIB})
add_executable(test_certify_gmsh certify/test_gmsh.cpp)
bzg_project_target(test_certify_gmsh)
target_link_libraries(test_certify_gmsh PRIVATE bzg_test_main bzg_certify bzg_test_gmsh)
doctest_discover_tests(test_certify_gmsh TEST_PREFIX "test_certify_gmsh:" PROPERTIES LABELS slow)

add_executable(make_gmsh_fixtures certify/make_gmsh_fixtures.cpp)
bzg_project_target(make_gmsh_fixtures)
target_link_libraries(make_gmsh_fixtures PRIVATE bzg_gmsh_io bzg_test_gmsh)

# Gmsh's core Jacobian routine (declared in gmsh_core.h: exported, not in gmsh.h) and the
# whole-process program the benchmark compares bzg-certify with.
add_library(bzg_bench_gmsh_core STATIC bench/gmsh_core.cpp)
bzg_project_target(bzg_bench_gmsh_core)
target_link_libraries(bzg_bench_gmsh_core PUBLIC ${GMSH_LIBRARY})
add_executable(bzg_gmsh_check bench/gmsh_check_main.cpp)
bzg_project_target(bzg_gmsh_check)
target_link_libraries(bzg_gmsh_check PRIVATE bzg_bench_gmsh_core)

# A perfectly parallel process: the ceiling for a whole process's speedup on the machine.
add_executable(bzg_parallel_ceiling bench/parallel_ceiling_main.cpp)
bzg_project_target(bzg_parallel_ceiling)
target_link_libraries(bzg_parallel_ceiling PRIVATE Threads::Threads)

add_executable(bzg_bench_certify bench/bench_certify.cpp)
bzg_project_target(bzg_bench_certify)
target_link_libraries(bzg_bench_certify PRIVATE bzg_certify bzg_test_gmsh bzg_bench_gmsh_core
                                                nlohmann_json::nlohmann_json)
add_dependencies(bzg_bench_certify bzg-certify bzg_gmsh_check bzg_parallel_ceiling)
target_compile_definitions(bzg_bench_certify PRIVATE
  BZG_CERTIFY_EXE="$<TARGET_FILE:bzg-certify>" BZG_GMSH_CHECK_EXE="$<TARGET_FILE:bzg_gmsh_check>"
  BZG_PARALLEL_CEILING_EXE="$<TARGET_FILE:bzg_parallel_ceiling>")

# The installed header-only generators (bzg::generators): their own properties, with the
# reference's validator and guardability tests as the oracle.
# 40 cases a property (RapidCheck still prints its random seed): exact validation of curved
# crossings takes about 0.3 s a case.
add_executable(test_generators generators/test_patch_generators.cpp)
bzg_project_target(test_generators)
target_link_libraries(test_generators PRIVATE bzg_test_main bzg_reference bzg_patch_generators)
doctest_discover_tests(test_generators TEST_PREFIX "test_generators:"
                       PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=40")

# The fuzz harnesses (tests/fuzz) replayed without libFuzzer on every fixture and on the
# inputs the fuzzers found (fixtures/fuzz/): an uncaught exception or a crash fails.
foreach(reader patch_file exact_mesh msh)
  add_executable(fuzz_replay_${reader} fuzz/fuzz_${reader}.cpp fuzz/replay_main.cpp)
  bzg_project_target(fuzz_replay_${reader})
  target_link_libraries(fuzz_replay_${reader} PRIVATE bzg_io)
endforeach()
file(GLOB_RECURSE bzg_patch_fixtures ${PROJECT_SOURCE_DIR}/fixtures/*.bv ${PROJECT_SOURCE_DIR}/fixtures/*.bpt)
file(GLOB_RECURSE bzg_mesh_fixtures ${PROJECT_SOURCE_DIR}/fixtures/*.bzg)
file(GLOB_RECURSE bzg_msh_fixtures ${PROJECT_SOURCE_DIR}/fixtures/*.msh)
file(GLOB bzg_fuzz_found ${PROJECT_SOURCE_DIR}/fixtures/fuzz/*)
add_test(NAME fuzz_replay:patch_file COMMAND fuzz_replay_patch_file ${bzg_patch_fixtures} ${bzg_fuzz_found})
add_test(NAME fuzz_replay:exact_mesh COMMAND fuzz_replay_exact_mesh ${bzg_mesh_fixtures} ${bzg_fuzz_found})
add_test(NAME fuzz_replay:msh COMMAND fuzz_replay_msh ${bzg_msh_fixtures} ${bzg_fuzz_found})

set(BZG_VTK_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with VTK's module (Debian python3-vtk9)")
add_subdirectory(cli)
add_subdirectory(render)

# Random patch files from the generators, for ./run sanitize (not a test by itself).
add_executable(bzg_random_inputs support/random_inputs.cpp)
bzg_project_target(bzg_random_inputs)
target_link_libraries(bzg_random_inputs PRIVATE bzg_reference bzg_generators)

# The .vtu writer read back by VTK itself (Debian python3-vtk9, which ./run test installs):
# make_vtu_samples writes the files and the expected points, check_vtu.py compares. Labelled
# slow; it fails, naming the package, where VTK's Python module is missing.
add_executable(make_vtu_samples io/make_vtu_samples.cpp)
bzg_project_target(make_vtu_samples)
target_link_libraries(make_vtu_samples PRIVATE bzg_core bzg_io nlohmann_json::nlohmann_json)
set(vtu_dir ${CMAKE_CURRENT_BINARY_DIR}/vtu)
add_test(NAME io:vtu_samples COMMAND sh -c "mkdir -p \"$1\" && \"$0\" \"$1\"" $<TARGET_FILE:make_vtu_samples> ${vtu_dir})
add_test(NAME io:vtu_read_by_vtk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/io/check_vtu.sh ${BZG_VTK_PYTHON}
         ${CMAKE_CURRENT_SOURCE_DIR}/io/check_vtu.py ${vtu_dir})
set_tests_properties(io:vtu_samples PROPERTIES FIXTURES_SETUP vtu_samples LABELS slow)
set_tests_properties(io:vtu_read_by_vtk PROPERTIES FIXTURES_REQUIRED vtu_samples LABELS slow)
