# SPDX-License-Identifier: AGPL-3.0-or-later
# Command-line behaviour: exit codes, one-line errors naming file and line, reports.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.sh)
set(fx ${PROJECT_SOURCE_DIR}/fixtures)

function(bzg_cli_test name code pattern)
  add_test(NAME cli:${name} COMMAND ${expect} ${code} ${pattern} $<TARGET_FILE:bzg> ${ARGN})
endfunction()

# Every malformed fixture: exit 2 and a one-line message with file and line.
bzg_cli_test(empty 2 "empty.bv:1: no patches" info ${fx}/malformed/empty.bv)
bzg_cli_test(truncated 2 "truncated.bv:6: unexpected end of file" info ${fx}/malformed/truncated.bv)
bzg_cli_test(truncated_bpt 2 "truncated.bpt:4: unexpected end of file" info ${fx}/malformed/truncated.bpt)
bzg_cli_test(wrong_count 2 "wrong_count.bv:5: expected a patch kind" info ${fx}/malformed/wrong_count.bv)
bzg_cli_test(nan 2 "nan.bv:3: y of point 2 of 3" info ${fx}/malformed/nan.bv)
bzg_cli_test(inf 2 "inf.bv:4: y of point 3 of 3 of the kind-3 patch at line 1: an infinity" info ${fx}/malformed/inf.bv)
bzg_cli_test(letters 2 "letters.bv:4: y of point 3 of 3 of the kind-3 patch at line 1: expected a number, found 'one'" info ${fx}/malformed/letters.bv)
bzg_cli_test(two_points 2 "two_points.bv:4: y of point 3 of 3 of the kind-3 patch at line 1: expected a number, found '1.2.3'" info ${fx}/malformed/two_points.bv)
bzg_cli_test(huge_exponent 2 "huge_exponent.bv:3: x of point 2 of 3 of the kind-3 patch at line 1: exponent out of range" info ${fx}/malformed/huge_exponent.bv)
bzg_cli_test(binary_junk 2 "binary_junk.bv:4: not a text file" info ${fx}/malformed/binary_junk.bv)
bzg_cli_test(kind8 2 "unsupported_kind8.bv:1: patch kind 8 (rational tensor-product patches) is not supported" info ${fx}/malformed/unsupported_kind8.bv)
bzg_cli_test(unknown_kind 2 "unknown_kind.bv:1: unknown patch kind 7" info ${fx}/malformed/unknown_kind.bv)
bzg_cli_test(degree_zero 2 "degree_zero.bv:1: degree of the kind-3 patch at line 1 must be at least 1" info ${fx}/malformed/degree_zero.bv)
bzg_cli_test(huge_degree 2 "huge_degree.bv:1: degree of the kind-3 patch at line 1: '1000000' exceeds the supported maximum 24" info ${fx}/malformed/huge_degree.bv)
bzg_cli_test(vertex_index 2 "vertex_index.bv:6: vertex index 3 of face 1 of 1" info ${fx}/malformed/vertex_index.bv)
bzg_cli_test(zero_denominator 2 "zero_denominator.bv:3: x of point 2 of 3 of the kind-3 patch at line 1: zero denominator" info ${fx}/malformed/zero_denominator.bv)
bzg_cli_test(group_without_id 2 "group_without_id.bv:1: a Group line needs an id" info ${fx}/malformed/group_without_id.bv)
bzg_cli_test(missing_file 2 "no_such_file.bv: cannot open: No such file or directory" info ${fx}/no_such_file.bv)
bzg_cli_test(directory 2 "malformed: is a directory" info ${fx}/malformed)

# A conformity defect: exit 1 naming both patches and their lines.
bzg_cli_test(mismatched_edge 1 "patch 0 (record 0 at line 1) and patch 1 (record 1 at line 8) share the corners of an edge but not its inner control points" info ${fx}/invalid/mismatched_edge.bv)
bzg_cli_test(teapot_lens_rejected 1 "patch 24 (record 12 at line 206) and patch 26 (record 13 at line 223)" info ${fx}/teapot.bpt)

# curved-layer: Algorithm 1's loop behind the validation gate.
set(out_prefix ${CMAKE_CURRENT_BINARY_DIR}/layer)
bzg_cli_test(layer_octahedron 0 "layer                  complete (Algorithm 1's loop)" curved-layer --quiet ${fx}/octahedron_quadratic.bv -o ${out_prefix}_octahedron)
bzg_cli_test(layer_octahedron_as_is 1 "uncovered edges        12" curved-layer --quiet --no-subdivision ${fx}/octahedron_quadratic.bv -o ${out_prefix}_octahedron_as_is)
bzg_cli_test(layer_two_quadratic 0 "uncovered edges        0" curved-layer --quiet ${fx}/two_quadratic.bv -o ${out_prefix}_two_quadratic)
bzg_cli_test(layer_table 0 "triangles in           8" curved-layer --quiet ${fx}/octahedron_quadratic.bv -o ${out_prefix}_table)
# A stale PREFIX.msh / PREFIX.bzg from an earlier run is removed when this run writes nothing
# (invalid input, a limit): nothing that looks like this run's result stays behind.
add_test(NAME cli:layer_stale_output
         COMMAND sh -c "cp \"$1\" \"$2.msh\" && cp \"$1\" \"$2.bzg\"; \"$3\" curved-layer --quiet \"$4\" -o \"$2\"; test $? -eq 1 && test ! -e \"$2.msh\" && test ! -e \"$2.bzg\""
                 sh ${fx}/meshes/cube_duplicate.bzg ${out_prefix}_stale $<TARGET_FILE:bzg> ${fx}/invalid/self_fold.bv)
# Invalid input (Sec. 3.2) is refused before the loop. The teapot is invalid too (validate_teapot);
# as it stands, 48 of its patches are not strongly guardable.
add_test(NAME cli:layer_invalid
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_stderr_line.sh 1 "crossing.bv violates the input conditions of Sec. 3.2"
                 $<TARGET_FILE:bzg> curved-layer --quiet ${fx}/invalid/crossing.bv -o ${out_prefix}_invalid)
