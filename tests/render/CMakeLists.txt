# SPDX-License-Identifier: AGPL-3.0-or-later
# bzg render: units, then pictures drawn by the command (Gmsh's renderer under Xvfb) and
# decoded again (libpng) to check their size, colours and the kinds' pixel order.
add_executable(test_render test_render.cpp)
bzg_project_target(test_render)
target_link_libraries(test_render PRIVATE bzg_test_main bzg_render ${GMSH_LIB})
doctest_discover_tests(test_render TEST_PREFIX "test_render:")

find_package(PNG REQUIRED)
add_executable(check_png check_png.cpp)
bzg_project_target(check_png)
target_link_libraries(check_png PRIVATE bzg_render PNG::PNG)
add_executable(make_render_fixture make_render_fixture.cpp)
bzg_project_target(make_render_fixture)
target_link_libraries(make_render_fixture PRIVATE ${GMSH_LIB})

set(dir ${CMAKE_CURRENT_BINARY_DIR})
set(fx ${PROJECT_SOURCE_DIR}/fixtures)
set(bzg $<TARGET_FILE:bzg>)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/render_and_check.sh $<TARGET_FILE:check_png>)
add_test(NAME render:fixture COMMAND $<TARGET_FILE:make_render_fixture> ${dir})
set_tests_properties(render:fixture PROPERTIES FIXTURES_SETUP render_kinds)
function(bzg_render_test name)
  add_test(NAME render:${name} COMMAND ${ARGN})
  set_tests_properties(render:${name} PROPERTIES FIXTURES_REQUIRED "render_kinds;gmsh_meshes")
endfunction()

# Seen from above, every element covers the same area: pixels in the order of the counts.
# Flat lighting from above gives few colours (about 20 here), still many more than blank.
bzg_render_test(kinds ${check} "6 face +n, 4 face -n, 2 inner edge, 1 boundary edge, 3 straight"
  ${dir}/kinds.png 640 480 12 --order face+,face-,inner-edge,boundary-edge --lacks failure --
  ${bzg} render ${dir}/render_kinds.msh -o ${dir}/kinds.png --view 0,90 --size 640x480)
# Straight elements are see-through: the red element inside the straight one shows.
bzg_render_test(behind ${check} "1 inner edge, 1 straight" ${dir}/behind.png 640 480 6
  --has inner-edge -- ${bzg} render ${dir}/render_behind.msh -o ${dir}/behind.png --size 640x480)
# A slice keeps x <= 2.75: the two left columns, which hold no edge elements.
bzg_render_test(slice ${check} "kinds_slice.png: 320x240, 5 face +n, 3 face -n, 8 beyond the slice" ${dir}/kinds_slice.png 320 240 8
  --order face+,face- --lacks inner-edge --lacks boundary-edge --
  ${bzg} render ${dir}/render_kinds.msh -o ${dir}/kinds_slice.png --view 0,90 --size 320x240
  --slice x=2.75)
bzg_render_test(kinds_filter ${check} "13 left out by --kinds" ${dir}/kinds_edges.png 320 240 8
  --order inner-edge,boundary-edge --lacks face+ --lacks face- --
  ${bzg} render ${dir}/render_kinds.msh -o ${dir}/kinds_edges.png --view 0,90 --size 320x240
  --kinds inner-edge,boundary-edge,other)
# The octahedron's layer as it stands (--no-subdivision, exit 1: no edge is coverable yet):
# both sides of each of the 8 patches, blue and green, and no edge elements.
add_test(NAME render:layer_write COMMAND sh -c "\"$0\" curved-layer --quiet --no-subdivision \"$1\" -o \"$2\"; test $? -eq 1"
                                         ${bzg} ${fx}/octahedron_quadratic.bv ${dir}/layer)
set_tests_properties(render:layer_write PROPERTIES FIXTURES_SETUP render_layer)
add_test(NAME render:layer COMMAND ${check} "8 face +n, 8 face -n" ${dir}/layer.png 800 600 64
  --has face+ --has face- --lacks inner-edge --lacks failure --
  ${bzg} render ${dir}/layer.msh -o ${dir}/layer.png)
set_tests_properties(render:layer PROPERTIES FIXTURES_REQUIRED render_layer)

