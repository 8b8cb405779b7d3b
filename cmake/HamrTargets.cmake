# Helpers that give every hamr target the same warnings, include root and
# sanitizer settings. Flags are PRIVATE per target; CMAKE_CXX_FLAGS is never
# touched, so a user's own flags still apply.

# hamr_target_defaults(TARGET) — warnings, sanitizers, repository include root.
function(hamr_target_defaults target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion
      -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual>)
  if(HAMR_ENABLE_ASAN)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# hamr_add_library(NAME SOURCES … [DEPS …]) — a static library hamr_NAME with
# the alias hamr::NAME; includes start at the repository root.
function(hamr_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(hamr_${name} STATIC ${ARG_SOURCES})
  add_library(hamr::${name} ALIAS hamr_${name})
  target_include_directories(hamr_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(hamr_${name} PUBLIC ${ARG_DEPS})
  # Files compile in batches (see hamr_add_test): names local to a file must
  # not repeat in its library.
  set_target_properties(hamr_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
    UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  hamr_target_defaults(hamr_${name})
endfunction()

# hamr_add_executable(NAME SOURCES … [DEPS …]) — a program named NAME.
function(hamr_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  hamr_target_defaults(${name})
endfunction()

# hamr_add_test(NAME SOURCES … [DEPS …] [LABELS …]) — a GoogleTest binary
# registered with ctest test by test. Unit tests carry the label "unit"
# unless told otherwise; whole-match tests use "integration".
function(hamr_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # Test files share their heavy headers (GoogleTest, JSON, Boost): compiled
  # in batches, each header is parsed and instantiated once per batch.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  hamr_target_defaults(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES LABELS "${ARG_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()

# hamr_add_benchmark(NAME SOURCES … [DEPS …]) — a Google Benchmark binary.
function(hamr_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  hamr_target_defaults(${name})
endfunction()

# hamr_add_fuzzer(NAME SOURCES … [DEPS …] [SECONDS N] [CORPUS DIR]) — a
# libFuzzer target (clang only), part of the `hamr_fuzzers` target, and a ctest entry that fuzzes it for a
# bounded time with a fixed seed, so the suite stays deterministic in length.
function(hamr_add_fuzzer name)
  cmake_parse_arguments(ARG "" "SECONDS;CORPUS" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_SECONDS)
    set(ARG_SECONDS 20)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  if(NOT TARGET hamr_fuzzers)
    add_custom_target(hamr_fuzzers)
  endif()
  add_dependencies(hamr_fuzzers ${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(corpus_args)
  if(ARG_CORPUS)
    set(corpus_args ${ARG_CORPUS})
  endif()
  add_test(NAME ${name}
    COMMAND ${name} -seed=1 -max_total_time=${ARG_SECONDS} -max_len=8192
            -print_final_stats=1 ${corpus_args})
  set_tests_properties(${name} PROPERTIES LABELS fuzz)
endfunction()