bzg_cli_test(layer_teapot 1 "not strongly guardable 48" curved-layer --quiet --no-subdivision --skip-validation ${fx}/teapot.bpt -o ${out_prefix}_teapot)
bzg_cli_test(layer_mu 0 "layer                  complete" curved-layer --quiet ${fx}/octahedron_quadratic.bv -o ${out_prefix}_mu --mu 1/10)
bzg_cli_test(layer_bad_mu 2 "--mu must be a positive number" curved-layer ${fx}/octahedron_quadratic.bv -o ${out_prefix}_bad --mu -1)
bzg_cli_test(layer_missing 2 "no_such.bv: cannot open" curved-layer ${fx}/no_such.bv -o ${out_prefix}_missing)
bzg_cli_test(layer_no_output 2 "--output" curved-layer ${fx}/octahedron_quadratic.bv)
bzg_cli_test(layer_bad_limit 2 "--max-triangles" curved-layer ${fx}/octahedron_quadratic.bv -o ${out_prefix}_bad_limit --max-triangles -3)
# Limits: exit 3, one line saying which limit and how far the loop got, nothing written.
bzg_cli_test(layer_triangle_limit 3 "--max-triangles 10 reached in round 1 (" curved-layer --quiet ${fx}/octahedron_quadratic.bv -o ${out_prefix}_limit --max-triangles 10)
add_test(NAME cli:layer_limit_writes_nothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_nothing_written.sh 3 $<TARGET_FILE:bzg> curved-layer --quiet ${fx}/octahedron_quadratic.bv --max-triangles 10 -o ${out_prefix}_limit_nothing)
add_test(NAME cli:layer_invalid_writes_nothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_nothing_written.sh 1 $<TARGET_FILE:bzg> curved-layer --quiet ${fx}/invalid/crossing.bv -o ${out_prefix}_invalid_nothing)
bzg_cli_test(layer_time_limit 3 "--time-limit" curved-layer --quiet --skip-validation ${fx}/octahedron_quadratic.bv -o ${out_prefix}_time --time-limit 0.000001)
# Progress goes to stderr unless --quiet.
add_test(NAME cli:layer_progress
         COMMAND sh -c "$<TARGET_FILE:bzg> curved-layer ${fx}/octahedron_quadratic.bv -o ${out_prefix}_progress 2>&1 >/dev/null | grep -q 'bzg curved-layer: validating 8 patches'")
# The loop's own progress (at least its last line): round, triangles, queue, elements.
add_test(NAME cli:layer_loop_progress
         COMMAND sh -c "$<TARGET_FILE:bzg> curved-layer ${fx}/octahedron_quadratic.bv -o ${out_prefix}_loop_progress 2>&1 >/dev/null | grep -Eq 'bzg curved-layer: round [0-9]+, [0-9]+ triangles, queue 0, [0-9]+ elements, 0 overlapping pairs'")

# validate: the input conditions of Sec. 3.2.
bzg_cli_test(validate_octahedron 0 "octahedron_quadratic.bv: valid: 8 patches, 0 problems" validate --quiet ${fx}/octahedron_quadratic.bv)
bzg_cli_test(validate_teapot_body 0 "valid: 16 patches, 0 problems" validate --quiet ${fx}/teapot_body.bpt)
# One run of the teapot's validation (it takes a while) checks its irregular lid point, the
# handle's crossing and its counts. 64 = 32 bicubic records x 2 triangles, and 16 of the 44
# problems are the triangles of the lid top and the bottom (records 20-23, 28-31), each collapsed
# to a point: derived from the file. The 28 intersections, the 42/2 split and the 484 pairs are
# the program's own output, pinned to catch changes; test_validate.cpp checks independently
# that the irregular set is exactly those 16, that intersections only join the body to the
# handle and spout, the pair counts against a brute-force box test, and 48 = 64 - 16 self-checks.
add_test(NAME cli:validate_teapot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_all.sh 1 3
                 "irregular (invalid): patch 40 (record 20 at line 342): N = 0 at (u, v) = (0, 0), the point (0, 0, 3.15)"
                 "intersection (invalid): patch 19 (record 9 at line 155) and patch 30 (record 15 at line 257): their edges 0 and 0 lie in one plane and cross near (-1.92646, 0, 0.612012)"
                 "teapot.bpt: invalid: 64 patches, 44 problems (42 proven, 2 inconclusive)"
                 $<TARGET_FILE:bzg> validate ${fx}/teapot.bpt)
bzg_cli_test(validate_collapsed 1 "collapsed_edge.bv: irregular (invalid): patch 0" validate ${fx}/invalid/collapsed_edge.bv)
bzg_cli_test(validate_crossing 1 "crossing.bv: intersection (invalid): patch 0" validate ${fx}/invalid/crossing.bv)
bzg_cli_test(validate_touching 1 "touching_point.bv: intersection (invalid): patch 0 (record 0 at line 2, group 1 'flat') and patch 1" validate ${fx}/invalid/touching_point.bv)
# A contact at an irrational point has no exact rational witness: undecided, exit 3.
bzg_cli_test(validate_inconclusive 3 "touching_irrational.bv: inconclusive: 2 patches, 1 problems" validate ${fx}/invalid/touching_irrational.bv)
# Two different edges between the same corners (a lens) are legal input for validate.
bzg_cli_test(validate_lens 0 "mismatched_edge.bv: valid: 2 patches, 0 problems" validate --quiet ${fx}/invalid/mismatched_edge.bv)
bzg_cli_test(validate_zero_angle 1 "degenerate (invalid)" validate ${fx}/invalid/zero_angle.bv)
# Orientation is free (issue 13): the same geometry, either orientation, the same verdict.
bzg_cli_test(validate_corner_only 0 "corner_only.bv: valid: 2 patches, 0 problems" validate --quiet ${fx}/corner_only.bv)
bzg_cli_test(validate_flat_square 0 "flat_square.bv: valid: 2 patches, 0 problems" validate --quiet ${fx}/flat_square.bv)
bzg_cli_test(validate_flat_square_same_way 0 "flat_square_same_way.bv: valid: 2 patches, 0 problems" validate --quiet ${fx}/flat_square_same_way.bv)
bzg_cli_test(validate_zero_angle_same_way 1 "normals the same direction (zero angle) on their shared edge at t = 0 along patch 0's edge 1 (both run the edge the same way)" validate ${fx}/invalid/zero_angle_same_way.bv)
bzg_cli_test(validate_corner_zero_angle 1 "zero angle at their shared corner (0, 0, 0)" validate ${fx}/invalid/corner_zero_angle.bv)
# A patch against itself (issue 13). By hand: z(t) = 12 t (1 - t) on the loop and y = 3v, so
# P(1/4, v) = (9/2, 3v, 9/4) = P(3/4, v) for v <= 1/4 (see test_self_check.cpp); the witness
# found is the end v = 1/4 of that segment, where (3/4, 1/4) is on the patch's edge 1.
bzg_cli_test(validate_self_crossing 1 "self_crossing.bv: intersection (invalid): patch 0 (record 0 at line 2, group 1 'a cubic loop" validate ${fx}/invalid/self_crossing.bv)
bzg_cli_test(validate_self_crossing_witness 1 "the patch passes through itself at (4.5, 0.75, 2.25) (exactly (9/2, 3/4, 9/4), at (u, v) = (3/4, 1/4) and (u, v) = (1/4, 1/4))" validate ${fx}/invalid/self_crossing.bv)
bzg_cli_test(validate_self_touching 1 "self_touching.bv: invalid: 1 patches, 1 problems" validate --quiet ${fx}/invalid/self_touching.bv)
bzg_cli_test(validate_json 1 "\"check\": \"irregular\"" validate --json ${fx}/invalid/collapsed_edge.bv)
bzg_cli_test(validate_json_witness 1 "\"exact\": true" validate --json ${fx}/invalid/touching_point.bv)
bzg_cli_test(validate_unreadable 2 "nan.bv:3:" validate ${fx}/malformed/nan.bv)
bzg_cli_test(validate_bad_depth 2 "--max-depth" validate --max-depth 99 ${fx}/cubic_triangle.bv)
bzg_cli_test(validate_bad_threads 2 "--threads" validate --threads 0 ${fx}/cubic_triangle.bv)
# Progress once a second on stderr (the teapot takes several), none with --quiet.
add_test(NAME cli:validate_progress
         COMMAND sh -c "$<TARGET_FILE:bzg> validate --threads 1 ${fx}/teapot.bpt 2>&1 >/dev/null | grep -q 'bzg validate: [0-9]* of 484 pairs checked'")

