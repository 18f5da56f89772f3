# SPDX-License-Identifier: AGPL-3.0-or-later
# Another project's RapidCheck test using the installed generators:
#   cmake -DCMAKE_PREFIX_PATH=<prefix> .
cmake_minimum_required(VERSION 3.25)
project(patch_generators_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(bzg REQUIRED)
find_package(rapidcheck REQUIRED)
add_executable(patch_generators main.cpp)
# bzg::generators is header-only (GMP and RapidCheck); bzg::io reads the .bv text back.
target_link_libraries(patch_generators PRIVATE bzg::generators bzg::io rapidcheck)
