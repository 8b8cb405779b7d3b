# The manager's benchmarks: WebSocket fan-out through the event hub on a real
# net::Server (stream_bench.cpp), and http_load.sh, which loads a running
# hamr-manager with wrk. The stream benchmark's clients come from the test
# support library, so it is built only with the tests.
if(TARGET hamr::test_http)
  hamr_add_benchmark(server_stream_bench
    SOURCES stream_bench.cpp
    DEPS hamr::server_net hamr::test_http)
endif()