# mesh: Algorithm 1 end to end, behind the validation gate; certified output.
set(mesh_prefix ${CMAKE_CURRENT_BINARY_DIR}/mesh)
bzg_cli_test(mesh_invalid 1 "crossing.bv: intersection (invalid): patch 0" mesh --quiet ${fx}/invalid/crossing.bv -o ${mesh_prefix}_invalid)
bzg_cli_test(mesh_inconclusive 3 "touching_irrational.bv: inconclusive: 2 patches" mesh --quiet ${fx}/invalid/touching_irrational.bv -o ${mesh_prefix}_inconclusive)
set(certified_mesh "CERTIFIED: every element regular, facets conform, no overlaps, injective, conforming to the input (exact)")
bzg_cli_test(mesh_valid 0 "${certified_mesh}" mesh --quiet ${fx}/octahedron_quadratic.bv -o ${mesh_prefix}_valid)
bzg_cli_test(mesh_cubic 0 "${certified_mesh}" mesh --quiet ${fx}/cubic_triangle.bv -o ${mesh_prefix}_cubic)
bzg_cli_test(mesh_two_quadratic 0 "${certified_mesh}" mesh --quiet ${fx}/two_quadratic.bv -o ${mesh_prefix}_two_quadratic)
bzg_cli_test(mesh_three_on_an_edge 0 "${certified_mesh}" mesh --quiet ${fx}/three_on_an_edge.bv -o ${mesh_prefix}_three)
bzg_cli_test(mesh_polyhedral 0 "${certified_mesh}" mesh --quiet ${fx}/polyhedron_quad.bv -o ${mesh_prefix}_polyhedral)
bzg_cli_test(mesh_tensor_product 0 "${certified_mesh}" mesh --quiet ${fx}/biquadratic_kind4.bv -o ${mesh_prefix}_tensor)
bzg_cli_test(mesh_rounded_regular 0 "rounded .msh           126 of 126 elements regular" mesh --quiet ${fx}/two_quadratic.bv -o ${mesh_prefix}_rounded)
bzg_cli_test(mesh_no_certify 0 "certificate            not-checked (--no-certify)" mesh --quiet --no-certify ${fx}/cubic_triangle.bv -o ${mesh_prefix}_no_certify)
# What bzg mesh wrote, certified again by bzg-certify: the exact mesh with the patches, and the
# rounded .msh as Gmsh's SDK reads it.
add_test(NAME cli:mesh_certify_exact
         COMMAND ${expect} 0 "verdict        CERTIFIED" $<TARGET_FILE:bzg-certify> --quiet ${mesh_prefix}_two_quadratic.bzg --patches ${fx}/two_quadratic.bv)
set_tests_properties(cli:mesh_certify_exact PROPERTIES DEPENDS cli:mesh_two_quadratic)
add_test(NAME cli:mesh_certify_msh
         COMMAND ${expect} 0 "verdict        CERTIFIED" $<TARGET_FILE:bzg-certify> --quiet ${mesh_prefix}_two_quadratic.msh)
set_tests_properties(cli:mesh_certify_msh PROPERTIES DEPENDS cli:mesh_two_quadratic)
add_test(NAME cli:mesh_report
         COMMAND sh -c "grep -q '\"straight_elements\": 104' \"$1.report.json\" && grep -q '\"certified\": true' \"$1.report.json\"" sh ${mesh_prefix}_two_quadratic)
set_tests_properties(cli:mesh_report PROPERTIES DEPENDS cli:mesh_two_quadratic)
# The .vtu that bzg mesh wrote, read by VTK's own reader and compared with the exact .bzg.
add_test(NAME cli:mesh_vtu_read_by_vtk
         COMMAND ${PROJECT_SOURCE_DIR}/tests/io/check_vtu.sh ${BZG_VTK_PYTHON} ${PROJECT_SOURCE_DIR}/tests/io/check_mesh_vtu.py ${mesh_prefix}_cubic)
set_tests_properties(cli:mesh_vtu_read_by_vtk PROPERTIES DEPENDS cli:mesh_cubic LABELS slow)
bzg_cli_test(mesh_limit 3 "--max-triangles reached" mesh --quiet ${fx}/octahedron_quadratic.bv -o ${mesh_prefix}_limit --max-triangles 10)
add_test(NAME cli:mesh_limit_writes_nothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_nothing_written.sh 3 $<TARGET_FILE:bzg> mesh --quiet ${fx}/octahedron_quadratic.bv --max-triangles 10 -o ${mesh_prefix}_limit_nothing)
bzg_cli_test(mesh_interior_only 0 "${certified_mesh}" mesh --quiet --interior-only ${fx}/octahedron_quadratic.bv -o ${mesh_prefix}_interior)
add_test(NAME cli:mesh_interior_only_open_refused
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_nothing_written.sh 1 $<TARGET_FILE:bzg> mesh --quiet --interior-only ${fx}/two_quadratic.bv -o ${mesh_prefix}_interior_open)
bzg_cli_test(mesh_interior_only_open 1 "--interior-only needs a closed input, this one has 4 boundary edges" mesh --quiet --interior-only ${fx}/two_quadratic.bv -o ${mesh_prefix}_interior_open2)
# A mistyped -o fails before the work, not after it.
bzg_cli_test(mesh_output_dir_missing 2 "cannot write ${fx}/no_such_dir/out.*: ${fx}/no_such_dir is not a directory"
             mesh --quiet ${fx}/cubic_triangle.bv -o ${fx}/no_such_dir/out)
