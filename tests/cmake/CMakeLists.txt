# SPDX-License-Identifier: MIT
# make test-cmake: examples/example.c and an exact-path program built against
# a staged `make install` through find_package(ffe) (CMAKE_PREFIX_PATH).
cmake_minimum_required(VERSION 3.13)
project(ffe_cmake_test C)

# the version file refuses a newer or incompatible version
find_package(ffe 99.0 QUIET)
if(ffe_FOUND)
  message(FATAL_ERROR "ffeConfigVersion.cmake accepted version 99.0")
endif()

find_package(ffe 0.1 REQUIRED)
message(STATUS "ffe ${ffe_VERSION} from ${ffe_DIR}")
add_executable(example ../../examples/example.c)
target_link_libraries(example PRIVATE ffe::ffe)
add_executable(example_static ../../examples/example.c)
target_link_libraries(example_static PRIVATE ffe::ffe_static)

if(FFE_TEST_EXACT)
  enable_language(CXX)  # to link the static exact path (C++ inside)
  find_package(ffe 0.1 REQUIRED COMPONENTS exact)
  add_executable(exact_example exact_example.c)
  target_link_libraries(exact_example PRIVATE ffe::exact)
  add_executable(exact_example_static exact_example.c)
  target_link_libraries(exact_example_static PRIVATE ffe::exact_static)
endif()
