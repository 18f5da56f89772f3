# SPDX-License-Identifier: AGPL-3.0-or-later
# libFuzzer harnesses for the readers of bzg_io (./run fuzz builds them with clang, ASan and
# UBSan: -DBZG_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++).
foreach(reader patch_file exact_mesh msh)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  bzg_project_target(fuzz_${reader})
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${reader} PRIVATE bzg_io)
endforeach()