bzg_cli_test(layer_output_dir_missing 2 "cannot write ${fx}/no_such_dir/out.*: ${fx}/no_such_dir is not a directory"
             curved-layer --quiet ${fx}/cubic_triangle.bv -o ${fx}/no_such_dir/out)
# Margins whose double box TetGen cannot take (found by review: crashes) are refused.
bzg_cli_test(mesh_margin_inf 2 "--bbox-margin must lie in [2^-30, 2^30]" mesh ${fx}/two_quadratic.bv -o ${mesh_prefix}_margin_inf --bbox-margin inf)
bzg_cli_test(mesh_margin_tiny 2 "--bbox-margin must lie in [2^-30, 2^30]" mesh ${fx}/two_quadratic.bv -o ${mesh_prefix}_margin_tiny --bbox-margin 1e-17)
bzg_cli_test(mesh_margin_huge 2 "--bbox-margin must lie in [2^-30, 2^30]" mesh ${fx}/two_quadratic.bv -o ${mesh_prefix}_margin_huge --bbox-margin 1e100)
bzg_cli_test(mesh_prefix_directory 2 "the prefix names a directory, not files" mesh ${fx}/two_quadratic.bv -o ${CMAKE_CURRENT_BINARY_DIR}/)
# An empty prefix is refused too (it would name ./.bzg and friends, which must not be deleted).
add_test(NAME cli:mesh_prefix_empty
         COMMAND sh -c "${expect} 2 'the prefix names a directory, not files' $<TARGET_FILE:bzg> mesh ${fx}/two_quadratic.bv -o ''")
# A rounded .msh that lost regularity (a very thin layer) is said on stderr; the exact mesh stays
# certified (exit 0).
add_test(NAME cli:mesh_rounded_not_regular_warned
         COMMAND sh -c "$<TARGET_FILE:bzg> mesh --quiet --mu 1e-20 ${fx}/two_quadratic.bv -o ${mesh_prefix}_thin 2>&1 >/dev/null | grep -q 'elements of .*_thin.msh are not regular after rounding to doubles'")
# An irregular corner (N = 0) is not a tangent contact: with --skip-validation the loop runs.
bzg_cli_test(layer_irregular_corner_not_tangent 3 "--max-triangles 50 reached" curved-layer --quiet --skip-validation
             --max-triangles 50 ${fx}/invalid/irregular_corner.bv -o ${out_prefix}_irregular_corner)
bzg_cli_test(mesh_bad_margin 2 "--bbox-margin" mesh ${fx}/cubic_triangle.bv -o ${mesh_prefix}_margin --bbox-margin -1)
# Skipped validation prints no problems; on an invalid input the loop runs until a limit.
bzg_cli_test(mesh_skip_validation 3 "crossing.bv: --max-triangles reached" mesh --quiet --skip-validation --max-triangles 200 ${fx}/invalid/crossing.bv -o ${mesh_prefix}_skip)
bzg_cli_test(mesh_missing 2 "no_such.bv: cannot open" mesh ${fx}/no_such.bv -o ${mesh_prefix}_missing)
bzg_cli_test(mesh_no_output 2 "--output" mesh ${fx}/octahedron_quadratic.bv)
bzg_cli_test(mesh_bad_depth 2 "--max-depth" mesh --max-depth 99 ${fx}/octahedron_quadratic.bv -o ${mesh_prefix}_depth)
# The problems are the report on stdout; the verdict is one line on stderr.
add_test(NAME cli:mesh_invalid_stops
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_stderr_line.sh 1
                 "crossing.bv violates the input conditions of Sec. 3.2 (1 problems above)"
                 $<TARGET_FILE:bzg> mesh --quiet ${fx}/invalid/crossing.bv -o ${mesh_prefix}_invalid)
set(nothing ${CMAKE_CURRENT_SOURCE_DIR}/expect_nothing_written.sh)
add_test(NAME cli:mesh_invalid_writes_nothing
         COMMAND ${nothing} 1 $<TARGET_FILE:bzg> mesh --quiet ${fx}/invalid/crossing.bv -o ${mesh_prefix}_nothing_invalid)
# Progress goes to stderr unless --quiet.
add_test(NAME cli:mesh_progress
         COMMAND sh -c "$<TARGET_FILE:bzg> mesh ${fx}/octahedron_quadratic.bv -o ${mesh_prefix}_progress 2>&1 >/dev/null | grep -q 'bzg mesh: validating 8 patches'")

# generate (issue 15): for one seed the same bytes; every file as its manifest says, checked
# again by `bzg validate` (the generator already validated each one exactly).
set(gen ${CMAKE_CURRENT_SOURCE_DIR}/check_generate.sh)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
foreach(kind set-a invalid-irregular invalid-crossing invalid-touching invalid-self-intersecting
             invalid-partial-edge invalid-text)
  add_test(NAME cli:generate_${kind} COMMAND ${gen} $<TARGET_FILE:bzg> ${gen_dir}/${kind} 15 ${kind} --count 2)
endforeach()
add_test(NAME cli:generate_invalid-zero-angle COMMAND ${gen} $<TARGET_FILE:bzg> ${gen_dir}/zero-angle 15 invalid-zero-angle --count 1)
add_test(NAME cli:generate_set-b COMMAND ${gen} $<TARGET_FILE:bzg> ${gen_dir}/set-b 15 set-b --count 1)
foreach(model rounded-cube roof interface)
  add_test(NAME cli:generate_model_${model} COMMAND ${gen} $<TARGET_FILE:bzg> ${gen_dir}/${model} 15 model ${model} --count 2)
endforeach()
# The torus (32 quartics) takes seconds per validation: one instance.
add_test(NAME cli:generate_model_torus COMMAND ${gen} $<TARGET_FILE:bzg> ${gen_dir}/torus 15 model torus --count 1)
# The models' shapes, derived from their construction: the rounded cube and the torus are closed
# (12 and 32 triangles of degree 4: 6 and 16 biquadratic patches, 2 each), the interface has its 4 loop edges on
# 3 patches each.
add_test(NAME cli:generate_model_counts
         COMMAND sh -c "set -e; d=$1/counts; rm -rf $d; for m in rounded-cube torus interface; do $2 generate model $m -o $d --quiet >/dev/null; done; $2 info $d/rounded-cube_0000.bv | grep -q 'closed                yes'; $2 info $d/torus_0000.bv | grep -q '32 Bezier triangles of degree 4'; $2 info $d/torus_0000.bv | grep -q 'closed                yes'; $2 info $d/interface_0000.bv | grep -q '16: 0 boundary, 12 manifold, 4 non-manifold'"
                 sh ${gen_dir} $<TARGET_FILE:bzg>)
