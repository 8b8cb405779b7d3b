cmake_minimum_required(VERSION 3.25)
project(hamr VERSION 0.1.0 LANGUAGES CXX)

option(HAMR_BUILD_TESTS "Build the unit and integration tests" ON)
option(HAMR_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
option(HAMR_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(HAMR_ENABLE_ASAN "Build with AddressSanitizer and UBSan" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(HamrTargets)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(ZLIB REQUIRED)

if(HAMR_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HAMR_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  # Coverage instrumentation for every library the fuzz targets link, at
  # libFuzzer's usual -O1 with line tables only: reports keep file:line, and
  # the build takes far less time than -O2 -g.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(rcss)
add_subdirectory(sim)
add_subdirectory(agent)
add_subdirectory(server)
add_subdirectory(cli)

if(HAMR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(HAMR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(HAMR_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
