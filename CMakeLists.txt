# SPDX-License-Identifier: AGPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(bzg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Debian packages only (README): GMP with its C++ interface, header-only CLI11 and nlohmann-json,
# doctest and RapidCheck for the tests.
find_path(GMPXX_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
# A program whose target property BZG_STATIC_RUNTIME is on links GMP's static archives instead
# (bzg-certify, below); every other program the shared libraries.
find_library(GMP_STATIC_LIBRARY NAMES libgmp.a)
find_library(GMPXX_STATIC_LIBRARY NAMES libgmpxx.a)
set(bzg_static_gmp $<BOOL:$<TARGET_PROPERTY:BZG_STATIC_RUNTIME>>)
add_library(bzg_gmp INTERFACE)
target_include_directories(bzg_gmp SYSTEM INTERFACE $<BUILD_INTERFACE:${GMPXX_INCLUDE_DIR}>)
target_link_libraries(bzg_gmp INTERFACE
  $<IF:${bzg_static_gmp},${GMPXX_STATIC_LIBRARY},${GMPXX_LIBRARY}>
  $<IF:${bzg_static_gmp},${GMP_STATIC_LIBRARY},${GMP_LIBRARY}>)

find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# Project code: warnings on, and warnings are errors.
function(bzg_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  # GCC 12 reports -Wrestrict falsely on std::string operator+ at -O2 (GCC bug 105651).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:include/bzg>)
endfunction()

find_package(Threads REQUIRED)

# bzg_io: file formats only, no geometry; the one library reference/ and certify/ share. It
# reads .msh natively, so the certifier does not load libgmsh (and OpenCASCADE) at start-up.
add_library(bzg_io STATIC
  certify/io/exact_number.cpp
  certify/io/token_stream.cpp
  certify/io/patch_file.cpp
  certify/io/msh_element_types.cpp
  certify/io/msh_entities.cpp
  certify/io/msh_file.cpp
  certify/io/msh_lines.cpp
  certify/io/msh_line_blocks.cpp
  certify/io/file_data.cpp
  certify/io/part_team.cpp
  certify/io/fresh_memory.cpp
  certify/io/vtu_writer.cpp
  certify/io/exact_mesh.cpp)
bzg_project_target(bzg_io)
# The reader's newline count (file_data.cpp) is a loop GCC vectorizes only under its dynamic
# cost model: -O2's very-cheap one leaves it scalar, 1.06 ms instead of 0.19 ms for the 3.3 MB
# of the order-2 benchmark sphere (README, benchmark).
set_source_files_properties(certify/io/file_data.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>")
target_link_libraries(bzg_io PUBLIC bzg_gmp Threads::Threads)

# bzg_gmsh_io: .msh through the Gmsh SDK (writing, reading Gmsh's in-memory model); no geometry.
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(bzg_gmsh_io STATIC certify/io/msh_gmsh.cpp certify/io/msh_writer.cpp)
bzg_project_target(bzg_gmsh_io)
target_link_libraries(bzg_gmsh_io PUBLIC bzg_io PRIVATE ${GMSH_LIBRARY})

# bzg_certify: the independent certifier. Never links or includes reference/.
add_library(bzg_certify STATIC
  certify/bernstein/subdivision.cpp
  certify/bernstein/evaluate.cpp
  certify/checks/regularity.cpp
  certify/checks/lagrange.cpp
  certify/checks/lagrange_filter.cpp
  certify/checks/mesh_regularity.cpp
  certify/checks/facets.cpp
  certify/checks/overlaps.cpp
  certify/checks/overlap_filter.cpp
  certify/checks/mesh_checks.cpp
  certify/checks/msh_certificate.cpp
  certify/checks/conformance.cpp
  certify/checks/aabb_tree.cpp
  certify/checks/boundary_embedding.cpp
  certify/checks/enclosed_volume.cpp
  certify/checks/mesh_view.cpp
  certify/checks/boundary_check.cpp
  certify/checks/embedding_filter.cpp
  certify/checks/direction_search.cpp
  certify/checks/workers.cpp)
bzg_project_target(bzg_certify)
target_link_libraries(bzg_certify PUBLIC bzg_io Threads::Threads)

add_executable(bzg-certify
  certify/cli/bzg_certify_main.cpp
  certify/cli/heap_setup.cpp
  certify/cli/out_of_memory.cpp
  certify/cli/report.cpp)
bzg_project_target(bzg-certify)
target_compile_definitions(bzg-certify PRIVATE BZG_VERSION="${PROJECT_VERSION}")
target_link_libraries(bzg-certify PRIVATE bzg_certify CLI11::CLI11 nlohmann_json::nlohmann_json)
# GMP, libstdc++ and libgcc linked into bzg-certify, only the C library shared: `--version`
# takes 2.7 ms instead of 6.9 with FLINT and the shared runtime (README, benchmark), a real
# share of a small mesh's process on two threads. Not in sanitizer builds, whose runtimes
# replace operator new and malloc, nor where GMP's archives are missing.
option(BZG_STATIC_CERTIFY "link bzg-certify with GMP and the C++ runtime statically" ON)
string(TOUPPER "${CMAKE_BUILD_TYPE}" bzg_build_type)
set(bzg_all_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${bzg_build_type}} ${CMAKE_EXE_LINKER_FLAGS}")
if(BZG_STATIC_CERTIFY AND GMP_STATIC_LIBRARY AND GMPXX_STATIC_LIBRARY
   AND NOT bzg_all_flags MATCHES "-fsanitize")
  set_target_properties(bzg-certify PROPERTIES BZG_STATIC_RUNTIME ON)
  target_link_options(bzg-certify PRIVATE -static-libstdc++ -static-libgcc)
endif()

# bzg_core: the exact Bezier core of reference/ (Sec. 3.1-3.2).
add_library(bzg_core STATIC
  reference/core/vec3.cpp
  reference/core/dot_filter.cpp
  reference/core/param_domain.cpp
  reference/core/bezier_triangle.cpp
  reference/core/bezier_tet.cpp
  reference/core/subdivision.cpp
  reference/core/rectangle.cpp)
bzg_project_target(bzg_core)
target_link_libraries(bzg_core PUBLIC bzg_gmp)

# bzg_reference: the stages of the mesher that follow the paper (patch mesh so far).
add_library(bzg_reference STATIC
  reference/patches/input_patches.cpp
  reference/patches/patch_mesh.cpp
  reference/patches/refinement.cpp
  reference/guard/half_space.cpp
  reference/guard/guardability.cpp
  reference/guard/guard_region.cpp
  reference/guard/primitive_direction.cpp
  reference/guard/support_witness.cpp
  reference/elements/element_kind.cpp
  reference/elements/face_element.cpp
  reference/elements/edge_sectors.cpp
  reference/elements/edge_element.cpp
  reference/elements/boundary_edge.cpp
  reference/elements/planar_facet.cpp
  reference/elements/tet_disjoint.cpp
  reference/elements/tet_contact.cpp
  reference/elements/box_pairs.cpp
  reference/elements/curved_layer.cpp
  reference/elements/input_edge_ends.cpp
  reference/elements/tangent_corners.cpp
  reference/elements/layer_loop.cpp
  reference/elements/lagrange_nodes.cpp
  reference/straight/free_boundary.cpp
  reference/straight/tetgen_domain.cpp
  reference/straight/straight_elements.cpp
  reference/straight/volume_mesh.cpp
  reference/validate/normal_net.cpp
  reference/validate/separation.cpp
  reference/validate/flat_triangles.cpp
  reference/validate/approx_net.cpp
  reference/validate/common_point.cpp
  reference/validate/crossing_witness.cpp
  reference/validate/edge_crossing.cpp
  reference/validate/pair_check.cpp
  reference/validate/self_check.cpp
  reference/validate/degeneracy.cpp
  reference/validate/validate.cpp)
bzg_project_target(bzg_reference)
find_library(TETGEN_LIBRARY tet REQUIRED)  # Debian libtet1.5-dev
target_link_libraries(bzg_reference PUBLIC bzg_core bzg_io Threads::Threads PRIVATE ${TETGEN_LIBRARY})
# After libtet, on purpose: libgmsh 4.8 exports a TetGen of its own (tetgenmesh::...), and the
# dynamic linker binds those symbols to whichever library comes first; Gmsh's crashes on our input.
target_link_libraries(bzg_reference PUBLIC bzg_gmsh_io)
set_source_files_properties(reference/straight/tetgen_domain.cpp PROPERTIES COMPILE_DEFINITIONS TETLIBRARY)

# bzg_render: pictures of meshes with Gmsh's own renderer (display only, doubles; render/).
add_library(bzg_render STATIC
  render/render_kind.cpp
  render/palette.cpp
  render/render_options.cpp
  render/failure_report.cpp
  render/scene.cpp
  render/draw.cpp
  render/headless.cpp
  render/render_command.cpp)
bzg_project_target(bzg_render)
target_link_libraries(bzg_render PUBLIC bzg_gmsh_io PRIVATE ${GMSH_LIBRARY} CLI11::CLI11
                      nlohmann_json::nlohmann_json)

# The bzg subcommands, as a library so that tests can run them in-process. generate_sets.cpp
# includes the header-only generators (generators/, no RapidCheck) directly.
add_library(bzg_commands STATIC
  reference/cli/info_command.cpp
  reference/cli/curved_layer_command.cpp
  reference/cli/validate_command.cpp
  reference/cli/mesh_command.cpp
  reference/cli/validation_gate.cpp
  reference/cli/layer_output.cpp
  reference/cli/mesh_output.cpp
  reference/cli/mesh_certificate.cpp
  reference/cli/generate_command.cpp
  reference/cli/generate_sets.cpp
  reference/cli/check_mesher_command.cpp
  reference/cli/check_mesher_cases.cpp
  reference/cli/check_mesher_certify.cpp
  reference/cli/check_mesher_run.cpp)
bzg_project_target(bzg_commands)
# bzg runs the independent certifier on what it made; the certifier never links reference/.
target_link_libraries(bzg_commands PUBLIC bzg_reference PRIVATE bzg_certify nlohmann_json::nlohmann_json)

add_executable(bzg reference/cli/bzg_main.cpp)
bzg_project_target(bzg)
target_compile_definitions(bzg PRIVATE BZG_VERSION="${PROJECT_VERSION}")
target_link_libraries(bzg PRIVATE bzg_commands bzg_render CLI11::CLI11)

add_executable(bzg_bench_core tests/bench/bench_core.cpp)
bzg_project_target(bzg_bench_core)
target_link_libraries(bzg_bench_core PRIVATE bzg_reference nlohmann_json::nlohmann_json)
target_compile_definitions(bzg_bench_core PRIVATE BZG_FIXTURES="${PROJECT_SOURCE_DIR}/fixtures")
add_executable(bzg_bench_mesh tests/bench/bench_mesh.cpp)
bzg_project_target(bzg_bench_mesh)
target_link_libraries(bzg_bench_mesh PRIVATE bzg_reference nlohmann_json::nlohmann_json)
target_compile_definitions(bzg_bench_mesh PRIVATE BZG_FIXTURES="${PROJECT_SOURCE_DIR}/fixtures"
                                                  BZG_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_executable(bzg_bench_validate tests/bench/bench_validate.cpp)
bzg_project_target(bzg_bench_validate)
target_link_libraries(bzg_bench_validate PRIVATE bzg_reference nlohmann_json::nlohmann_json)
target_compile_definitions(bzg_bench_validate PRIVATE BZG_FIXTURES="${PROJECT_SOURCE_DIR}/fixtures")

# bzg::generators: header-only RapidCheck generators of exact Bezier triangle inputs for other
# projects' tests (generators/patch_*.h; GMP's C++ interface and RapidCheck only). The older
# generators/*.h that build on reference/ stay in the build tree (tests/CMakeLists.txt).
find_package(rapidcheck REQUIRED)
add_library(bzg_patch_generators INTERFACE)
target_include_directories(bzg_patch_generators INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                          $<INSTALL_INTERFACE:include/bzg>)
target_link_libraries(bzg_patch_generators INTERFACE bzg_gmp rapidcheck)
set(bzg_generator_headers generators/exact_random.h generators/patch_net.h
    generators/patch_shapes.h generators/patch_meshes.h generators/patch_models.h
    generators/patch_invalid.h generators/bv_text.h generators/patch_generators.h)

# Installation: the certifier as a package other tools link (find_package(bzg), bzg::certify).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set_target_properties(bzg_certify PROPERTIES EXPORT_NAME certify)
set_target_properties(bzg_io PROPERTIES EXPORT_NAME io)
set_target_properties(bzg_gmsh_io PROPERTIES EXPORT_NAME gmsh_io)
set_target_properties(bzg_gmp PROPERTIES EXPORT_NAME gmp)
set_target_properties(bzg_patch_generators PROPERTIES EXPORT_NAME generators)
install(TARGETS bzg_certify bzg_io bzg_gmsh_io bzg_gmp bzg_patch_generators EXPORT bzgTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS bzg bzg-certify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY certify/ DESTINATION include/bzg/certify FILES_MATCHING PATTERN "*.h")
install(FILES ${bzg_generator_headers} DESTINATION include/bzg/generators)
install(EXPORT bzgTargets NAMESPACE bzg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bzg)
configure_package_config_file(cmake/bzgConfig.cmake.in ${CMAKE_BINARY_DIR}/bzgConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bzg)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/bzgConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/bzgConfig.cmake ${CMAKE_BINARY_DIR}/bzgConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bzg)

# libFuzzer harnesses (./run fuzz): clang only, so off by default.
option(BZG_FUZZ "build the libFuzzer harnesses in tests/fuzz (needs clang)" OFF)
if(BZG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