# Set C (100 triangles) and Set D (968 triangles of degree 2-5): slow.
add_test(NAME cli:generate_set-c COMMAND ${gen} $<TARGET_FILE:bzg> ${gen_dir}/set-c 15 set-c --count 1)
add_test(NAME cli:generate_set-d COMMAND ${gen} $<TARGET_FILE:bzg> ${gen_dir}/set-d 15 set-d --count 1)
set_tests_properties(cli:generate_set-c cli:generate_set-d PROPERTIES LABELS slow)
bzg_cli_test(generate_unknown_kind 2 "unknown kind 'set-z'" generate set-z -o ${gen_dir}/bad)
bzg_cli_test(generate_unknown_model 2 "unknown kind 'model teapot'" generate model teapot -o ${gen_dir}/bad)
bzg_cli_test(generate_bad_count 2 "--count" generate set-a --count 0 -o ${gen_dir}/bad)
bzg_cli_test(generate_no_output 2 "--output" generate set-a)
bzg_cli_test(generate_unwritable 2 "cannot create the directory" generate set-a -o /proc/no/such/dir)
bzg_cli_test(generate_summary 0 "2 files of set-a, seed 4, manifest.json" generate set-a --count 2 --seed 4 --quiet -o ${gen_dir}/summary)

# check-mesher (issue 15): another mesher cross-checked on generated inputs. Seed 5's first two
# Set A instances mesh in seconds (seed 1's first takes most of a minute).
set(cm_out ${CMAKE_CURRENT_BINARY_DIR}/check_mesher)
set(cm_mesh "$<TARGET_FILE:bzg> mesh --quiet --threads 2 {input} -o {output_prefix}")
set(cm_broken ${CMAKE_CURRENT_SOURCE_DIR}/broken_mesher.sh)
bzg_cli_test(check_mesher_bzg_mesh 0 "totals: 2 cases: 2 pass, 0 fail, 0 refused, 0 timed out: every case passed"
             check-mesher --quiet --set a --count 2 --seed 5 --command "${cm_mesh}")
# The rounded .msh alone ({output}, --format msh): certified without conformance.
bzg_cli_test(check_mesher_msh 0 "conformance not-checked (.msh)"
             check-mesher --quiet --set a --seed 5 --format msh
             --command "${CMAKE_CURRENT_SOURCE_DIR}/msh_mesher.sh $<TARGET_FILE:bzg> {input} {output}")
# Broken meshers (broken_mesher.sh): one corner moved onto its neighbour makes exactly that
# element irregular; an element dropped next to the patch leaves a mesh the certifier accepts
# (a cavity is legal) but with the patch inside on one side only there.
bzg_cli_test(check_mesher_moved_node 1 ", 1 irregular, 0 inconclusive,"
             check-mesher --quiet --set a --seed 5
             --command "${cm_broken} move-node $<TARGET_FILE:bzg> {input} {output_prefix}")
bzg_cli_test(check_mesher_moved_node_reason 1 "; first problem: element"
             check-mesher --quiet --set a --seed 5
             --command "${cm_broken} move-node $<TARGET_FILE:bzg> {input} {output_prefix}")
bzg_cli_test(check_mesher_dropped_element 1 "CERTIFIED by the certifier, but the input is not consistently inside the mesh: patch 0 has an element on one side only"
             check-mesher --quiet --set a --seed 5
             --command "${cm_broken} drop-element $<TARGET_FILE:bzg> {input} {output_prefix}")
# Invalid inputs: 7 kinds (6 defects and invalid-text) x --count 1, each refused by bzg mesh;
# a "mesher" that writes a mesh whatever the input fails every one.
bzg_cli_test(check_mesher_invalid_refused 0 "totals: 7 cases: 0 pass, 0 fail, 7 refused, 0 timed out"
             check-mesher --quiet --set invalid --command "${cm_mesh}" --report ${cm_out}_invalid.json)
add_test(NAME cli:check_mesher_invalid_report
         COMMAND sh -c "grep -q '\"refused\": 7' \"$1\" && grep -q '\"outcome\": \"refused\"' \"$1\" && ! grep -q '\"outcome\": \"fail\"' \"$1\"" sh ${cm_out}_invalid.json)
set_tests_properties(cli:check_mesher_invalid_report PROPERTIES DEPENDS cli:check_mesher_invalid_refused)
set(cm_always "${cm_broken} always-write ${fx}/meshes/cube_kuhn.bzg {input} {output_prefix}")
bzg_cli_test(check_mesher_invalid_written 1 "totals: 7 cases: 0 pass, 7 fail, 0 refused, 0 timed out: FAILED"
             check-mesher --quiet --set invalid --command "${cm_always}")
bzg_cli_test(check_mesher_invalid_written_reason 1 "exit 0 on an invalid input (invalid-crossing), wrote invalid-crossing_0000.out.bzg"
             check-mesher --quiet --set invalid --command "${cm_always}")
# Not refusals: a command the shell cannot find (exit 127), a crash (a signal).
bzg_cli_test(check_mesher_invalid_not_found 1 "exit 127 is not a refusal (a crash, or the shell could not run the command)"
             check-mesher --quiet --set invalid --command "no_such_mesher_xyz {input} {output}")
bzg_cli_test(check_mesher_invalid_crash 1 "killed by signal 11 is not a refusal"
             check-mesher --quiet --set invalid --command "kill -SEGV $$ # {input} {output}")
# A valid input: a non-zero exit (with the mesher's last line) and a missing output both fail.
bzg_cli_test(check_mesher_exit_code 1 "exit 3: gave up"
             check-mesher --quiet --set a --command "echo gave up >&2 && exit 3 # {input} {output}")
bzg_cli_test(check_mesher_no_output 1 "exit 0 but no output written"
             check-mesher --quiet --set a --command "true {input} {output}")
# Past --timeout the whole process group is killed: the run ends long before the sleep would
# (the test's own TIMEOUT fails it otherwise).
bzg_cli_test(check_mesher_timeout 1 "0 pass, 0 fail, 0 refused, 1 timed out"
             check-mesher --quiet --set a --timeout 1 --command "sh -c 'sleep 60 && true' # {input} {output}")
set_tests_properties(cli:check_mesher_timeout PROPERTIES TIMEOUT 30)
# ... and nothing it started runs on (the sleep's own command line starts with "sleep").
add_test(NAME cli:check_mesher_timeout_kills
         COMMAND sh -c "\"$1\" check-mesher --quiet --set a --timeout 1 --command \"sh -c 'sleep 61.25 && true' # {input} {output}\" >/dev/null; test $? -eq 1 && sleep 0.2 && ! pgrep -f '^sleep 61[.]25'"
                 sh $<TARGET_FILE:bzg>)