# A mesh from another tool: Gmsh's order-3 torus (tests/cli makes it), no kinds: light grey;
# with its certifier report, the 31 irregular elements in yellow.
set(torus ${CMAKE_BINARY_DIR}/tests/cli/gmsh_fixtures/torus_order3.msh)
bzg_render_test(torus ${check} "torus.png: 400x300," ${dir}/torus.png 400 300 32 --lacks failure
  --lacks face+ -- ${bzg} render ${torus} -o ${dir}/torus.png --size 400x300 --shrink 0.9)
add_test(NAME render:torus_report
  COMMAND sh -c "$<TARGET_FILE:bzg-certify> --quiet ${torus} --report ${dir}/torus.json >/dev/null; test $? -eq 1")
set_tests_properties(render:torus_report PROPERTIES FIXTURES_REQUIRED gmsh_meshes FIXTURES_SETUP torus_report)
bzg_render_test(torus_failures ${check} "31 highlighted" ${dir}/torus_failures.png 400 300 32
  --has failure -- ${bzg} render ${torus} -o ${dir}/torus_failures.png --size 400x300
  --shrink 0.9 --highlight-failures ${dir}/torus.json)
set_tests_properties(render:torus_failures PROPERTIES FIXTURES_REQUIRED "gmsh_meshes;torus_report")

# Errors: one line on stderr, exit 2, no picture.
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect_run.sh)
set(kinds_msh ${dir}/render_kinds.msh)
bzg_render_test(help ${expect} 0 "--highlight-failures" /usr/bin/env -u DISPLAY ${bzg} render --help)
bzg_render_test(no_display ${expect} 2 "install the Debian packages xvfb and xauth"
  /usr/bin/env -u DISPLAY PATH=/nonexistent ${bzg} render ${kinds_msh} -o ${dir}/none.png)
bzg_render_test(bad_display ${expect} 2 "Can't open display: :987" /usr/bin/env DISPLAY=:987 ${bzg} render ${kinds_msh} -o ${dir}/none.png)
bzg_render_test(unwritable ${expect} 2 "cannot write /nonexistent/dir/x.png: /nonexistent/dir is not a writable directory" ${bzg} render ${kinds_msh} -o /nonexistent/dir/x.png)
bzg_render_test(bad_slice ${expect} 2 "--slice must be AXIS=VALUE" ${bzg} render ${kinds_msh} -o ${dir}/none.png --slice w=1)
bzg_render_test(empty_slice ${expect} 2 "nothing to draw: no elements of the kinds 'face,inner-edge,boundary-edge,straight,other' on the near side of the slice" ${bzg} render ${kinds_msh} -o ${dir}/none.png --slice z=-1)
bzg_render_test(bad_size ${expect} 2 "--size must be WxH" ${bzg} render ${kinds_msh} -o ${dir}/none.png --size 10)
bzg_render_test(bad_kind ${expect} 2 "--kinds: unknown kind 'edges'" ${bzg} render ${kinds_msh} -o ${dir}/none.png --kinds face,edges)
bzg_render_test(not_png ${expect} 2 "-o must name a .png file" ${bzg} render ${kinds_msh} -o ${dir}/none.jpg)
bzg_render_test(missing ${expect} 2 "no_such.msh: cannot open" ${bzg} render ${dir}/no_such.msh -o ${dir}/none.png)
bzg_render_test(directory ${expect} 2 "render: not a regular file" ${bzg} render ${dir} -o ${dir}/none.png)
bzg_render_test(not_a_mesh ${expect} 2 "letters.bv: Gmsh could not read it" ${bzg} render ${fx}/malformed/letters.bv -o ${dir}/none.png)
bzg_render_test(bad_report ${expect} 2 "letters.bv: not a JSON certifier report" ${bzg} render ${kinds_msh} -o ${dir}/none.png --highlight-failures ${fx}/malformed/letters.bv)
bzg_render_test(other_report ${expect} 2 "torus.json names 31 elements that" ${bzg} render ${kinds_msh} -o ${dir}/none.png --highlight-failures ${dir}/torus.json)
set_tests_properties(render:other_report PROPERTIES FIXTURES_REQUIRED "render_kinds;torus_report")
bzg_render_test(nothing_written ${PROJECT_SOURCE_DIR}/tests/cli/expect_nothing_written.sh 2
  ${bzg} render ${kinds_msh} --highlight-failures ${dir}/torus.json -o ${dir}/nothing.png)
set_tests_properties(render:nothing_written PROPERTIES FIXTURES_REQUIRED "render_kinds;torus_report")
