# SPDX-License-Identifier: AGPL-3.0-or-later
# A tool that links the installed certifier: cmake -DCMAKE_PREFIX_PATH=<prefix> .
cmake_minimum_required(VERSION 3.25)
project(certify_element_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(bzg REQUIRED)
add_executable(certify_element main.cpp)
target_link_libraries(certify_element PRIVATE bzg::certify)
