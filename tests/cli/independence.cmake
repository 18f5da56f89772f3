# SPDX-License-Identifier: AGPL-3.0-or-later
# Independence of the certifier (issue 14): no file under certify/ includes a header of
# reference/, and neither bzg_certify nor bzg-certify links, even transitively, a target built
# from reference/ sources. The link graph is read here, at configure time, and handed to the
# test as a list of "target:source" pairs; the test itself fails, not the configure step.
function(bzg_linked_sources target out)
  set(seen "")
  set(queue ${target})
  set(pairs "")
  while(queue)
    list(POP_FRONT queue t)
    if(NOT TARGET ${t} OR t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(type ${t} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(srcs ${t} SOURCES)
      foreach(s IN LISTS srcs)
        list(APPEND pairs "${t}:${s}")
      endforeach()
      get_target_property(libs ${t} LINK_LIBRARIES)
      if(libs)
        list(APPEND queue ${libs})
      endif()
    endif()
    get_target_property(ilibs ${t} INTERFACE_LINK_LIBRARIES)
    if(ilibs)
      list(APPEND queue ${ilibs})
    endif()
  endwhile()
  set(${out} "${pairs}" PARENT_SCOPE)
endfunction()

bzg_linked_sources(bzg-certify certify_sources)
add_test(NAME cli:certify_independent
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_independence.sh ${PROJECT_SOURCE_DIR} ${certify_sources})

# bzg-certify reads .msh natively (certify/io/msh_file.cpp) and must not load libgmsh: that and
# OpenCASCADE's libraries take longer to load than reading and certifying a mesh of 20,000
# order-2 elements (issue 14, whole-process target). Nor FLINT, NTL or MPFR (2.5 ms of every
# start, README); with its runtime linked statically (BZG_STATIC_RUNTIME) only the C library.
set(certify_allowed libc.so libm.so ld-linux)
get_target_property(certify_static bzg-certify BZG_STATIC_RUNTIME)
if(NOT certify_static)
  list(APPEND certify_allowed libstdc++.so libgcc_s.so libgmp.so libgmpxx.so)
endif()
add_test(NAME cli:certify_shared_libraries
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.sh $<TARGET_FILE:bzg-certify>
                 ${certify_allowed})
