# libFuzzer targets, built only with -DHAMR_BUILD_FUZZERS=ON (clang). Each runs
# as a ctest test for a bounded time with a fixed seed.
hamr_add_fuzzer(fuzz_sexpr_reader SOURCES sexpr_reader_fuzz.cpp DEPS hamr::rcss SECONDS 15)