# The temporary directory is removed; --keep DIR keeps the input and the mesher's log.
add_test(NAME cli:check_mesher_temp_removed
         COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && TMPDIR=\"$1\" \"$2\" check-mesher --quiet --set a --command 'exit 1 # {input} {output}' >/dev/null; test $? -eq 1 && test -z \"$(ls -A \"$1\")\""
                 sh ${cm_out}_tmp $<TARGET_FILE:bzg>)
add_test(NAME cli:check_mesher_keep
         COMMAND sh -c "rm -rf \"$1\" && \"$2\" check-mesher --quiet --set a --keep \"$1\" --command 'echo kept; exit 1 # {input} {output}' >/dev/null; test $? -eq 1 && test -s \"$1/set-a_0000.bv\" && grep -qx kept \"$1/set-a_0000.log\""
                 sh ${cm_out}_keep $<TARGET_FILE:bzg>)
# The inputs are bzg generate's: instance k of seed S, byte for byte (Set B: 10 cubics).
foreach(set a b)
  add_test(NAME cli:check_mesher_inputs_set_${set}
           COMMAND sh -c "set -e; rm -rf \"$1\"; \"$2\" generate set-$3 --count 2 --seed 3 --quiet -o \"$1/gen\" >/dev/null; \"$2\" check-mesher --quiet --set $3 --count 2 --seed 3 --keep \"$1/keep\" --command 'exit 1 # {input} {output}' >/dev/null || test $? -eq 1; for k in 0000 0001; do cmp \"$1/gen/set-$3_$k.bv\" \"$1/keep/set-$3_$k.bv\"; done"
                   sh ${cm_out}_inputs_${set} $<TARGET_FILE:bzg> ${set})
endforeach()
# The placeholders become quoted paths: a --keep DIR with a space and a quote in its name still
# reaches the command as one word, an existing file (unquoted it would be several: exit 5).
bzg_cli_test(check_mesher_quoting 1 "exit 4"
             check-mesher --quiet --set a --keep "${cm_out}_keep it's"
             --command "set -- {input} && test $# -eq 1 && test -s \"$1\" && exit 4 || exit 5 # {output}")
bzg_cli_test(check_mesher_help 0 "{output_prefix}" check-mesher --help)
bzg_cli_test(check_mesher_listed 0 "check-mesher" --help)
# Usage: exit 2, one line.
bzg_cli_test(check_mesher_no_command 2 "--command" check-mesher --set a)
bzg_cli_test(check_mesher_no_input 2 "--command needs the placeholder {input}" check-mesher --command "true {output}")
bzg_cli_test(check_mesher_no_output_placeholder 2 "--command needs the placeholder {output} or {output_prefix}" check-mesher --command "true {input}")
bzg_cli_test(check_mesher_bad_set 2 "--set must be a, b, c, d or invalid, got 'e'" check-mesher --set e --command "true {input} {output}")
bzg_cli_test(check_mesher_bad_count 2 "--count" check-mesher --count 0 --command "true {input} {output}")
bzg_cli_test(check_mesher_bad_timeout 2 "--timeout" check-mesher --timeout 0 --command "true {input} {output}")
bzg_cli_test(check_mesher_bad_format 2 "--format must be bzg or msh, got 'vtu'" check-mesher --format vtu --command "true {input} {output}")
bzg_cli_test(check_mesher_unwritable_report 2 "cannot write the report" check-mesher --report /nonexistent/dir/r.json --command "true {input} {output}")

# Usage errors: exit 2.
bzg_cli_test(no_subcommand 2 "subcommand" )
bzg_cli_test(unknown_subcommand 2 "frobnicate" frobnicate)
bzg_cli_test(info_without_input 2 "INPUT" info)
bzg_cli_test(unknown_option 2 "--frob" info --frob ${fx}/cubic_triangle.bv)

# Success: the reports.
bzg_cli_test(version 0 "bzg ${PROJECT_VERSION}" --version)
bzg_cli_test(help 0 "info" --help)
bzg_cli_test(info_octahedron 0 "edges                 12: 0 boundary, 12 manifold, 0 non-manifold" info ${fx}/octahedron_quadratic.bv)
bzg_cli_test(info_octahedron_closed 0 "closed                yes" info ${fx}/octahedron_quadratic.bv)
bzg_cli_test(info_octahedron_euler 0 "euler characteristic  2" info ${fx}/octahedron_quadratic.bv)
bzg_cli_test(info_octahedron_json 0 "\"euler_characteristic\": 2," info --json ${fx}/octahedron_quadratic.bv)
bzg_cli_test(info_three_on_edge 0 "6 boundary, 0 manifold, 1 non-manifold" info ${fx}/three_on_an_edge.bv)
bzg_cli_test(info_bicubic 0 "2 Bezier triangles of degree 6" info ${fx}/bicubic.bv)
bzg_cli_test(info_mixed 0 "2 Bezier triangles of degree 3" info ${fx}/mixed_degrees.bv)
bzg_cli_test(info_teapot_lens 0 "64 Bezier triangles of degree 6" info --allow-lens ${fx}/teapot.bpt)
bzg_cli_test(info_teapot_lens_count 0 "14 lens pairs" info --allow-lens ${fx}/teapot.bpt)

# bzg-certify on meshes written by the installed Gmsh (made once per test run).
set(gm ${CMAKE_CURRENT_BINARY_DIR}/gmsh_fixtures)
add_test(NAME cli:gmsh_fixtures COMMAND ${CMAKE_COMMAND} -E make_directory ${gm})
add_test(NAME cli:gmsh_fixtures_write COMMAND $<TARGET_FILE:make_gmsh_fixtures> ${gm})
set_tests_properties(cli:gmsh_fixtures PROPERTIES FIXTURES_SETUP gmsh_dir)
set_tests_properties(cli:gmsh_fixtures_write PROPERTIES FIXTURES_SETUP gmsh_meshes FIXTURES_REQUIRED gmsh_dir)

function(bzg_certify_test name code pattern)
  add_test(NAME cli:certify_${name} COMMAND ${expect} ${code} ${pattern} $<TARGET_FILE:bzg-certify> --quiet ${ARGN})
  set_tests_properties(cli:certify_${name} PROPERTIES FIXTURES_REQUIRED gmsh_meshes)
endfunction()

