# The whole-match benchmark: a synchronous 6000-cycle match with 22 trivial
# UDP clients (see docs/simulator.md for the figures). Its clients come from
# the test support library, so it is built only with the tests.
if(TARGET hamr::test_support)
  hamr_add_benchmark(match_bench
    SOURCES match_bench.cpp
    DEPS hamr::sim_match hamr::test_support)
endif()