bzg_certify_test(torus_invalid 1 "NOT CERTIFIED: 31 irregular, 0 inconclusive" ${gm}/torus_order3.msh)
bzg_certify_test(torus_optimized 0 "CERTIFIED: every element is regular" ${gm}/torus_order3_optimized.msh)
bzg_certify_test(bump_subdivision 0 "CERTIFIED" ${gm}/bump_order3.msh)
bzg_certify_test(bump_depth0 3 "inconclusive   1" ${gm}/bump_order3.msh --max-depth 0)
bzg_certify_test(serendipity 2 "Tetrahedron 16) is an incomplete (serendipity) tetrahedron" ${gm}/box_serendipity.msh)
bzg_certify_test(missing 2 "no_such.msh: cannot open" ${gm}/no_such.msh)
bzg_certify_test(not_a_mesh 2 "letters.bv:1: not a Gmsh .msh file: it does not begin with $MeshFormat" ${fx}/malformed/letters.bv)
bzg_certify_test(no_tetrahedra 2 "bicubic.bv" ${fx}/bicubic.bv)
bzg_certify_test(bad_depth 2 "--max-depth" ${gm}/torus_order3.msh --max-depth -1)
bzg_certify_test(no_input 2 "MESH is required")
bzg_certify_test(version 0 "bzg-certify ${PROJECT_VERSION}" --version)
bzg_certify_test(unwritable_report 2 "cannot write the report" ${gm}/torus_order3_optimized.msh --report /nonexistent/dir/r.json)

# Threads that cannot be started (pthread_create failing from its n-th call) are done without.
add_test(NAME cli:certify_thread_start_failure
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_thread_failure.sh $<TARGET_FILE:bzg-certify>
                 $<TARGET_FILE:bzg_fail_thread_start> ${gm}/torus_order3_optimized.msh)
set_tests_properties(cli:certify_thread_start_failure PROPERTIES FIXTURES_REQUIRED gmsh_meshes)

# Under address-space limits the exit codes hold: a tiny mesh within 40 MiB, usage errors.
add_test(NAME cli:certify_memory_limits
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_memory_limits.sh $<TARGET_FILE:bzg-certify>
                 ${PROJECT_SOURCE_DIR}/fixtures)
# The --report path holds this run's report or nothing; it never overwrites an input; a path
# that is not UTF-8 gives valid JSON.
add_test(NAME cli:certify_report_file
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_report_file.sh $<TARGET_FILE:bzg-certify>
                 ${PROJECT_SOURCE_DIR}/fixtures ${CMAKE_CURRENT_BINARY_DIR}/report_file)
# A lying count reserves no more than the file could hold (within 192 MiB of address space).
add_test(NAME cli:certify_lying_count
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_lying_count.sh $<TARGET_FILE:bzg-certify>
                 ${CMAKE_CURRENT_BINARY_DIR}/lying_count)

# The JSON report lists failures by element tag.
add_test(NAME cli:certify_report_json
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_report.sh $<TARGET_FILE:bzg-certify> ${gm}/torus_order3.msh
                 ${CMAKE_CURRENT_BINARY_DIR}/torus_report.json)
set_tests_properties(cli:certify_report_json PROPERTIES FIXTURES_REQUIRED gmsh_meshes)

# The installed package: find_package(bzg) and the README example.
add_test(NAME cli:install_and_link_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli:install_and_link_example PROPERTIES LABELS slow)
add_test(NAME cli:install_generators_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install_generators.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli:install_generators_example PROPERTIES LABELS slow)

# bzg-certify on the exact format: mesh-level checks.
bzg_certify_test(exact_cube 0 "injectivity    certified" ${fx}/meshes/cube_kuhn.bzg)
bzg_certify_test(exact_cube_facets 0 "facets         ok (6 interior, 12 boundary)" ${fx}/meshes/cube_kuhn.bzg)
bzg_certify_test(exact_overlap 1 "elements 1 and 7: interiors intersect" ${fx}/meshes/cube_overlap.bzg)
bzg_certify_test(exact_duplicate 1 "facet shared by 3 elements" ${fx}/meshes/cube_duplicate.bzg)
bzg_certify_test(exact_missing 2 "no_such.bzg: cannot open" ${fx}/meshes/no_such.bzg)
bzg_certify_test(exact_malformed 2 "letters.bzg:3: expected 'degree'" ${fx}/meshes/malformed/letters.bzg)
# The curved boundary's embedding is checked, not assumed (issue 14).
bzg_certify_test(torus_optimized_injective 0 "injectivity    certified" ${gm}/torus_order3_optimized.msh)

# Several boundary components (issue 14): a shell is certified (one outer surface, one
# cavity); two overlapping copies of a sphere are not, with the crossing facets named (flat
# facets: proven crossing, exit 1; curved: the pairs left undecided, exit 3).
bzg_certify_test(shell 0 "injectivity    certified" ${gm}/shell_order2.msh)
bzg_certify_test(overlap_flat 1 "injectivity    not certified: boundary facets cross (element" ${gm}/sphere_overlap_order1.msh)
bzg_certify_test(overlap_curved 3 "the boundary's embedding is undecided for" ${gm}/sphere_overlap_order2.msh)
bzg_certify_test(overlap_curved_not_checked 3 "overlaps       not-checked" ${gm}/sphere_overlap_order2.msh)
# The pairwise overlap test runs where the certificate fails, for witnesses; where it holds it
# excludes overlaps of straight elements (proofs_notes/injectivity_certificate.md). 50 copies
# of one tetrahedron overlap in 1,225 pairs: the test stops at 1,000 witnesses.
bzg_certify_test(overlap_flat_witnesses 1 ": interiors intersect" ${gm}/sphere_overlap_order1.msh)
bzg_certify_test(shell_overlaps_by_certificate 0 "overlaps       ok (excluded by the injectivity certificate" ${gm}/shell_order2.msh)
bzg_certify_test(copies_witness_limit 1 "at least 1000 overlapping pairs" ${fx}/meshes/copies_50.msh)
bzg_certify_test(pinched_vertex 1 "the boundary is pinched at the vertex (0.000000, 0.000000, 0.000000)" ${fx}/meshes/touching_vertex.bzg)

# Inverted (det J < 0 everywhere: a node-order convention) vs tangled (both signs).
bzg_certify_test(inverted 1 "note: 1 inverted elements (det J < 0 everywhere) usually mean a node-order" ${fx}/meshes/inverted_tet.msh)
bzg_certify_test(inverted_element 1 "element 1: irregular (inverted)" ${fx}/meshes/inverted_tet.msh)
# Two tetrahedra that meet in a face whose corner (0, 0, 0) has two node tags: certified (one
# node by position), with the note that a solver connecting elements by tags sees a crack.
bzg_certify_test(crack 0 "note: 1 node tags lie at the position of another node tag" ${fx}/meshes/crack.msh)
bzg_certify_test(torus_tangled 1 "irregular      31 (31 tangled" ${gm}/torus_order3.msh)

# Bad input (issue 14): one line, exit 2, never a crash or a verdict.
set(bad ${fx}/meshes/malformed)
bzg_certify_test(nan 2 "nan.msh:8: node 2 has a non-finite coordinate (nan)" ${bad}/nan.msh)
bzg_certify_test(inf 2 "inf.msh:8: node 2 has a non-finite coordinate (inf)" ${bad}/inf.msh)
bzg_certify_test(node_tag_zero 2 "tag0.msh: node tag 0 (outside the format: .msh node tags start at 1)" ${bad}/tag0.msh)
bzg_certify_test(truncated 2 "truncated.msh:13: truncated file: it ends inside $Elements" ${bad}/truncated.msh)
bzg_certify_test(empty 2 "empty.msh: empty file" ${bad}/empty.msh)
bzg_certify_test(directory 2 "malformed: is a directory" ${bad})
# Binary 4.1 whose $Entities physical tags hold the bytes of "$EndEntities", a fake mesh and an
# opening "$Junk" (from review): read by structure, the real mesh is read, then the stray
# "$EndJunk" is refused. Skipping to the marker certified the fake mesh, Gmsh's is inverted.
bzg_certify_test(entities_hide_a_mesh 2 "entities_hide_a_mesh.msh: $EndJunk closes no open section" ${bad}/entities_hide_a_mesh.msh)
bzg_certify_test(degree9 2 "degree9.bzg: element 1 has degree 9" ${bad}/degree9.bzg --threads 4)
bzg_certify_test(hexahedron 2 "3-D elements other than tetrahedra (1 Hexahedron 8) cannot be certified" ${bad}/tet_and_inverted_hex.msh)
bzg_certify_test(tetrahedra_only 0 "not checked: 1 Hexahedron 8): every tetrahedron is regular" ${bad}/tet_and_inverted_hex.msh --tetrahedra-only)
bzg_certify_test(patches_with_msh 2 "--patches needs the exact format .bzg" ${gm}/torus_order3_optimized.msh --patches ${fx}/octahedron_quadratic.bv)

# The octahedron's layer: every element regular, facets conform, no overlapping pair, and
# every patch exactly tiled by the facets tagged with it; the layer of a closed surface is two
# shells that touch at the patch corners (the free boundary passes through them), so the
# injectivity certificate is rightly withheld: exit 1.
add_test(NAME cli:certify_layer_open
         COMMAND ${expect} 1 "injectivity    not certified: the boundary is not a closed surface"
                 $<TARGET_FILE:bzg-certify> --quiet ${out_prefix}_octahedron.msh)
set_tests_properties(cli:certify_layer_open PROPERTIES DEPENDS cli:layer_octahedron)
add_test(NAME cli:certify_layer_octahedron_patches
         COMMAND ${expect} 1 "0 irregular, 0 inconclusive, 0 facet errors, 0 overlapping pairs;"
                 $<TARGET_FILE:bzg-certify> --quiet ${out_prefix}_octahedron.bzg --patches ${fx}/octahedron_quadratic.bv)
set_tests_properties(cli:certify_layer_octahedron_patches PROPERTIES DEPENDS cli:layer_octahedron)
add_test(NAME cli:certify_layer_octahedron_conformance
         COMMAND ${expect} 1 "conformance    ok"
                 $<TARGET_FILE:bzg-certify> --quiet ${out_prefix}_octahedron.bzg --patches ${fx}/octahedron_quadratic.bv)
set_tests_properties(cli:certify_layer_octahedron_conformance PROPERTIES DEPENDS cli:layer_octahedron)
# Issue 11's "done when": on every valid fixture, bzg curved-layer writes a layer in which
# bzg-certify --patches finds every element regular, facets conforming, no overlapping pair and
# conformance ok.
set(layer_check ${CMAKE_CURRENT_SOURCE_DIR}/check_layer_certified.sh)
foreach(f bicubic biquadratic_kind4 corner_only cubic_triangle flat_square flat_square_same_way mixed_degrees
          octahedron_quadratic polyhedron_quad three_on_an_edge two_quadratic vertex_near vertex_plane_below
          vertex_vertical tangent_vertex_beyond)
  add_test(NAME cli:layer_certified_${f}
           COMMAND ${layer_check} $<TARGET_FILE:bzg> $<TARGET_FILE:bzg-certify> ${fx}/${f}.bv
                   ${out_prefix}_certified_${f})
endforeach()
# The teapot body's layer is checked inside the whole mesh (issue 12): bzg mesh end to end, the
# exact mesh certified with conformance to the input and the rounded .msh all regular (several
# minutes: COST makes ctest start it first).
add_test(NAME cli:mesh_certified_teapot_body
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_mesh_certified.sh $<TARGET_FILE:bzg> ${fx}/teapot_body.bpt
                 ${out_prefix}_mesh_teapot_body)
set_tests_properties(cli:mesh_certified_teapot_body PROPERTIES COST 10000 TIMEOUT 1500)
# Patches tangent at a shared corner within reach of a boundary edge's S: Algorithm 1 is not
# known to terminate (tangent_corners.h); both commands refuse up front, with or without
# validation, and write nothing.
foreach(cmd curved-layer mesh)
  bzg_cli_test(${cmd}_tangent_corner_refused 1
               "tangent_vertex.bv: patch 1 (record 1 at line 5) and patch 0 (record 0 at line 1) touch only at corner (0, 0, 0), tangent there"
               ${cmd} --quiet ${fx}/unsupported/tangent_vertex.bv -o ${out_prefix}_tangent_${cmd})
  add_test(NAME cli:${cmd}_tangent_corner_writes_nothing
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_nothing_written.sh 1 $<TARGET_FILE:bzg> ${cmd} --quiet
                   --skip-validation ${fx}/unsupported/tangent_vertex.bv -o ${out_prefix}_tangent_nothing_${cmd})
endforeach()
# The whole layer of two patches (face and edge elements): closed planar free boundary, so the
# full certificate holds.
add_test(NAME cli:certify_layer_two_quadratic
         COMMAND ${expect} 0 "CERTIFIED: every element is regular, facets conform, no overlaps (exact)"
                 $<TARGET_FILE:bzg-certify> --quiet ${out_prefix}_two_quadratic.msh)
set_tests_properties(cli:certify_layer_two_quadratic PROPERTIES DEPENDS cli:layer_two_quadratic)
add_test(NAME cli:certify_layer_two_quadratic_exact
         COMMAND ${expect} 0 "CERTIFIED: every element is regular, facets conform, no overlaps (exact)"
                 $<TARGET_FILE:bzg-certify> --quiet ${out_prefix}_two_quadratic.bzg --patches ${fx}/two_quadratic.bv)
set_tests_properties(cli:certify_layer_two_quadratic_exact PROPERTIES DEPENDS cli:layer_two_quadratic)
include(${CMAKE_CURRENT_SOURCE_DIR}/independence.cmake)
